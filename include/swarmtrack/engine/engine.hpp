#pragma once
// The dynamic collaboration engine (SPEC §6, Algorithm 4).
//
// Every algorithm comes from the association, planning and power modules,
// chosen by name in the config; the engine only orders the steps:
//   initial association; per slot: predict -> power -> execute -> adapt;
//   each step (SPEC §1): targets and jammers move -> powers, SINR ->
//   knowledge refresh -> energies -> plan and move UAVs -> association
//   trigger -> completion check.

#include "swarmtrack/association/clusterer.hpp"
#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/planning/planner.hpp"
#include "swarmtrack/power/power_policy.hpp"
#include "swarmtrack/world/world.hpp"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace swarmtrack {

/// Swarm quantities of one step.
struct StepRecord {
  int step = 0;                     ///< 1-based step index
  double time = 0.0;                ///< s
  SwarmMetrics channel;             ///< interference, SINR, outage
  double meanPower = 0.0;           ///< W
  double meanEnergy = 0.0;          ///< J
  double kRep = 0.0;                ///< k_rep in force this step
  double kJam = 0.0;                ///< k_jam in force this step
  double meanTargetDistance = 0.0;  ///< mean UAV distance to its target, m
  double withinReach = 0.0;         ///< fraction of UAVs within d_max of their target
  int reassociated = 0;             ///< 1 when the association was re-run this step
  int switches = 0;                 ///< UAVs whose target changed this step
  int collisionsUavUav = 0;         ///< pairs closer than r_collide
  int collisionsUavObstacle = 0;    ///< UAVs inside a box
  int collisionsUavJammer = 0;      ///< UAV-jammer pairs closer than r_collide
  int safetyChanges = 0;            ///< moves the safety layer changed (planning.safety: project)
};

/// One slot's power solve and gain adaptation.
struct SlotRecord {
  int slot = 0;                      ///< 0-based slot index
  int channel = 0;                   ///< channel the report is for (0 when shared)
  SlotReport power;                  ///< kappa, iterations, residual, mass error
  double meanInterferenceUav = 0.0;  ///< slot average I-bar^U (eq. 31), W
  double meanJamming = 0.0;          ///< slot average I-bar^J (eq. 31), W
  double kRepNext = 0.0;             ///< k_rep for the next slot (eq. 32)
  double kJamNext = 0.0;             ///< k_jam for the next slot (eq. 33)
};

/// A re-association event.
struct AssociationEvent {
  int step = 0;
  int switches = 0;      ///< UAVs whose target changed
  bool initial = false;  ///< the association before the first step
};

struct RunSummary {
  std::string scenario;
  std::uint64_t seed = 0;
  int completionStep = 0;  ///< first step at which every UAV is within d_max (max_steps if never)
  bool completed = false;
  int steps = 0;                 ///< steps simulated
  double averageSwitches = 0.0;  ///< target switches per UAV over the run (Table IV)
  int reassociations = 0;        ///< trigger firings
  int collisionsUavUav = 0;      ///< summed over steps
  int collisionsUavObstacle = 0;
  int collisionsUavJammer = 0;
  int safetyChanges = 0;             ///< moves the safety layer changed, summed over steps
  double meanInterference = 0.0;     ///< run mean of the per-step mean interference, W
  double meanInterferenceDbm = 0.0;  ///< dBm of that
  double meanJamming = 0.0;          ///< run mean of the per-step mean jamming I^J, W
  double meanJammingDbm = 0.0;       ///< dBm of that
  double meanSinrDb = 0.0;           ///< run mean of the per-step mean SINR (dB), over steps where some link transmits
  double meanOutage = 0.0;           ///< run mean outage fraction
  double finalKRep = 0.0;
  double finalKJam = 0.0;
  double wallSeconds = 0.0;  ///< not part of the deterministic output
};

/// A decimated trajectory sample.
struct TrajectorySample {
  int step = 0;
  int uav = 0;
  Vec3 position = Vec3::Zero();
  int target = 0;
};

/// Wall time of a run by phase, s (a diagnostic for `repro scale`; never written to a run's outputs).
struct PhaseSeconds {
  double start = 0.0;             ///< initial association, energies, first measurement
  double predictPlanner = 0.0;    ///< the slot's planner dry run
  double predictReceivers = 0.0;  ///< the prediction's nearest receivers
  double predictGeometry = 0.0;   ///< the prediction's mean-field geometry
  double powerPlan = 0.0;         ///< MFG (or other policy) solves
  double receivers = 0.0;         ///< the execution's nearest receivers
  double channel = 0.0;           ///< powers, I^U (near and far), I^J, SINR
  double planning = 0.0;          ///< live planner moves (off the predicted path)
  double collisions = 0.0;        ///< collision counts
  double association = 0.0;       ///< re-association checks and runs
  double output = 0.0;            ///< records and trajectories
  double other = 0.0;             ///< targets, knowledge, energies, completion
};

/// The solver's notes of a run's slots (summary.json's slot_notes), kept
/// apart from the slot records so that a streamed run keeps only these: each
/// distinct text once, and per noted slot its index (12 bytes a slot).
struct SlotNotes {
  struct Entry {
    int slot = 0;
    int channel = 0;
    int text = 0;  ///< index into texts
  };
  std::vector<std::string> texts;
  std::vector<Entry> entries;

