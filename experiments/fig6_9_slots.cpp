// F6-9: the two slots' set-up, their geometry and the energies the budgets
// density starts from.
#include "fig6_9_internal.hpp"

#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/channel/mean_field.hpp"
#include "swarmtrack/core/config/archive.hpp"
#include "swarmtrack/core/rng.hpp"
#include "swarmtrack/core/streams.hpp"
#include "swarmtrack/engine/engine.hpp"
#include "swarmtrack/power/energy.hpp"
#include "swarmtrack/power/reference_slots.hpp"
#include "swarmtrack/world/world.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

namespace swarmtrack::experiments::fig6_9 {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t mid = v.size() / 2;
  return v.size() % 2 == 1 ? v[mid] : 0.5 * (v[mid - 1] + v[mid]);
}

// A slot that holds its positions: the exact mean-field gains of one shared
// channel (as scenarios/paper.yaml; per-sub-swarm channels need the
// association), constant over the slot.
SlotSetup describe(std::string id, std::string description, const Points& uavs, const Points& jammers,
                   const ChannelParams& params, int subslots, double stepDuration) {
  SlotSetup setup;
  setup.id = std::move(id);
  setup.description = std::move(description);
  const std::vector<int> channel(static_cast<std::size_t>(uavs.rows()), 0);
  std::vector<Index> receiver;
  findReceivers(uavs, channel, receiver);
  const MeanFieldGains gains = exactMeanGains(uavs, jammers, receiver, channel, -1, params);
  setup.geometry = constantSlotGeometry(gains, static_cast<int>(jammers.rows()), subslots, stepDuration);
  std::vector<double> nearest;
  for (std::size_t i = 0; i < receiver.size(); ++i) {
    if (receiver[i] == kNoIndex) continue;
    nearest.push_back((uavs.row(static_cast<Eigen::Index>(i)) - uavs.row(receiver[i])).norm());
  }
  double sum = 0.0;
  for (double d : nearest) sum += d;
  setup.hasNearest = true;
  setup.meanNearest = nearest.empty() ? 0.0 : sum / static_cast<double>(nearest.size());
  setup.medianNearest = median(nearest);
  return setup;
}

// The budgets e_i(0) ~ U(0, e0] as the engine draws them (its energy stream, run 0).
std::vector<double> engineBudgets(std::size_t uavs, double energyMax, std::uint64_t seed) {
  Rng rng = Rng::stream(seed, 0, streams::kEnergy);
  return drawEnergyBudgets(uavs, energyMax, rng);
}

const std::string kStreamNote = "(stream \"" + std::string(streams::kEnergy) + "\")";

nlohmann::json reportJson(const SlotReport& r) {
  return {{"kappa_mean", r.kappa},     {"iterations", r.iterations}, {"residual_w", r.residual},
          {"mass_error", r.massError}, {"converged", r.converged},   {"note", r.note}};
}

// What onSlotPlanned hands over for the captured slot.
struct Captured {
  bool planned = false;
  SlotGeometry geometry;
  std::vector<double> energies;
  SlotReport report;
  RunSummary run;
};

// Runs the scenario up to slot `slotIndex` and keeps what onSlotPlanned hands
// over for channel 0 (the only channel of a shared plan).
Captured runToSlot(const config::ScenarioConfig& runCfg, std::uint64_t seed, int slotIndex) {
  const Engine engine{Scenario(runCfg)};
  RunOptions options;
  options.seed = seed;
  options.recordTrajectories = false;
  Captured captured;
  options.onSlotPlanned = [&](int slot, int channel, const SlotGeometry& geometry, const std::vector<double>& energies,
                              const SlotReport& report) {
    if (slot != slotIndex || channel != 0) return;
    captured.planned = true;
    captured.geometry = geometry;
    captured.energies = energies;
    captured.report = report;
  };
  captured.run = engine.run(options).summary;
  if (!captured.planned) {
    const RunSummary& s = captured.run;
    throw config::ConfigError("fig6-9: the engine never planned slot " + std::to_string(slotIndex) + " (the run " +
                              (s.completed ? "completed at step " + std::to_string(s.completionStep)
                                           : "stopped after " + std::to_string(s.steps) + " steps") +
                              "); choose a smaller --slot");
  }
  return captured;
}

