// The closing report of a sweep or merge, and the Slurm array script.
#include "commands.hpp"
#include "sweep_backends.hpp"

#include <cstdio>
#include <iostream>

namespace swarmtrack::cli {

int reportSweep(const SweepPlan& plan, const std::filesystem::path& out,
                const std::vector<std::filesystem::path>& folders, int resumed) {
  removeTemporaries(plan, out);
  const SweepResult result = collectSweep(plan, folders);
  const auto aggregates = aggregateSweep(plan, result);
  writeSweepAggregate(out, aggregates, result, plan.seeds);
  std::cout << "swarmtrack " << (resumed < 0 ? "merge" : "sweep") << ": " << plan.groups.size() << " group(s) x "
            << plan.seeds.size() << " seed(s)";
  if (!plan.gridKeys.empty()) std::cout << " (" << plan.gridKeys.size() << " grid key(s))";
  if (resumed >= 0) std::cout << ", " << resumed << " resumed";
  std::cout << ", " << result.failed.size() << " failed\n";
  for (const auto& a : aggregates) {
    std::string label = a.scenario;
    for (const auto& [key, value] : a.grid) label += " " + key + "=" + value;
    std::printf(
        "  %-16s steps %7.1f [%.1f, %.1f]  completed %.2f  switches/UAV %.2f  interference %.2f dBm  "
        "SINR %.2f dB  outage %.3f%s\n",
        label.c_str(), a.completionStep.mean, a.completionStep.low, a.completionStep.high, a.completed.mean,
        a.averageSwitches.mean, a.meanInterferenceDbm.mean, a.meanSinrDb.mean, a.meanOutage.mean,
        a.failed > 0 ? ("  (" + std::to_string(a.failed) + " failed)").c_str() : "");
  }
  for (const auto& failure : result.failed) {
    std::cout << "  failed: " << plan.groups[failure.group].folder.generic_string() << "/seed-" << failure.seed << ": "
              << failure.error << "\n";
  }
  std::cout << "  wrote " << out.string() << "/{aggregate.json, aggregate.md, runs.csv, sweep.json, "
            << (plan.gridKeys.empty() ? "" : "<grid point>/") << "<scenario>/seed-<S>/}\n";
  std::fflush(stdout);
  return result.failed.empty() ? kExitOk : kExitRunsFailed;
}

namespace {

std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

std::string slurmScript(const SweepArguments& arguments) {
  const SweepPlan plan = planFromArguments(arguments);  // checks the sweep before it is submitted
  if (arguments.slurmTasks < 1) {
    throw config::ConfigError("--slurm-tasks = " + std::to_string(arguments.slurmTasks) + ": must be at least 1");
  }
  const auto tasks =
      static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(arguments.slurmTasks), plan.runCount()));
  const std::string out = std::filesystem::absolute(arguments.out).string();
  std::string command = shellQuote(std::filesystem::read_symlink("/proc/self/exe").string()) + " sweep";
  for (const auto& file : arguments.files) command += " " + shellQuote(std::filesystem::absolute(file).string());
  command += " --seeds " + shellQuote(arguments.seeds);
  for (const auto& set : arguments.sets) command += " --set " + shellQuote(set);
  for (const auto& grid : arguments.grids) command += " --grid " + shellQuote(grid);
  command += " --threads " + std::to_string(arguments.threads) + " --out " + shellQuote(out) +
             " --quiet --shard \"${SLURM_ARRAY_TASK_ID}/" + std::to_string(tasks) + "\"";
  const std::string t = std::to_string(arguments.threads);
  return "#!/bin/bash\n"
         "# swarmtrack sweep as a Slurm job array: " +
         std::to_string(plan.runCount()) + " runs in " + std::to_string(tasks) +
         " interleaved shards, all into one --out\n"
         "# (a file system every node sees). Submit with `sbatch FILE`; when every task is done, build the\n"
         "# aggregate with `swarmtrack merge " +
         shellQuote(out) +
         "`, e.g. as `sbatch --dependency=afterany:<job id> --wrap ...`.\n"
         "# A task killed or timed out loses no finished run: resubmit the array and it resumes.\n"
         "#SBATCH --job-name=swarmtrack-sweep\n"
         "#SBATCH --array=1-" +
         std::to_string(tasks) + "\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=" + t +
         "\n#SBATCH --output=swarmtrack-sweep-%A_%a.log\n"
         "set -euo pipefail\n"
         "exec " +
         command + "\n";
}

}  // namespace swarmtrack::cli
