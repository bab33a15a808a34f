// Large swarms: one engine slot (one step with the prediction and the power
// solve amortised) at the paper's density from scenarios/large-1e4.yaml with
// N set per run, and the interference tree's channel evaluation against the
// exact sum. Goals (issue "Large swarms", 2-core machine): one step at
// N = 1e4 < 10 ms, 1e5 < 100 ms, 1e6 < 1.5 s. `swarmtrack repro scale`
// reports the same with the time per phase.
#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/channel/interference_tree.hpp"
#include "swarmtrack/engine/engine.hpp"
#include "swarmtrack/world/world.hpp"

#include <benchmark/benchmark.h>

#include <string>

using namespace swarmtrack;

namespace {

config::ScenarioConfig largeScenario(int uavs, int steps) {
  config::ScenarioConfig cfg = config::loadScenario(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/large-1e4.yaml");
  cfg.world.uavs = uavs;
  cfg.time.max_steps = steps;
  return cfg;
}

// One slot (Y = 100 steps); time per step = time per iteration / 100 (the counter).
void engineSlot(benchmark::State& state) {
  const Engine engine{Scenario(largeScenario(static_cast<int>(state.range(0)), 100))};
  RunOptions options;
  options.recordTrajectories = false;
  double stepSeconds = 0.0;
  for (auto _ : state) {
    const RunResult result = engine.run(options);
    stepSeconds = (result.summary.wallSeconds - result.phases.start) / result.summary.steps;
    benchmark::DoNotOptimize(result.summary.meanSinrDb);
  }
  state.counters["ms_per_step"] = stepSeconds * 1e3;
}
BENCHMARK(engineSlot)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kSecond)->Iterations(1);

// One channel evaluation (receivers given) on the large scenario's initial world.
void channelStep(benchmark::State& state, config::Interference mode) {
  const Scenario scenario(largeScenario(static_cast<int>(state.range(0)), 1));
  const WorldState world = makeInitialState(scenario, 1, 0);
  const auto n = static_cast<std::size_t>(world.uavs.rows());
  std::vector<int> channel(n, 0);
  std::vector<double> power(n, 0.05);
  ChannelParams params = ChannelParams::fromConfig(scenario.config.channel);
  params.interference = mode;
  ChannelModel model(params);
  LinkState links;
  links.resize(n);
  findReceivers(world.uavs, channel, links.receiver);
  Rng rng(1);
  for (auto _ : state) {
    model.evaluateWithReceivers(world.uavs, world.jammers, power, channel, rng, links);
    benchmark::DoNotOptimize(links.sinr.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));  // links per second
}
BENCHMARK_CAPTURE(channelStep, tree, config::Interference::kTree)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(channelStep, exact, config::Interference::kExact)
    ->Arg(1000)
    ->Arg(4000)
    ->Unit(benchmark::kMillisecond);

// The nearest receivers of one step (one shared channel) on the large scenario's initial world.
void receivers(benchmark::State& state) {
  const Scenario scenario(largeScenario(static_cast<int>(state.range(0)), 1));
  const WorldState world = makeInitialState(scenario, 1, 0);
  const std::vector<int> channel(static_cast<std::size_t>(world.uavs.rows()), 0);
  std::vector<Index> receiver;
  ReceiverScratch scratch;  // as the engine keeps it
  for (auto _ : state) {
    findReceivers(world.uavs, channel, receiver, scratch);
    benchmark::DoNotOptimize(receiver.data());
  }
  state.SetItemsProcessed(state.iterations() * world.uavs.rows());  // UAVs per second
}
BENCHMARK(receivers)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

// The interference tree's build (Morton sort, nodes, sums and moments) over
// the large scenario's initial UAVs, as each channel evaluation does it.
void sourceTree(benchmark::State& state) {
  const Scenario scenario(largeScenario(static_cast<int>(state.range(0)), 1));
  const WorldState world = makeInitialState(scenario, 1, 0);
  const std::vector<double> power(static_cast<std::size_t>(world.uavs.rows()), 0.05);
  const TreeParams params;
  SourceTree tree;
  for (auto _ : state) {
    tree.build(world.uavs.col(0).data(), world.uavs.col(1).data(), world.uavs.col(2).data(), power.data(), power.size(),
               params.leafSize);
    benchmark::DoNotOptimize(tree.sumW(0));
  }
  state.SetItemsProcessed(state.iterations() * world.uavs.rows());  // sources per second
}
BENCHMARK(sourceTree)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
