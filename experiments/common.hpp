#pragma once
// Shared pieces of the experiment drivers (SPEC §7).

#include "report.hpp"
#include "target.hpp"

#include "swarmtrack/engine/scenario_config.hpp"
#include "swarmtrack/engine/sweep.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace swarmtrack::experiments {

/// Options every engine-based `repro` target understands.
struct CommonOptions {
  std::string out;         ///< output directory
  std::uint64_t seed = 1;  ///< first seed
  int runs = 0;            ///< seeds per setting (0: the target's default)
  int threads = 2;         ///< worker threads for sweeps
  bool quick = false;      ///< a small version for tests (few seeds, short runs)
};

/// Adds --out, --seed, --runs, --threads, --quick to a target's subcommand.
void addCommonOptions(CLI::App& command, CommonOptions& options, const std::string& defaultOut);

/// A target whose options are the common ones (defaulting --out to `defaultOut`).
Target commonTarget(std::string name, std::string help, std::string defaultOut,
                    std::function<void(const CommonOptions&)> run);

/// A scenario file of the repository's scenarios/ folder.
config::ScenarioConfig loadRepositoryScenario(const std::string& name);

/// Seeds seed, seed+1, ..., seed+count-1.
std::vector<std::uint64_t> seedRange(std::uint64_t first, int count);

/// A sweep with a progress line on stderr labelled `label`.
SweepResult runSweepWithProgress(const std::string& label, const std::vector<config::ScenarioConfig>& scenarios,
                                 const std::vector<std::uint64_t>& seeds, const std::filesystem::path& out,
                                 int threads);

}  // namespace swarmtrack::experiments