  /// Appends (slot, channel, note); the text is shared with an earlier equal one.
  void add(int slot, int channel, const std::string& note);
};

struct RunResult {
  RunSummary summary;
  SlotNotes notes;  ///< every slot's note, in slot and channel order (streamed or not)
  std::vector<StepRecord> steps;
  std::vector<SlotRecord> slots;
  std::vector<AssociationEvent> associations;
  std::vector<TrajectorySample> trajectories;  ///< every `trajectory_decimation` steps (and the last)
  std::vector<TrajectorySample> targetTrack;   ///< targets, same decimation (uav = target index)
  int reusedMoves = 0;       ///< steps whose move came from the slot's prediction (diagnostic, not written)
  bool safetyLayer = false;  ///< planning.safety: project (outputs then carry safety_changes)
  PhaseSeconds phases;       ///< wall time by phase (diagnostic, not written)
};

/// The state a step leaves behind, for a caller that records replay frames
/// (`run --frames`). Valid only during the `onStep` call.
struct StepView {
  int step = 0;  ///< 0 before the first step
  const Points* uavs = nullptr;
  const Points* targets = nullptr;
  const Points* jammers = nullptr;
  const std::vector<int>* targetOfUav = nullptr;
  const std::vector<int>* subswarm = nullptr;
  const std::vector<Index>* receiver = nullptr;       ///< kNoIndex: no receiver
  const std::vector<double>* power = nullptr;         ///< p_i, W
  const std::vector<double>* sinr = nullptr;          ///< linear SINR
  const std::vector<double>* interference = nullptr;  ///< I^U at i', W
  const std::vector<double>* energy = nullptr;        ///< remaining energy, J
  double kRep = 0.0;
};

/// Takes a run's records as they are made, in place of RunResult's vectors
/// (steps, associations, trajectories, target track; slots but the last
/// slot's, whose notes stay in RunResult::notes): a long run then keeps none in memory
/// (`run` streams them to its files, run_output.hpp). The summary is kept
/// from running totals either way.
class RecordSink {
 public:
  virtual ~RecordSink() = default;
  virtual void step(const StepRecord& record) = 0;
  virtual void slot(const SlotRecord& record) = 0;
  virtual void association(const AssociationEvent& event) = 0;
  virtual void trajectory(const TrajectorySample& sample) = 0;
  virtual void target(const TrajectorySample& sample) = 0;
};

struct RunOptions {
  std::uint64_t seed = 1;
  std::uint64_t run = 0;
  bool recordTrajectories = true;
  /// Take the execution's moves and receivers from the slot's prediction
  /// while its inputs match (a speed-up only: the output is byte-identical
  /// either way, which tests check).
  bool reusePrediction = true;
  /// Called after each slot with (steps done, max steps); may print progress.
  std::function<void(int, int)> progress;
  /// Called after each slot's power solve with (slot, channel, the predicted
  /// geometry, the channel's energies at the slot start, the solver's report):
  /// experiments use it to look at a slot the engine actually solved (F6-9).
  std::function<void(int, int, const SlotGeometry&, const std::vector<double>&, const SlotReport&)> onSlotPlanned;
  /// Called after the start (step 0) and after every step; reads only.
  std::function<void(const StepView&)> onStep;
  /// Where the records go; none: kept in the RunResult (the caller owns the sink).
  RecordSink* records = nullptr;
};

class Simulation;

/// Variants a caller adds for its own runs, under names the config then
/// accepts (the Python module's registered ones): the library keeps no
/// global list. A power policy made here is one instance per channel per run.
struct UserVariants {
  using PowerPolicyFactory =
      std::function<std::unique_ptr<PowerPolicy>(const config::PowerConfig&, const config::ChannelConfig&)>;
  std::map<std::string, PowerPolicyFactory, std::less<>> powerPolicies;
  /// Planners (`planning.planner`) and clusterers (`association.clusterer`):
  /// one instance per Engine, shared by its runs (so const and thread-safe).
  using PlannerFactory = std::function<std::unique_ptr<Planner>(const config::PlanningConfig&)>;
  using ClustererFactory = std::function<std::unique_ptr<Clusterer>(const config::AssociationConfig&)>;
  std::map<std::string, PlannerFactory, std::less<>> planners;
  std::map<std::string, ClustererFactory, std::less<>> clusterers;

  /// The names for the config reader (`power.policy`, `planning.planner`,
  /// `association.clusterer`: the registered ones of each family).
  [[nodiscard]] config::ExtraChoices choices() const;
};

/// Runs scenarios. Immutable after construction; `run` may be called from
/// several threads at once (each run owns its state and its streams).
class Engine {
 public:
  /// `variants`: the user variants the scenario may name (kept alive by the engine).
  explicit Engine(Scenario scenario, std::shared_ptr<const UserVariants> variants = nullptr);
  [[nodiscard]] const Scenario& scenario() const { return scenario_; }
  [[nodiscard]] RunResult run(const RunOptions& options) const;

 private:
  friend class Simulation;  // a run, step by step (simulation.hpp)
  Scenario scenario_;
  std::unique_ptr<Clusterer> clusterer_;
  std::unique_ptr<Planner> planner_;
  std::shared_ptr<const UserVariants> variants_;
};

}  // namespace swarmtrack
