// `swarmtrack merge DIR... [--out M]`: the aggregate of a sweep run in shards.
#include "commands.hpp"
#include "sweep_backends.hpp"

#include "swarmtrack/engine/sweep.hpp"

#include <unistd.h>

#include <iostream>

namespace swarmtrack::cli {

namespace {

// Copies run `relative` from `from` into `into`, through a hidden temporary
// folder renamed into place, as a sweep writes it.
void adoptRun(const std::filesystem::path& from, const std::filesystem::path& into,
              const std::filesystem::path& relative) {
  const auto target = into / relative;
  const auto temporary =
      target.parent_path() / ("." + target.filename().string() + ".tmp-merge-" + std::to_string(::getpid()));
  std::filesystem::create_directories(target.parent_path());
  std::filesystem::remove_all(temporary);
  std::filesystem::copy(from / relative, temporary, std::filesystem::copy_options::recursive);
  std::filesystem::remove_all(target);
  std::filesystem::rename(temporary, target);
}

bool finished(const std::filesystem::path& folder) { return std::filesystem::exists(folder / "summary.json"); }
bool recorded(const std::filesystem::path& folder) {
  return finished(folder) || std::filesystem::exists(folder / "failure.json");
}

int runMerge(const std::vector<std::string>& dirs, const std::string& outOption) {
  const std::filesystem::path out = outOption.empty() ? dirs.front() : outOption;
  const auto [plan, text] = readSweepPlan(dirs.front());
  for (std::size_t d = 1; d < dirs.size(); ++d) {
    if (readSweepPlan(dirs[d]).second != text) {
      throw config::ConfigError("merge: " + dirs[d] + " holds a different sweep than " + dirs.front() +
                                " (their sweep.json differ: other files, --set, --grid or --seeds)");
    }
  }
  if (!std::filesystem::exists(out / "sweep.json")) prepareSweepFolder(plan, out);
  if (readSweepPlan(out).second != text) {
    throw config::ConfigError("merge: --out " + out.string() + " holds a different sweep than " + dirs.front());
  }
  // Each run from the first folder that finished it (else that recorded its failure).
  for (std::size_t run = 0; run < plan.runCount(); ++run) {
    const auto relative = plan.runFolder(run);
    if (finished(out / relative)) continue;
    for (const bool wantFinished : {true, false}) {
      const auto from = std::find_if(dirs.begin(), dirs.end(), [&](const std::string& dir) {
        return wantFinished ? finished(dir / relative) : recorded(dir / relative);
      });
      if (from == dirs.end()) continue;
      if (std::filesystem::path(*from) / relative != out / relative) adoptRun(*from, out, relative);
      break;
    }
  }
  return reportSweep(plan, out, {out}, -1);
}

}  // namespace

void addMergeCommand(CLI::App& app, Invocation& invocation) {
  auto* command =
      app.add_subcommand("merge", "Build a sweep's aggregate from the folders its shards wrote (refuses mixed sweeps)");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  command->add_option("dirs", *dirs, "the shards' --out folders (one if they shared it)")->required();
  command->add_option("--out", *out, "where the merged sweep goes (default: the first folder)");
  command->callback([&invocation, dirs, out] { invocation.run = [dirs, out] { return runMerge(*dirs, *out); }; });
}

}  // namespace swarmtrack::cli
