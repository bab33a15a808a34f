#pragma once
// What one run of the engine reads (EngineSettings, typed once from the
// config) and what it changes (RunState). Internal to the engine.

#include "swarmtrack/association/clusterer.hpp"
#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/channel/mean_field.hpp"
#include "swarmtrack/core/bounds.hpp"
#include "swarmtrack/core/rng.hpp"
#include "swarmtrack/engine/engine.hpp"
#include "swarmtrack/engine/simulation.hpp"
#include "swarmtrack/planning/planner.hpp"
#include "swarmtrack/planning/safety.hpp"
#include "swarmtrack/power/energy.hpp"
#include "swarmtrack/power/power_policy.hpp"
#include "swarmtrack/world/cell_list.hpp"
#include "swarmtrack/world/world.hpp"

#include <chrono>
#include <memory>
#include <optional>
#include <vector>

namespace swarmtrack::engine_detail {

/// The scenario's config as the step loop uses it: read once per run.
struct EngineSettings {
  int uavs = 0;                   ///< N
  int subslots = 0;               ///< Y, steps per slot
  int maxSteps = 0;               ///< the run stops here if not complete
  double stepDuration = 0.0;      ///< dt, s
  double completionRadius = 0.0;  ///< d_max, m
  double collisionRadius = 0.0;   ///< r_collide, m
  bool staleInfo = false;         ///< info: stale_on_outage
  double senseRadiusSquared = 0.0;
  int trajectoryDecimation = 1;
  int trajectoryUavStride = 1;  ///< record every n-th UAV
  int predictionStride = 1;     ///< the slot prediction plans one move per this many sub-slots
  bool adaptGains = true;
  ChannelParams channel;
  int channels = 1;                                ///< channels the plan uses (one power policy each)
  PlanningInput planning;                          ///< obstacles, L, d_max, the hold rule; positions and gains per call
  std::optional<planning::SafetySettings> safety;  ///< planning.safety: project (none: no value)
  PlannerGains initialGains;                       ///< k_rep(0), k_jam(0)

  static EngineSettings from(const Scenario& scenario);
};

/// A run's random streams, one per purpose (core/streams.hpp).
struct RunStreams {
  RunStreams(std::uint64_t seed, std::uint64_t run);
  Rng association;
  Rng planner;
  Rng fading;
  Rng energy;
  Rng energyNoise;
};

/// Everything that changes during one run.
struct RunState {
  WorldState world;
  Association association;
  std::vector<int> channel;               ///< channel label per UAV
  std::vector<double> power;              ///< p_i this step, W
  std::vector<double> interferenceUav;    ///< last measured I^U per link, W
  std::vector<double> jamming;            ///< last measured I^J per link, W
  Points estimates;                       ///< each UAV's knowledge of its target's position
  Points truth;                           ///< each UAV's true target position this step
  Points goalVelocities;                  ///< each UAV's target's velocity (hold: follow), m/s
  std::unique_ptr<PlannerState> planner;  ///< the planner variant's own state
  PlannerGains gains;
  LinkState links;
  std::optional<EnergyBook> energy;
  std::vector<std::unique_ptr<PowerPolicy>> policies;  ///< one per channel
  std::vector<unsigned char> planned;                  ///< per channel: solved this slot (else silent)
  std::vector<int> member;         ///< per UAV: its rank on its channel at the slot start (planSlot's order)
  std::vector<int> memberChannel;  ///< per UAV: its channel then
  std::optional<ChannelModel> channelModel;
  std::optional<MeanGainScratch> meanGainScratch;  ///< the prediction's tree mean gains
  CellList collisionCells;
  ReceiverScratch receiverScratch;  ///< findReceivers' buffers
  Points next;                      ///< scratch: the planner's output
  planning::SafetyScratch safetyScratch;
  std::vector<unsigned char> received;  ///< scratch (stale_on_outage): received a packet this step
  int step = 0;
  int totalSwitches = 0;
  /// Running sums over the recorded steps, in step order (the summary's means; records may be streamed away).
  struct StepTotals {
    double interference = 0.0;
    double jamming = 0.0;
    double sinrDb = 0.0;  ///< over the steps where some link transmits
    int sinrSteps = 0;
    double outage = 0.0;
    std::size_t count = 0;
  } stepTotals;
  bool completed = false;
  const StepOverride* stepOverride = nullptr;  ///< the caller's decisions for this step (Simulation::step)
};

/// Adds the wall time of its scope to `seconds`.
class ScopedSeconds {
 public:
  explicit ScopedSeconds(double& seconds) : seconds_(seconds), start_(std::chrono::steady_clock::now()) {}
  ~ScopedSeconds() { seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  ScopedSeconds(const ScopedSeconds&) = delete;
  ScopedSeconds& operator=(const ScopedSeconds&) = delete;

 private:
  double& seconds_;
  std::chrono::steady_clock::time_point start_;
};

/// Each UAV's target position; `goals` keeps its storage between calls (rows
/// on the OpenMP threads from kThreadedLoopsFrom UAVs).
void goalsOf(const Association& association, const Points& targets, Points& goals);

}  // namespace swarmtrack::engine_detail
