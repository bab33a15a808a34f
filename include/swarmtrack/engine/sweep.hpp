#pragma once
// Many runs in parallel on one machine: every (scenario, seed) pair is an
// independent deterministic run, so results do not depend on the thread count.
// Output: OUT/<scenario name>/seed-<S>/ per run. Resumable: a run whose
// summary.json exists is read back, not run again.

#include "swarmtrack/core/statistics.hpp"
#include "swarmtrack/engine/engine.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace swarmtrack {

struct SweepOptions {
  int threads = 1;
  bool recordTrajectories = false;  ///< trajectories cost disk; off by default in sweeps
  /// Called (from one thread at a time) after each run: (done, total, resumed).
  std::function<void(int, int, int)> progress;
};

struct SweepResult {
  /// summaries[k][j]: scenario k, seed j (seeds in the order given).
  std::vector<std::vector<RunSummary>> summaries;
  int resumed = 0;  ///< runs read back instead of run
};

/// The directory of one run of a sweep.
std::filesystem::path sweepRunDirectory(const std::filesystem::path& out, const std::string& scenario,
                                        std::uint64_t seed);

SweepResult runSweep(const std::vector<config::ScenarioConfig>& scenarios, const std::vector<std::uint64_t>& seeds,
                     const std::filesystem::path& out, const SweepOptions& options);

/// Per-metric mean and 95 % interval over seeds, one entry per scenario.
struct SweepAggregate {
  std::string scenario;
  int runs = 0;
  MeanInterval completionStep, completed, averageSwitches, reassociations, collisionsUavUav, collisionsUavObstacle,
      collisionsUavJammer, meanInterference, meanInterferenceDbm, meanJamming, meanJammingDbm, meanSinrDb, meanOutage;
};

std::vector<SweepAggregate> aggregateSweep(const std::vector<config::ScenarioConfig>& scenarios,
                                           const SweepResult& result);

/// aggregate.json, aggregate.md and runs.csv under `out`.
void writeSweepAggregate(const std::filesystem::path& out, const std::vector<SweepAggregate>& aggregates,
                         const SweepResult& result, const std::vector<std::uint64_t>& seeds);

}  // namespace swarmtrack
