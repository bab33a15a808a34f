#include "common.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <utility>

namespace swarmtrack::experiments {

void addCommonOptions(CLI::App& command, CommonOptions& options, const std::string& defaultOut) {
  options.out = defaultOut;
  command.add_option("--out", options.out, "output directory")->capture_default_str();
  command.add_option("--seed", options.seed, "first seed")->capture_default_str();
  command.add_option("--runs", options.runs, "seeds per setting (0: the target's default)");
  command.add_option("--threads", options.threads, "worker threads (results do not depend on it)")
      ->capture_default_str();
  command.add_flag("--quick", options.quick, "a small, fast version (for tests)");
}

Target commonTarget(std::string name, std::string help, std::string defaultOut,
                    std::function<void(const CommonOptions&)> run) {
  return {std::move(name), std::move(help),
          [defaultOut = std::move(defaultOut), run = std::move(run)](CLI::App& command) {
            auto options = std::make_shared<CommonOptions>();
            addCommonOptions(command, *options, defaultOut);
            return Run([options, run] { run(*options); });
          }};
}

config::ScenarioConfig loadRepositoryScenario(const std::string& name) {
  return config::loadScenario(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}

std::vector<std::uint64_t> seedRange(std::uint64_t first, int count) {
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < count; ++k) seeds.push_back(first + static_cast<std::uint64_t>(k));
  return seeds;
}

SweepResult runSweepWithProgress(const std::string& label, const std::vector<config::ScenarioConfig>& scenarios,
                                 const std::vector<std::uint64_t>& seeds, const std::filesystem::path& out,
                                 int threads) {
  SweepOptions options;
  options.threads = threads;
  options.progress = [label](int done, int total, int resumed) {
    std::fprintf(stderr, "\r%s: %d/%d runs (%d resumed)", label.c_str(), done, total, resumed);
    std::fflush(stderr);
  };
  SweepResult result = runSweep(scenarios, seeds, out, options);
  std::fprintf(stderr, "\n");
  return result;
}

}  // namespace swarmtrack::experiments
