#pragma once
// One slot of the dynamic collaboration engine (SPEC §6, Algorithm 4 step 2):
//   (a) predict   dry-run the planner over the slot, collect the geometry
//   (b) planPower solve each channel's slot
//   (c) execute   step by step in the SPEC §1 order (executeStep)
//   (d) adaptGains k_rep, k_jam from the slot's average interference
// Internal to the engine.

#include "prediction_cache.hpp"
#include "run_state.hpp"

#include <vector>

namespace swarmtrack::engine_detail {

/// What one run's slots share: the algorithms and the run's state, streams
/// and records.
struct RunContext {
  const EngineSettings& settings;
  const Scenario& scenario;
  const Clusterer& clusterer;
  const Planner& planner;
  const RunOptions& options;
  RunStreams& streams;
  RunState& state;
  PredictionCache& cache;
  RunResult& result;
  const UserVariants* variants = nullptr;  ///< the engine's user variants (none: null)
};

class SlotRunner {
 public:
  SlotRunner(RunContext context, int slot) : c_(context), s_(context.state), slot_(slot) {}

  /// Runs the slot: predict, plan power, execute until the slot ends, the run
  /// completes or max_steps is reached, then adapt the gains.
  void run();

  // The same slot in pieces (Simulation steps it): begin(), then next() until
  // over(), then end().
  /// Predicts the slot and plans its power.
  void begin();
  /// Executes the slot's next step.
  void next();
  /// The slot has ended, the run completed or max_steps is reached.
  [[nodiscard]] bool over() const;
  /// Adapts the gains and records the slot.
  void end();
  /// This slot's power reports (one per channel; the adaptation fields are set by end()).
  [[nodiscard]] const std::vector<SlotRecord>& records() const { return records_; }

 private:
  /// Slot sums for eq. (31).
  struct SlotTotals {
    double interferenceUav = 0.0;
    double jamming = 0.0;
    int steps = 0;
  };

  [[nodiscard]] std::vector<SlotGeometry> predict();
  void predictGeometry(int y, const Points& jammers, std::vector<SlotGeometry>& geometry) const;
  void predictStrided(int y, int stride, const WorldState& ahead, std::vector<SlotGeometry>& geometry);
  void predictInputs(int y, const WorldState& ahead, std::vector<SlotGeometry>& geometry);
  [[nodiscard]] std::vector<SlotRecord> planPower(const std::vector<SlotGeometry>& geometry);
  void executeStep(int y, SlotTotals& totals);
  void adaptGains(const SlotTotals& totals, std::vector<SlotRecord>& records);

  // The seven stages of a step (SPEC §1).
  void moveTargets();
  void transmit(int y, StepRecord& record);
  void refreshKnowledge();
  void spendEnergy(StepRecord& record);
  void moveUavs(int y, StepRecord& record);
  void reassociateIfNeeded(StepRecord& record);
  void checkCompletion(StepRecord& record);

  /// Plans the move live; returns the moves the safety layer changed.
  int planLive(const Points& goals);
  [[nodiscard]] double transmitPower(int i, int y) const;
  void recordStep(const StepRecord& record, SlotTotals& totals);

  RunContext c_;
  RunState& s_;
  int slot_;
  int y_ = 0;  ///< the next step's sub-slot
  std::vector<SlotRecord> records_;
  SlotTotals totals_;
};

/// Hands the step's state to `options.onStep` (when set).
void reportStep(const RunContext& c);
/// Records the UAVs' and targets' positions at `step` (when the run records trajectories).
void recordTrajectory(const RunContext& c, int step);
/// A re-association event to `options.records`, else into the result.
void keepAssociation(const RunContext& c, const AssociationEvent& event);

/// Algorithm 4 step 1: the initial association, energies, planner state and
/// the jamming measured before anyone transmits (engine.cpp).
void startRun(const RunContext& c);
/// The run's means over the steps recorded so far into `result.summary` (engine.cpp).
void summarize(const RunState& s, int maxSteps, int uavs, RunResult& result);

}  // namespace swarmtrack::engine_detail
