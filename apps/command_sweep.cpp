// `swarmtrack sweep FILE... --seeds A..B [--set k=v]... [--grid k=v1,v2]...
//  [--threads T] [--shard I/K | under mpirun] --out DIR`.
#include "commands.hpp"
#include "sweep_backends.hpp"
#include "sweep_progress.hpp"

#include "swarmtrack/core/config/archive.hpp"
#include "swarmtrack/engine/memory.hpp"
#include "swarmtrack/engine/sweep.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>

namespace swarmtrack::cli {

std::vector<std::uint64_t> parseSeedRange(const std::string& text) {
  const config::ConfigError bad("--seeds = " + text + ": expected A..B with A <= B (at most 10^6 seeds) or one seed");
  const auto dots = text.find("..");
  std::uint64_t first = 0;
  std::uint64_t last = 0;
  if (dots == std::string::npos) return {parseSeed(text, "--seeds")};
  first = parseSeed(text.substr(0, dots), "--seeds");
  last = parseSeed(text.substr(dots + 2), "--seeds");
  if (last < first || last - first >= 1000000) throw bad;
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = first; s <= last; ++s) seeds.push_back(s);
  return seeds;
}

SweepPlan planFromArguments(const SweepArguments& arguments) {
  std::vector<GridAxis> grid;
  for (const auto& text : arguments.grids) grid.push_back(parseGridAxis(text));
  return planSweep(arguments.files, parseOverrides(arguments.sets), grid, parseSeedRange(arguments.seeds),
                   arguments.variants ? arguments.variants->choices() : config::ExtraChoices{});
}

int launchedProcessCount() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    if (const char* value = std::getenv(name)) return std::max(1, std::atoi(value));
  }
  return 0;
}

namespace {

// "I/K" with 1 <= I <= K (I as $SLURM_ARRAY_TASK_ID of --array=1-K).
std::pair<int, int> parseShard(const std::string& text) {
  if (text.empty()) return {1, 1};
  const config::ConfigError bad("--shard = " + text + ": expected I/K with 1 <= I <= K (e.g. 2/8)");
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw bad;
  try {
    std::size_t used = 0;
    const int index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw bad;
    const int count = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1 || index < 1 || index > count) throw bad;
    return {index, count};
  } catch (const std::logic_error&) {
    throw bad;
  }
}

int runSweepHere(const SweepArguments& arguments, int index, int count) {
  const SweepPlan plan = planFromArguments(arguments);
  for (const auto& group : plan.groups) checkRunMemory(Scenario(group.config).config);  // before any folder
  checkOutputFolder(arguments.out, "--out");
  prepareSweepFolder(plan, arguments.out);
  const SweepExecutor executor(plan, arguments.out, false, arguments.variants);
  const std::vector<std::size_t> runs = shardRuns(plan, index, count);
  SweepProgress progress(runs.size(), 1, arguments.threads, arguments.quiet);
  int resumed = 0;
  runLocally(executor, runs, arguments.threads, [&](std::size_t, const RunReport& report) {
    progress.record(0, report);
    if (report.status == RunStatus::kResumed) ++resumed;
  });
  progress.finish();
  if (count == 1) return reportSweep(plan, arguments.out, {arguments.out}, resumed);
  std::cout << "swarmtrack sweep: shard " << index << "/" << count << ": " << runs.size() << " of " << plan.runCount()
            << " runs done (" << resumed << " resumed, " << progress.failed()
            << " failed); when every shard is done: swarmtrack merge " << arguments.out << "\n";
  return progress.failed() == 0 ? kExitOk : kExitRunsFailed;
}

int runSweepCommand(const SweepArguments& arguments) {
  if (arguments.threads < 1) {
    throw config::ConfigError("--threads = " + std::to_string(arguments.threads) + ": must be at least 1");
  }
  if (arguments.slurmScript) {
    std::cout << slurmScript(arguments);
    return kExitOk;
  }
  const auto [index, count] = parseShard(arguments.shard);
  if (!arguments.maxMemory.empty()) setMemoryLimit(parseMemorySize(arguments.maxMemory, "--max-memory"));
#ifdef SWARMTRACK_HAVE_MPI
  if (launchedProcessCount() > 0) {
    if (count > 1) {
      throw config::ConfigError("--shard = " + arguments.shard + ": under mpirun the ranks share the runs");
    }
    return runMpiSweep(arguments);
  }
#else
  if (launchedProcessCount() > 1) {
    throw config::ConfigError("sweep: started as " + std::to_string(launchedProcessCount()) +
                              " processes (mpirun?), but this build has no MPI (SWARMTRACK_WITH_MPI); run one "
                              "process, or give each its own --shard I/K");
  }
#endif
  return runSweepHere(arguments, index, count);
}

}  // namespace

void addSweepCommand(CLI::App& app, Invocation& invocation) {
  auto* command = app.add_subcommand(
      "sweep", "Many seeded runs over a grid, with mean and 95 % intervals (resumable; threads, MPI or shards)");
  auto arguments = std::make_shared<SweepArguments>();
  command->add_option("files", arguments->files, "scenario YAML files")->required();
  command->add_option("--seeds", arguments->seeds, "seed range A..B (inclusive)");
  addSetOption(command, arguments->sets);
  command
      ->add_option("--grid", arguments->grids,
                   "sweep a field over values: --grid planning.k_att=1,2,4 (repeatable: the cartesian product; "
                   "each point is a folder named by its values)")
      ->allow_extra_args(false);
  command->add_option("--threads", arguments->threads, "worker threads per process (results do not depend on it)");
  command->add_option("--out", arguments->out, "output directory")->required();
  command->add_option("--shard", arguments->shard,
                      "run only slice I of K of the run list (I = 1..K, e.g. $SLURM_ARRAY_TASK_ID/K); "
                      "then `swarmtrack merge`");
  command->add_flag("--slurm-script", arguments->slurmScript,
                    "print an sbatch array script that runs this sweep in --slurm-tasks shards, and exit");
  command->add_option("--slurm-tasks", arguments->slurmTasks, "array tasks of --slurm-script (default 10)");
  command->add_flag("--quiet", arguments->quiet, "no progress line");
  command->add_option("--max-memory", arguments->maxMemory,
                      "memory limit of each run's estimate (e.g. 8G; default: physical memory, RLIMIT_AS)");
  command->callback([&invocation, arguments] {
    arguments->variants = invocation.variants;
    invocation.run = [arguments] { return runSweepCommand(*arguments); };
  });
}

}  // namespace swarmtrack::cli
