#pragma once
// Sweeps: many seeded runs of scenarios over a grid of overrides.
//
// A sweep is one deterministic, ordered run list (SweepPlan): groups
// (scenario, grid point) in that order, each with every seed. Run i writes
// only OUT/<group folder>/seed-<S>/, so whoever runs it (a thread, an MPI
// rank, a shard) writes the same files. A run is written into a hidden
// temporary folder beside its own and renamed into place when complete: a
// folder seed-<S> holding summary.json is a finished run (a rerun skips it),
// one holding failure.json a failed run (a rerun tries it again), and no other
// state is ever visible. The aggregate is read back from the run folders.

#include "swarmtrack/core/config/archive.hpp"
#include "swarmtrack/core/statistics.hpp"
#include "swarmtrack/engine/engine.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace swarmtrack {

/// (key, value) pairs of one grid point, in the grid's key order.
using GridPoint = std::vector<std::pair<std::string, std::string>>;

/// One `--grid key=v1,v2,...`: a key and its values, in the order given.
struct GridAxis {
  std::string key;
  std::vector<std::string> values;
};

/// Parses "key=v1,v2,..." (commas inside [] or {} belong to a value);
/// config::ConfigError naming the flag otherwise.
GridAxis parseGridAxis(const std::string& text);

/// The folder of a grid point: "key=value" pairs joined by ',', every byte
/// outside [A-Za-z0-9._=-] written as %XX (so ',' and '/' in a value are
/// %2C and %2F): never empty, never "." or "..", never a path. ConfigError
/// when longer than 200 bytes.
std::string gridFolderName(const GridPoint& point);

/// One (scenario, grid point) of a sweep.
struct SweepGroup {
  config::ScenarioConfig config;  ///< resolved, grid point applied
  GridPoint grid;                 ///< empty without a grid
  std::filesystem::path folder;   ///< under --out: [<grid point>/]<scenario name>
};

/// The run list. Run i is seed seeds[i % seeds.size()] of group
/// i / seeds.size(); groups are ordered scenario-major, then grid point (the
/// first grid key varies slowest).
struct SweepPlan {
  std::vector<std::string> gridKeys;
  std::vector<SweepGroup> groups;
  std::vector<std::uint64_t> seeds;

  [[nodiscard]] std::size_t runCount() const { return groups.size() * seeds.size(); }
  [[nodiscard]] const SweepGroup& groupOf(std::size_t run) const { return groups[run / seeds.size()]; }
  [[nodiscard]] std::uint64_t seedOf(std::size_t run) const { return seeds[run % seeds.size()]; }
  /// The run's folder under --out: <group folder>/seed-<S>.
  [[nodiscard]] std::filesystem::path runFolder(std::size_t run) const;
};

/// Every file at every grid point (the cartesian product of `grid`), each
/// loaded with `sets` and then the point's overrides. ConfigError for a bad
/// file, override, name or seed list. `extra`: user variants' names (UserVariants::choices).
SweepPlan planSweep(const std::vector<std::string>& files, const std::vector<config::Override>& sets,
                    const std::vector<GridAxis>& grid, const std::vector<std::uint64_t>& seeds,
                    const config::ExtraChoices& extra = {});
/// Scenarios given as configs, no grid.
SweepPlan planSweep(const std::vector<config::ScenarioConfig>& scenarios, const std::vector<std::uint64_t>& seeds);

/// The runs of shard `index` of `count` (1-based): run i where
/// i % count == index - 1. All runs for 1 of 1.
std::vector<std::size_t> shardRuns(const SweepPlan& plan, int index, int count);

/// Checks that `out` holds nothing but runs of this plan's configurations
/// (each group folder keeps its config in sweep-config.yaml), then writes the
/// stamps and OUT/sweep.json (the plan, each group's config as a digest of
/// its stamp: what `merge` compares). ConfigError,
/// before anything is written, otherwise.
void prepareSweepFolder(const SweepPlan& plan, const std::filesystem::path& out);

/// The plan a sweep folder was prepared for (its sweep.json; each group's
/// config from its stamp), and that file's text. ConfigError when `out` holds
/// no sweep.json.
std::pair<SweepPlan, std::string> readSweepPlan(const std::filesystem::path& out);

