// `swarmtrack sweep FILE... --seeds A..B --threads T --out DIR`.
#include "commands.hpp"

#include "swarmtrack/core/config/archive.hpp"
#include "swarmtrack/engine/sweep.hpp"

#include <cstdio>
#include <iostream>
#include <stdexcept>

namespace swarmtrack::cli {

std::vector<std::uint64_t> parseSeedRange(const std::string& text) {
  const config::ConfigError bad("--seeds = " + text + ": expected A..B with A <= B (at most 10^6 seeds) or one seed");
  const auto dots = text.find("..");
  std::uint64_t first = 0;
  std::uint64_t last = 0;
  try {  // std::stoull's own exceptions: not a number, or out of range
    if (dots == std::string::npos) return {std::stoull(text)};
    first = std::stoull(text.substr(0, dots));
    last = std::stoull(text.substr(dots + 2));
  } catch (const std::logic_error&) {
    throw bad;
  }
  if (last < first || last - first >= 1000000) throw bad;
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = first; s <= last; ++s) seeds.push_back(s);
  return seeds;
}

namespace {

int runSweepCommand(const std::vector<std::string>& files, const std::string& seedText, int threads,
                    const std::string& out, bool quiet) {
  const std::vector<std::uint64_t> seeds = parseSeedRange(seedText);
  if (threads < 1) throw config::ConfigError("--threads = " + std::to_string(threads) + ": must be at least 1");
  std::vector<config::ScenarioConfig> scenarios;
  for (const auto& file : files) scenarios.push_back(config::loadScenario(file));
  SweepOptions options;
  options.threads = threads;
  if (!quiet) {
    options.progress = [](int done, int total, int resumed) {
      std::fprintf(stderr, "\rsweep: %d/%d runs done (%d resumed)", done, total, resumed);
      std::fflush(stderr);
    };
  }
  const SweepResult result = runSweep(scenarios, seeds, out, options);
  if (!quiet) std::fprintf(stderr, "\n");
  const auto aggregates = aggregateSweep(scenarios, result);
  writeSweepAggregate(out, aggregates, result, seeds);
  std::cout << "swarmtrack sweep: " << scenarios.size() << " scenario(s) x " << seeds.size() << " seed(s), "
            << result.resumed << " resumed\n";
  for (const auto& a : aggregates) {
    std::printf(
        "  %-16s steps %7.1f [%.1f, %.1f]  completed %.2f  switches/UAV %.2f  interference %.2f dBm  "
        "SINR %.2f dB  outage %.3f\n",
        a.scenario.c_str(), a.completionStep.mean, a.completionStep.low, a.completionStep.high, a.completed.mean,
        a.averageSwitches.mean, a.meanInterferenceDbm.mean, a.meanSinrDb.mean, a.meanOutage.mean);
  }
  std::cout << "  wrote " << out << "/{aggregate.json, aggregate.md, runs.csv, <scenario>/seed-<S>/}\n";
  return kExitOk;
}

}  // namespace

void addSweepCommand(CLI::App& app, Invocation& invocation) {
  auto* command = app.add_subcommand("sweep", "Many seeded runs in parallel, with mean and 95 % intervals (resumable)");
  auto files = std::make_shared<std::vector<std::string>>();
  auto seeds = std::make_shared<std::string>("1..10");
  auto threads = std::make_shared<int>(1);
  auto out = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  command->add_option("files", *files, "scenario YAML files")->required();
  command->add_option("--seeds", *seeds, "seed range A..B (inclusive)");
  command->add_option("--threads", *threads, "worker threads (results do not depend on it)");
  command->add_option("--out", *out, "output directory")->required();
  command->add_flag("--quiet", *quiet, "no progress line");
  command->callback([&invocation, files, seeds, threads, out, quiet] {
    invocation.run = [=] { return runSweepCommand(*files, *seeds, *threads, *out, *quiet); };
  });
}

}  // namespace swarmtrack::cli
