// Whole runs: one `dynamic` run of the paper scenario to completion (goal
// < 0.2 s on one core), each approach's run, and the 100-seed x 4-approach
// sweep on 2 threads (goal < 1 minute). Sweeps write to a temp directory.
#include "swarmtrack/engine/engine.hpp"
#include "swarmtrack/engine/scenario_config.hpp"
#include "swarmtrack/engine/sweep.hpp"

#include <benchmark/benchmark.h>

#include <unistd.h>
#include <filesystem>

using namespace swarmtrack;

namespace {

config::ScenarioConfig approach(const std::string& name) {
  return config::loadScenario(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}

void runApproach(benchmark::State& state, const std::string& name) {
  const Engine engine{Scenario(approach(name))};
  RunOptions options;
  options.recordTrajectories = false;
  int steps = 0;
  for (auto _ : state) {
    options.seed = 1;
    const RunResult result = engine.run(options);
    steps = result.summary.steps;
    benchmark::DoNotOptimize(result.summary.meanInterference);
  }
  state.counters["steps"] = steps;
  state.counters["us_per_step"] = benchmark::Counter(
      static_cast<double>(steps) * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_RunDynamic(benchmark::State& state) { runApproach(state, "dynamic"); }
void BM_RunCoop06(benchmark::State& state) { runApproach(state, "coop06"); }
void BM_RunFpc(benchmark::State& state) { runApproach(state, "fpc"); }
void BM_RunUniform(benchmark::State& state) { runApproach(state, "uniform"); }

void BM_Sweep100SeedsFourApproaches(benchmark::State& state) {
  std::vector<config::ScenarioConfig> scenarios;
  for (const char* name : {"dynamic", "coop06", "fpc", "uniform"}) scenarios.push_back(approach(name));
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = 1; s <= 100; ++s) seeds.push_back(s);
  const auto out = std::filesystem::temp_directory_path() / ("swarmtrack-bench-sweep-" + std::to_string(::getpid()));
  for (auto _ : state) {
    std::filesystem::remove_all(out);
    SweepOptions options;
    options.threads = static_cast<int>(state.range(0));
    const SweepResult result = runSweep(scenarios, seeds, out, options);
    benchmark::DoNotOptimize(result.summaries.size());
  }
  std::filesystem::remove_all(out);
}

}  // namespace

BENCHMARK(BM_RunDynamic)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_RunCoop06)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_RunFpc)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_RunUniform)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_Sweep100SeedsFourApproaches)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK_MAIN();
