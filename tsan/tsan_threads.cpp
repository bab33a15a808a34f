// The threaded paths of swarmtrack under ThreadSanitizer (`make tsan`,
// docs/reliability.md): built only with -DSWARMTRACK_TSAN=ON, clang and
// LLVM's OpenMP (libomp, with its TSan tool Archer), in build/tsan.
//   1. the sweep's worker threads (`sweep --threads 2`: runLocally's OpenMP
//      loop over SweepExecutor::execute), paper.yaml, 4 runs of 120 steps;
//   2. the interference tree's OpenMP step (channel.interference: tree),
//      large-1e4.yaml at 20 000 UAVs (above the 16 384 from which the tree's
//      build, the receiver grid and the per-UAV loops of a step run on the
//      threads) for 12 steps with 2 OpenMP threads (the association trigger,
//      checked every 10th step from 5000 UAVs on, runs at step 10).
// Exit 0 when both finish; a race is TSan's report (exit 66 with
// TSAN_OPTIONS=exitcode=66, scripts/tsan.sh).
#include "swarmtrack/core/config/archive.hpp"
#include "swarmtrack/engine/engine.hpp"
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/engine/scenario_config.hpp"
#include "swarmtrack/engine/sweep.hpp"

#include <omp.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace swarmtrack;

config::ScenarioConfig scenario(const std::string& file, const std::vector<std::string>& sets) {
  std::vector<config::Override> overrides;
  for (const auto& set : sets) overrides.push_back(config::parseOverride(set, "--set"));
  return config::loadScenario(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/" + file, overrides);
}

int sweepOnTwoThreads(const std::filesystem::path& out) {
  SweepOptions options;
  options.threads = 2;
  const SweepResult result = runSweep({scenario("paper.yaml", {"time.max_steps=120"})}, {1, 2, 3, 4}, out, options);
  std::printf("sweep: %d runs on 2 threads, %d failed\n", static_cast<int>(result.summaries.at(0).size()),
              static_cast<int>(result.failed.size()));
  return result.failed.empty() ? 0 : 1;
}

int treeStepOnTwoThreads() {
  omp_set_num_threads(2);
  const Engine engine(
      Scenario(scenario("large-1e4.yaml", {"time.max_steps=12", "channel.interference=tree", "world.uavs=20000"})));
  RunOptions options;
  options.recordTrajectories = false;
  const RunResult result = engine.run(options);
  std::printf("tree channel: %d UAVs, %d steps on %d OpenMP threads\n", engine.scenario().config.world.uavs,
              result.summary.steps, omp_get_max_threads());
  return result.summary.steps == 12 ? 0 : 1;
}

}  // namespace

int main() {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("swarmtrack-tsan-" + std::to_string(::getpid()));
  int status = sweepOnTwoThreads(out / "sweep");
  status |= treeStepOnTwoThreads();
  std::filesystem::remove_all(out);
  return status;
}