/// What became of one run.
enum class RunStatus { kRan, kResumed, kFailed };
struct RunReport {
  RunStatus status = RunStatus::kRan;
  double seconds = 0.0;  ///< wall time of the run and its writing (0 when resumed)
};

/// Executes runs of a plan into `out`. Immutable; `execute` may be called from
/// several threads and processes at once for distinct runs.
class SweepExecutor {
 public:
  /// `variants`: the user variants the plan's configs may name (engine.hpp).
  SweepExecutor(const SweepPlan& plan, std::filesystem::path out, bool recordTrajectories,
                std::shared_ptr<const UserVariants> variants = nullptr);
  /// Runs `run` unless its folder holds a finished run. A run that throws or
  /// yields a non-finite result is written as failed (failure.json with the
  /// error); only a failure to write throws.
  [[nodiscard]] RunReport execute(std::size_t run) const;
  [[nodiscard]] const SweepPlan& plan() const { return plan_; }

 private:
  SweepPlan plan_;
  std::filesystem::path out_;
  bool recordTrajectories_;
  std::vector<Engine> engines_;  ///< one per group
};

/// Runs `runs` on `threads` threads, dynamically (one run at a time), calling
/// `done(run, report)` from one thread at a time.
void runLocally(const SweepExecutor& executor, const std::vector<std::size_t>& runs, int threads,
                const std::function<void(std::size_t, const RunReport&)>& done);

/// A run that failed, named by its group and seed.
struct FailedRun {
  std::size_t group = 0;
  std::uint64_t seed = 0;
  std::string error;
};

struct SweepResult {
  /// summaries[g][j]: group g, seed j (seeds in the plan's order); a failed
  /// run's entry is left default.
  std::vector<std::vector<RunSummary>> summaries;
  std::vector<FailedRun> failed;  ///< in run-list order
  int resumed = 0;                ///< runs read back instead of run (set by runSweep)
};

/// Every run of the plan read back from its folder in the first of `folders`
/// that holds it finished or failed. ConfigError naming the missing runs when
/// some folder holds neither.
SweepResult collectSweep(const SweepPlan& plan, const std::vector<std::filesystem::path>& folders);

/// Removes what killed writers left behind in `out` and the plan's group
/// folders (names with ".tmp-"). Call only when no other process writes there.
void removeTemporaries(const SweepPlan& plan, const std::filesystem::path& out);

struct SweepOptions {
  int threads = 1;
  bool recordTrajectories = false;  ///< trajectories cost disk; off by default in sweeps
  /// Called (from one thread at a time) after each run: (done, total, resumed).
  std::function<void(int, int, int)> progress;
};

/// The whole plan on this machine: prepare, run, collect. Throws
/// std::runtime_error naming the first failed run when any failed (the
/// experiments' sweeps must all succeed; the CLI reports failures instead).
SweepResult runSweep(const std::vector<config::ScenarioConfig>& scenarios, const std::vector<std::uint64_t>& seeds,
                     const std::filesystem::path& out, const SweepOptions& options);

/// Per-metric mean and 95 % interval over a group's finished runs.
struct SweepAggregate {
  std::string scenario;
  GridPoint grid;
  int runs = 0;                                                 ///< finished runs
  int failed = 0;                                               ///< failed runs (not in the means)
  std::vector<std::pair<std::uint64_t, std::string>> failures;  ///< (seed, error)
  MeanInterval completionStep, completed, averageSwitches, reassociations, collisionsUavUav, collisionsUavObstacle,
      collisionsUavJammer, meanInterference, meanInterferenceDbm, meanJamming, meanJammingDbm, meanSinrDb, meanOutage;
};

std::vector<SweepAggregate> aggregateSweep(const SweepPlan& plan, const SweepResult& result);
/// The same for a plan of `scenarios` without a grid.
std::vector<SweepAggregate> aggregateSweep(const std::vector<config::ScenarioConfig>& scenarios,
                                           const SweepResult& result);

/// aggregate.json, aggregate.md and runs.csv under `out` (one column per grid
/// key; a failed run is a row with status "failed" and empty metrics).
void writeSweepAggregate(const std::filesystem::path& out, const std::vector<SweepAggregate>& aggregates,
                         const SweepResult& result, const std::vector<std::uint64_t>& seeds);

}  // namespace swarmtrack
