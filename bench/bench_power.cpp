// One slot of the JA-MFG solved to convergence (Z = 50, Y = 100), cold and
// warm-started from the previous slot; counters report the iterations.
// Results: scripts/bench.sh writes CSV under bench/results/ with the machine named.
#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/channel/mean_field.hpp"
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/engine/scenario_config.hpp"
#include "swarmtrack/power/mfg_policy.hpp"
#include "swarmtrack/power/reference_slots.hpp"
#include "swarmtrack/power/slot_geometry.hpp"
#include "swarmtrack/world/world.hpp"

#include <benchmark/benchmark.h>

#include <string>

namespace swarmtrack {
namespace {

struct Slot {
  MfgProblem problem;
  MfgProblem next;  // the following slot: gains a few per cent apart
  std::vector<double> m0;
  MfgSolverSettings settings;
};

MeanFieldGains shared(const Points& uavs, const Points& jammers, const ChannelParams& params) {
  const std::vector<int> channel(static_cast<std::size_t>(uavs.rows()), 0);
  std::vector<Index> receiver;
  findReceivers(uavs, channel, receiver);
  return exactMeanGains(uavs, jammers, receiver, channel, -1, params);
}

// 0: paper deployment (seed 1, kappa ≈ 15.6); 1: jammed cells; 2: feasible (kappa = 0.5, some jamming).
Slot makeSlot(int which) {
  const config::ScenarioConfig cfg = config::loadScenario(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/paper.yaml");
  const ChannelParams params = ChannelParams::fromConfig(cfg.channel);
  MeanFieldGains gains;
  if (which == 0) {
    const Scenario scenario(cfg);
    const WorldState state = makeInitialState(scenario, cfg.seed, 0);
    gains = shared(state.uavs, state.jammers, params);
  } else if (which == 1) {
    const JammedCells cells = makeJammedCells();
    gains = shared(cells.uavs, cells.jammers, params);
  } else {
    gains.linkGain = 3.7e-3;
    gains.population = 100;
    gains.meanGainUav = 0.5 * gains.linkGain / (params.sinrThreshold * 98.0);
    gains.meanGainJammer = 1e-4;
  }
  config::PowerConfig power = cfg.power;
  power.solver.initial_density = config::InitialDensity::kUniform;
  auto policy = makePowerPolicy(power, cfg.channel);
  const auto& mfg = dynamic_cast<const MfgPowerPolicy&>(*policy);
  Slot slot;
  slot.problem = mfg.makeProblem(constantSlotGeometry(gains, 5, cfg.time.subslots, cfg.time.stepDuration()));
  slot.next = slot.problem;
  for (double& g : slot.next.linkGain) g *= 0.97;
  for (double& g : slot.next.meanGainUav) g *= 1.03;
  for (double& g : slot.next.meanGainJammer) g *= 1.05;
  slot.m0 = uniformDensity(power.energy_max, power.energy_grid);
  slot.settings = MfgPowerPolicy::settingsFrom(power.solver);
  return slot;
}

void BM_SolveCold(benchmark::State& state) {
  const Slot slot = makeSlot(static_cast<int>(state.range(0)));
  MfgSolver solver(slot.settings);
  int iterations = 0;
  bool converged = true;
  for (auto _ : state) {
    const MfgSolution s = solver.solve(slot.problem, slot.m0);
    iterations = s.stats.iterations;
    converged = converged && s.stats.converged;
    benchmark::DoNotOptimize(s.policy.data());
  }
  state.counters["iterations"] = iterations;
  state.counters["converged"] = converged ? 1 : 0;
}

// Alternates between two consecutive slots, each warm-started from the other's equilibrium.
void BM_SolveWarm(benchmark::State& state) {
  const Slot slot = makeSlot(static_cast<int>(state.range(0)));
  MfgSolver solver(slot.settings);
  MfgSolution previous = solver.solve(slot.problem, slot.m0);
  bool flip = true;
  double iterations = 0.0;
  double solves = 0.0;
  bool converged = true;
  for (auto _ : state) {
    MfgSolution s = solver.solve(flip ? slot.next : slot.problem, slot.m0, previous.meanPowerAssumed);
    iterations += s.stats.iterations;
    solves += 1.0;
    converged = converged && s.stats.converged;
    previous = std::move(s);
    flip = !flip;
  }
  state.counters["iterations"] = iterations / solves;
  state.counters["converged"] = converged ? 1 : 0;
}

// The cost of one fixed-point iteration (HJB backward + FPK forward with the static step).
void BM_Evaluate(benchmark::State& state) {
  const Slot slot = makeSlot(static_cast<int>(state.range(0)));
  MfgSolver solver(slot.settings);
  const MfgSolution s = solver.solve(slot.problem, slot.m0);
  MfgSolution out;
  for (auto _ : state) {
    solver.evaluate(slot.problem, slot.m0, s.meanPowerAssumed, out);
    benchmark::DoNotOptimize(out.meanPower.data());
  }
}

BENCHMARK(BM_SolveCold)->ArgName("slot")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolveWarm)->ArgName("slot")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Evaluate)->ArgName("slot")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace swarmtrack

BENCHMARK_MAIN();
