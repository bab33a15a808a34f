// The association phase at large N, part by part, on the initial deployment
// of scenarios/large-1e4.yaml with N set per run (M = N / 20 targets): the
// re-association trigger (centroids + sparseImprovable, run after every
// step), CETA's d_c (knn), rho + delta (cell list), the centre choice and
// labelling, the centroids, the sparse matching, and the whole associate().
// Run: bench_association_scale --benchmark_filter=... ; OMP_NUM_THREADS sets
// the threads of the parts that are threaded (docs/model.md §2, "Large
// swarms: what else scales").
#include "swarmtrack/association/ceta.hpp"
#include "swarmtrack/association/matching.hpp"
#include "swarmtrack/association/sparse_matching.hpp"
#include "swarmtrack/core/streams.hpp"
#include "swarmtrack/engine/engine.hpp"
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/world/world.hpp"

#include <benchmark/benchmark.h>

#include <map>
#include <string>

using namespace swarmtrack;

namespace {

struct Setup {
  WorldState world;
  config::AssociationConfig association;
  Association current;  // the initial association (what the trigger checks)
  Points shifted;       // the UAVs 1 cm off: iterations alternate, so no part sees the inputs of its last call
  [[nodiscard]] const Points& uavs(std::int64_t iteration) const { return iteration % 2 == 0 ? world.uavs : shifted; }
};

const Setup& setup(int uavs) {
  static std::map<int, Setup> cache;
  auto it = cache.find(uavs);
  if (it != cache.end()) return it->second;
  config::ScenarioConfig cfg = config::loadScenario(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/large-1e4.yaml");
  cfg.world.uavs = uavs;
  const Scenario scenario(cfg);
  Setup s{makeInitialState(scenario, 1, 0), scenario.config.association, {}, {}};
  const auto clusterer = makeClusterer(s.association);
  Rng rng = Rng::stream(1, 0, streams::kAssociation);
  s.current = associate(*clusterer, s.association, s.world.uavs, s.world.targets, rng);
  s.shifted = s.world.uavs.array() + 0.01;
  return cache.emplace(uavs, std::move(s)).first->second;
}

void trigger(benchmark::State& state) {
  const Setup& s = setup(static_cast<int>(state.range(0)));
  std::int64_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(reassociationNeeded(s.current, s.association, s.uavs(k++), s.world.targets));
  }
}

void centroids(benchmark::State& state) {
  const Setup& s = setup(static_cast<int>(state.range(0)));
  const auto groups = static_cast<int>(s.world.targets.rows());
  std::int64_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(centroidsOf(s.uavs(k++), s.current.subswarm, groups).data());
}

void cutoff(benchmark::State& state) {
  const Setup& s = setup(static_cast<int>(state.range(0)));
  std::int64_t k = 0;
  for (auto _ : state) {
    Rng rng = Rng::stream(1, 0, streams::kAssociation);
    benchmark::DoNotOptimize(cetaCutoff(s.association.ceta, s.uavs(k++), rng));
  }
}

void peaks(benchmark::State& state) {
  const Setup& s = setup(static_cast<int>(state.range(0)));
  Rng rng = Rng::stream(1, 0, streams::kAssociation);
  const double dc = cetaCutoff(s.association.ceta, s.world.uavs, rng);
  for (auto _ : state) benchmark::DoNotOptimize(densityPeaks(s.world.uavs, dc, s.association.ceta.ties).eta.data());
}

void centresAndLabels(benchmark::State& state) {
  const Setup& s = setup(static_cast<int>(state.range(0)));
  Rng rng = Rng::stream(1, 0, streams::kAssociation);
  const auto groups = static_cast<int>(s.world.targets.rows());
  const DensityPeaks p =
      densityPeaks(s.world.uavs, cetaCutoff(s.association.ceta, s.world.uavs, rng), s.association.ceta.ties);
  for (auto _ : state) {
    const std::vector<int> centreUavs = selectCentres(p.eta, groups);
    Points centres(groups, 3);
    for (int m = 0; m < groups; ++m) centres.row(m) = s.world.uavs.row(centreUavs[static_cast<std::size_t>(m)]);
    benchmark::DoNotOptimize(nearestRows(s.world.uavs, centres).data());
  }
}

void matching(benchmark::State& state) {
  const Setup& s = setup(static_cast<int>(state.range(0)));
  const auto groups = static_cast<int>(s.world.targets.rows());
  const Points other = centroidsOf(s.shifted, s.current.subswarm, groups);
  std::int64_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sparseMatching(k++ % 2 == 0 ? s.current.centroids : other, s.world.targets).data());
  }
}

void wholeAssociate(benchmark::State& state) {
  const Setup& s = setup(static_cast<int>(state.range(0)));
  const auto clusterer = makeClusterer(s.association);
  std::int64_t k = 0;
  for (auto _ : state) {
    Rng rng = Rng::stream(1, 0, streams::kAssociation);
    benchmark::DoNotOptimize(associate(*clusterer, s.association, s.uavs(k++), s.world.targets, rng).subswarm.data());
  }
}

// What a fired trigger costs under `refresh: rematch`: the trigger, then the
// re-match of the kept sub-swarms (the engine's two calls on one step's positions).
void triggerAndRematch(benchmark::State& state) {
  const Setup& s = setup(static_cast<int>(state.range(0)));
  config::AssociationConfig config = s.association;
  config.refresh = config::Refresh::kRematch;
  const auto clusterer = makeClusterer(config);
  std::int64_t k = 0;
  for (auto _ : state) {
    const Points& uavs = s.uavs(k++);
    Rng rng = Rng::stream(1, 0, streams::kAssociation);
    if (reassociationNeeded(s.current, config, uavs, s.world.targets)) {
      benchmark::DoNotOptimize(
          refreshAssociation(s.current, *clusterer, config, uavs, s.world.targets, rng).subswarm.data());
    }
  }
}

#define SWARMTRACK_SIZES ->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)
BENCHMARK(trigger) SWARMTRACK_SIZES;
BENCHMARK(centroids) SWARMTRACK_SIZES;
BENCHMARK(cutoff) SWARMTRACK_SIZES;
BENCHMARK(peaks) SWARMTRACK_SIZES;
BENCHMARK(centresAndLabels) SWARMTRACK_SIZES;
BENCHMARK(matching) SWARMTRACK_SIZES;
BENCHMARK(wholeAssociate) SWARMTRACK_SIZES;
BENCHMARK(triggerAndRematch) SWARMTRACK_SIZES;

}  // namespace

BENCHMARK_MAIN();