// The paper slot the engine solved.
SlotSetup engineSlot(const config::ScenarioConfig& cfg, std::uint64_t seed, int slotIndex) {
  config::ScenarioConfig runCfg = cfg;
  // The engine plans slot K before its first step, and plans it only while
  // step < max_steps: K·Y + 1 steps run (the slots before K and one step of K).
  const long long steps = static_cast<long long>(slotIndex) * cfg.time.subslots + 1;
  if (steps > std::numeric_limits<int>::max()) throw config::ConfigError("fig6-9: --slot too large");
  runCfg.time.max_steps = static_cast<int>(steps);
  const Captured captured = runToSlot(runCfg, seed, slotIndex);
  const int channels = channelCount(ChannelParams::fromConfig(cfg.channel), cfg.world.targets);
  SlotSetup setup;
  setup.id = "paper";
  setup.timeVarying = true;
  setup.geometry = captured.geometry;
  setup.energies = captured.energies;
  std::ostringstream description;
  description << "slot " << slotIndex << " of the paper scenario as the engine solved it (seed " << seed << ", "
              << cfg.association.clusterer << " + " << cfg.planning.planner << " + " << cfg.power.policy
              << "; t = " << slotIndex * cfg.time.slot_duration << " to " << (slotIndex + 1) * cfg.time.slot_duration
              << " s): geometry per sub-slot from the predicted trajectory, "
              << (channels == 1 ? "one shared channel" : "channel 0 of " + std::to_string(channels));
  setup.description = description.str();
  setup.energiesSource =
      "the energies the engine handed to slot " + std::to_string(slotIndex) +
      "'s solve (`energy: " + config::nameOf(cfg.power.energy, config::kEnergyBookkeepingNames) + "`" +
      (cfg.power.energy == config::EnergyBookkeeping::kPerSlot ? ": the UAVs' budgets, reset at each slot start" : "") +
      ")";
  setup.engine = {{"slot", slotIndex},
                  {"channel", 0},
                  {"channels", channels},
                  {"max_steps", runCfg.time.max_steps},
                  {"steps_run", captured.run.steps},
                  {"power_policy", cfg.power.policy},
                  {"initial_density", config::nameOf(cfg.power.solver.initial_density, config::kInitialDensityNames)},
                  {"warm_start", cfg.power.solver.warm_start && slotIndex > 0},
                  {"energy", config::nameOf(cfg.power.energy, config::kEnergyBookkeepingNames)},
                  {"report", reportJson(captured.report)}};
  return setup;
}

// The initial deployment held for the slot.
SlotSetup heldSlot(const Result& r) {
  const Scenario scenario(r.cfg);
  const WorldState state = makeInitialState(scenario, r.seed, 0);
  SlotSetup held = describe("paper",
                            "the paper scenario's initial deployment (seed " + std::to_string(r.seed) +
                                "), held for the slot, one shared channel",
                            state.uavs, state.jammers, r.params, r.cfg.time.subslots, r.cfg.time.stepDuration());
  held.energies = engineBudgets(static_cast<std::size_t>(r.cfg.world.uavs), r.cfg.power.energy_max, r.seed);
  held.energiesSource = "the UAVs' budgets e_i(0) ~ U(0, e0], drawn as the engine draws them " + kStreamNote;
  return held;
}

// The constructed jamming-dominated slot: every receiver 3 m from a jammer.
SlotSetup jammedSlot(const Result& r) {
  const config::ScenarioConfig& cfg = r.cfg;
  const JammedCells cells =
      makeJammedCells(cfg.world.targets, 5, 3.0, cfg.world.target.ring_radius, cfg.world.target.altitude);
  SlotSetup jammed = describe("jammed",
                              "constructed: " + std::to_string(cfg.world.targets) +
                                  " jammers on the target ring, 5 UAVs on a 3 m sphere around each (every receiver 3 m "
                                  "from a jammer)",
                              cells.uavs, cells.jammers, r.params, cfg.time.subslots, cfg.time.stepDuration());
  jammed.energies = engineBudgets(static_cast<std::size_t>(cells.uavs.rows()), cfg.power.energy_max, r.seed);
  jammed.energiesSource = "budgets U(0, e0] for its " + std::to_string(cells.uavs.rows()) +
                          " UAVs, drawn as the engine draws them " + kStreamNote;
  return jammed;
}

}  // namespace

std::vector<SlotSetup> setUpSlots(const Result& result) {
  std::vector<SlotSetup> setups;
  setups.push_back(result.engineSlot ? engineSlot(result.cfg, result.seed, result.slot) : heldSlot(result));
  setups.push_back(jammedSlot(result));
  return setups;
}

}  // namespace swarmtrack::experiments::fig6_9
