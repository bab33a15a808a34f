#pragma once
// What `sweep` and `merge` share: the arguments of a sweep, how its plan is
// made from them, the closing report, and the MPI backend (built only with
// SWARMTRACK_WITH_MPI).

#include "swarmtrack/engine/sweep.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace swarmtrack::cli {

struct SweepArguments {
  std::vector<std::string> files;
  std::vector<std::string> sets;
  std::vector<std::string> grids;
  std::string seeds = "1..10";
  int threads = 1;
  std::string out;
  std::string shard;  ///< "I/K", empty for the whole list
  bool quiet = false;
  bool slurmScript = false;
  int slurmTasks = 10;
  std::string maxMemory;  ///< --max-memory: the memory limit of each run, empty for the machine's
  std::shared_ptr<const UserVariants> variants;  ///< Invocation::variants (null in the binary)
};

/// The run list of the arguments (files, --set, --grid, --seeds).
SweepPlan planFromArguments(const SweepArguments& arguments);

/// Builds the aggregate of `plan` under `out` from the run folders in
/// `folders` (after removing what killed writers left in `out`), prints the
/// table on stdout and returns 0, or kExitRunsFailed when some runs failed.
/// `resumed` < 0: not a sweep (merge), no resumed count.
int reportSweep(const SweepPlan& plan, const std::filesystem::path& out,
                const std::vector<std::filesystem::path>& folders, int resumed);

/// An sbatch array script that runs the sweep of `arguments` in shards.
std::string slurmScript(const SweepArguments& arguments);

/// The process count mpirun (or srun) started this process with; 0 when not
/// started by one.
int launchedProcessCount();

#ifdef SWARMTRACK_HAVE_MPI
/// The sweep over MPI ranks: rank 0 hands out runs one at a time to every
/// rank's threads (its own included) and writes the aggregate. Returns the
/// exit code, the same on every rank.
int runMpiSweep(const SweepArguments& arguments);
#endif

}  // namespace swarmtrack::cli
