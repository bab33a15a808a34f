// Association benchmarks: CETA, k-means, FCM at N = 100 and N = 10 000
// (M = 5, the clustered deployment of SPEC §1 scaled to N UAVs, and a uniform
// box), and the whole 1000-deployment Table III (five settings + metrics).
// Targets: CETA at N = 10 000 under 0.5 s, Table III under 2 s, one core.
// Write results with --benchmark_out=bench/results/association-<machine>.csv --benchmark_out_format=csv.
#include "swarmtrack/association/ceta.hpp"
#include "swarmtrack/association/comparison.hpp"
#include "swarmtrack/association/fcm.hpp"
#include "swarmtrack/association/kmeans.hpp"
#include "swarmtrack/association/metrics.hpp"
#include "swarmtrack/core/streams.hpp"
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/world/world.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace swarmtrack;

// Deployment `kind` (0 clustered, 1 uniform) with N UAVs, seed 1 run 0.
Points deployment(int n, int kind) {
  config::WorldConfig world;
  world.uavs = n;
  world.deployment.kind = kind == 0 ? config::DeploymentKind::kClustered : config::DeploymentKind::kUniform;
  Rng rng = Rng::stream(1, 0, streams::kDeployment);
  return deployUavs(world, rng);
}

template <class Make>
void runClusterer(benchmark::State& state, Make make) {
  const int n = static_cast<int>(state.range(0));
  const Points points = deployment(n, static_cast<int>(state.range(1)));
  const auto clusterer = make();
  const Rng stream = Rng::stream(1, 0, streams::kAssociation);
  int iterations = 0;
  for (auto _ : state) {
    Rng rng = stream;
    Clustering result = clusterer->cluster(points, 5, rng);
    iterations = result.iterations;
    benchmark::DoNotOptimize(result.labels.data());
  }
  state.counters["N"] = n;
  state.counters["method_iterations"] = iterations;
  state.SetLabel(state.range(1) == 0 ? "clustered" : "uniform");
}

void BM_Ceta(benchmark::State& state) {
  runClusterer(state, [] { return std::make_unique<CetaClusterer>(config::CetaConfig{}); });
}
void BM_CetaStrict(benchmark::State& state) {
  config::CetaConfig c;
  c.ties = config::CetaTies::kStrict;
  runClusterer(state, [c] { return std::make_unique<CetaClusterer>(c); });
}
void BM_KmeansPlusPlus(benchmark::State& state) {
  runClusterer(state, [] { return std::make_unique<KmeansClusterer>(config::KmeansConfig{}); });
}
void BM_KmeansRandom(benchmark::State& state) {
  config::KmeansConfig c;
  c.init = config::KmeansInit::kRandom;
  runClusterer(state, [c] { return std::make_unique<KmeansClusterer>(c); });
}
void BM_Fcm(benchmark::State& state) {
  runClusterer(state, [] { return std::make_unique<FcmClusterer>(config::FcmConfig{}); });
}

void sizes(benchmark::internal::Benchmark* b) {
  b->Args({100, 0})->Args({10000, 0})->Args({10000, 1})->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_Ceta)->Apply(sizes);
BENCHMARK(BM_CetaStrict)->Apply(sizes);
BENCHMARK(BM_KmeansPlusPlus)->Apply(sizes);
BENCHMARK(BM_KmeansRandom)->Apply(sizes);
BENCHMARK(BM_Fcm)->Apply(sizes);

void BM_Silhouette(benchmark::State& state) {
  const Points points = deployment(static_cast<int>(state.range(0)), 0);
  Rng rng(1);
  const Clustering c = KmeansClusterer(config::KmeansConfig{}).cluster(points, 5, rng);
  for (auto _ : state) benchmark::DoNotOptimize(silhouetteScore(points, c.labels, 5));
}
BENCHMARK(BM_Silhouette)->Arg(100)->Unit(benchmark::kMicrosecond);

// The whole Table III: 1000 deployments x five settings, SSE and silhouette.
void BM_Table3(benchmark::State& state) {
  const Scenario scenario{config::ScenarioConfig{}};
  const auto settings = table3Settings(scenario.config.association);
  const auto runs = static_cast<std::uint64_t>(state.range(0));
  for (auto _ : state) {
    double sse = 0.0;
    for (std::uint64_t run = 0; run < runs; ++run)
      sse += compareClusterers(scenario.config.world, settings, 1, run).scores[0].sse;
    benchmark::DoNotOptimize(sse);
  }
  // A label, not a counter: the CSV reporter needs every run to share the first run's counters.
  state.SetLabel(std::to_string(runs) + " deployments x 5 settings + SSE + SC");
}
BENCHMARK(BM_Table3)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
