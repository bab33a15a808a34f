// One planner step for N = 100 ... 100 000 UAVs at the paper's density:
// clustered deployment (groups of 20, sigma 5.72 m), the launch square, target
// ring and obstacle ring scaled by sqrt(N / 100) so UAVs per area stay fixed.
// Goals (one core): N = 100 under 50 us, N = 100 000 under 100 ms, linear.
// Run through scripts/bench.sh, which writes CSV under bench/results/.
#include "swarmtrack/core/streams.hpp"
#include "swarmtrack/planning/apf_state.hpp"
#include "swarmtrack/planning/planner.hpp"
#include "swarmtrack/world/cell_list.hpp"
#include "swarmtrack/world/collisions.hpp"
#include "swarmtrack/world/config.hpp"
#include "swarmtrack/world/world.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

namespace {

using namespace swarmtrack;

struct Swarm {
  Points uavs;
  Points goals;
  Points jammers;
  std::vector<Box> obstacles;
};

Swarm makeSwarm(int n) {
  const double scale = std::sqrt(n / 100.0);
  config::WorldConfig world;
  world.uavs = n;
  world.deployment.groups = std::max(1, n / 20);
  world.deployment.launch_square = 121.1 * scale;
  Rng rng = Rng::stream(1, 0, streams::kDeployment);
  Swarm swarm;
  swarm.uavs = deployUavs(world, rng);
  constexpr int kTargets = 5;
  Points targets(kTargets, 3);
  for (int m = 0; m < kTargets; ++m) {
    const double angle = 2.0 * std::numbers::pi * m / kTargets;
    targets.row(m) << 350.0 * scale * std::cos(angle), 350.0 * scale * std::sin(angle), 30.0;
  }
  swarm.jammers = targets.rowwise() + Eigen::RowVector3d(0.0, 6.0, 3.0);
  swarm.goals.resize(n, 3);
  for (int i = 0; i < n; ++i) swarm.goals.row(i) = targets.row((i / 20) % kTargets);  // group i/20 -> a target
  for (double degrees : {36.0, 126.0, 216.0, 306.0}) {
    const double a = degrees * std::numbers::pi / 180.0;
    const Vec3 c(130.0 * scale * std::cos(a), 130.0 * scale * std::sin(a), 30.0);
    swarm.obstacles.push_back(Box{c - Vec3(10, 10, 30), c + Vec3(10, 10, 30)});
  }
  return swarm;
}

void planningStep(benchmark::State& state, const char* name) {
  const int n = static_cast<int>(state.range(0));
  const Swarm swarm = makeSwarm(n);
  config::PlanningConfig config;
  config.planner = name;
  const auto planner = makePlanner(config);
  const Obstacles swarmObstacles(swarm.obstacles);
  PlanningInput input{&swarm.uavs, &swarm.goals, &swarm.jammers, &swarmObstacles, {}, 0.5, 10.0};
  Rng rng(1);
  // Fly the swarm from its deployment and record the positions, so the timed
  // steps see a moving swarm (a frozen one would sit in balance-point escapes).
  constexpr int kFrames = 20;
  std::vector<Points> frames{swarm.uavs};
  const std::unique_ptr<PlannerState> plannerState = planner->initialState(n);
  Points next(n, 3);
  for (int k = 1; k < kFrames; ++k) {
    input.uavs = &frames.back();
    planner->step(input, *plannerState, next, rng);
    frames.push_back(next);
  }
  std::size_t frame = 0;
  for (auto _ : state) {
    input.uavs = &frames[frame];
    frame = (frame + 1) % frames.size();
    planner->step(input, *plannerState, next, rng);
    benchmark::DoNotOptimize(next.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n);
  // Neighbours within d0 per UAV: constant across N when the density is.
  CellList cells;
  cells.build(swarm.uavs, config.d0_uav);
  double pairs = 0.0;
  cells.forEachPair(config.d0_uav, [&](Index, Index, double) { pairs += 1.0; });
  state.counters["neighbours_per_uav"] = 2.0 * pairs / n;
  int escaping = 0;
  for (int r : dynamic_cast<const planning::ApfState&>(*plannerState).escapeRemaining()) escaping += r > 0 ? 1 : 0;
  state.counters["escaping_fraction"] = static_cast<double>(escaping) / n;
  // Seconds per UAV per step (printed with an SI prefix: 300n = 300 ns).
  state.counters["time_per_uav"] = benchmark::Counter(static_cast<double>(n) * static_cast<double>(state.iterations()),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_JssctStep(benchmark::State& state) { planningStep(state, "jssct"); }
void BM_TraditionalStep(benchmark::State& state) { planningStep(state, "traditional"); }

void BM_CellListBuild(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Swarm swarm = makeSwarm(n);
  CellList cells;
  cells.build(swarm.uavs, 5.0);
  for (auto _ : state) {
    cells.build(swarm.uavs, 5.0);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n);
}

void BM_CountCollisions(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Swarm swarm = makeSwarm(n);
  CellList cells;
  for (auto _ : state) {
    benchmark::DoNotOptimize(countCollisions(swarm.uavs, swarm.obstacles, swarm.jammers, 0.5, cells));
  }
  state.SetItemsProcessed(state.iterations() * n);
}

BENCHMARK(BM_JssctStep)->RangeMultiplier(10)->Range(100, 100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TraditionalStep)->RangeMultiplier(10)->Range(100, 100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CellListBuild)->RangeMultiplier(10)->Range(100, 100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CountCollisions)->RangeMultiplier(10)->Range(100, 100000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
