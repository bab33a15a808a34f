// Large swarms: the per-step spatial queries of the world and the planner on
// the large scenario's initial world (scenarios/large-1e4.yaml with N set per
// run): collision counts (r_collide), the planner's neighbour lists (d0_uav)
// and the safety layer's (r_collide + clearance + 2 L). Their cost per UAV
// should not grow with N; where it does, memory access is the cause.
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/world/collisions.hpp"
#include "swarmtrack/world/neighbour_lists.hpp"
#include "swarmtrack/world/world.hpp"

#include <benchmark/benchmark.h>

#include <string>

using namespace swarmtrack;

namespace {

WorldState largeWorld(int uavs) {
  config::ScenarioConfig cfg = config::loadScenario(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/large-1e4.yaml");
  cfg.world.uavs = uavs;
  return makeInitialState(Scenario(cfg), 1, 0);
}

void collisions(benchmark::State& state) {
  const WorldState world = largeWorld(static_cast<int>(state.range(0)));
  const Obstacles none;
  CellList cells;
  for (auto _ : state) benchmark::DoNotOptimize(countCollisions(world.uavs, none, world.jammers, 0.5, cells));
  state.SetItemsProcessed(state.iterations() * world.uavs.rows());  // UAVs per second
}
BENCHMARK(collisions)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

void neighbourLists(benchmark::State& state) {
  const WorldState world = largeWorld(static_cast<int>(state.range(0)));
  const double radius = static_cast<double>(state.range(1)) / 100.0;
  NeighbourLists lists;
  for (auto _ : state) {
    lists.build(world.uavs, radius);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * world.uavs.rows());
}
BENCHMARK(neighbourLists)
    ->Args({10000, 500})
    ->Args({100000, 500})
    ->Args({1000000, 500})
    ->Args({10000, 151})
    ->Args({1000000, 151})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
