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
};

class SlotRunner {
 public:
  SlotRunner(RunContext context, int slot) : c_(context), s_(context.state), slot_(slot) {}

  /// Runs the slot: predict, plan power, execute until the slot ends, the run
  /// completes or max_steps is reached, then adapt the gains.
  void run();

 private:
  /// Slot sums for eq. (31).
  struct SlotTotals {
    double interferenceUav = 0.0;
    double jamming = 0.0;
    int steps = 0;
  };

  [[nodiscard]] std::vector<SlotGeometry> predict();
  void predictGeometry(int y, const Points& jammers, std::vector<SlotGeometry>& geometry) const;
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
};

/// Hands the step's state to `options.onStep` (when set).
void reportStep(const RunContext& c);
/// Records the UAVs' and targets' positions at `step` (when the run records trajectories).
void recordTrajectory(const RunContext& c, int step);

}  // namespace swarmtrack::engine_detail
