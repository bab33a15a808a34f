// F5 (SPEC §7): average total interference vs time with three clusterers
// (CETA, k-means, FCM) inside the dynamic collaboration approach.
#include "common.hpp"
#include "process.hpp"
#include "registry.hpp"

#include "swarmtrack/io/output.hpp"

#include <iostream>

namespace swarmtrack::experiments {

namespace {

int run(const CommonOptions& options) {
  const std::filesystem::path out(options.out);
  const int seeds = options.runs > 0 ? options.runs : (options.quick ? 2 : 30);
  std::vector<config::ScenarioConfig> scenarios;
  for (const char* clusterer : {"ceta", "kmeans", "fcm"}) {
    config::ScenarioConfig scenario = loadRepositoryScenario("dynamic");
    scenario.association.clusterer = clusterer;
    scenario.name = std::string("dynamic-") + clusterer;
    if (options.quick) scenario.time.max_steps = 400;
    scenarios.push_back(scenario);
  }
  const auto seedList = seedRange(options.seed, seeds);
  const SweepResult result = runSweepWithProgress("fig5", scenarios, seedList, out, options.threads);
  const auto aggregates = aggregateSweep(scenarios, result);
  writeSweepAggregate(out, aggregates, result, seedList);

  std::string report = "# F5: interference with three clusterers in the dynamic approach (Fig. 5)\n\n";
  report += std::to_string(seeds) +
            " seeds each. Paper: CETA gives the lowest average total interference "
            "(its sub-swarms are the most compact).\n\n| clusterer | interference (dBm) | steps | switches/UAV "
            "|\n|---|---|---|---|\n";
  nlohmann::json json = nlohmann::json::array();
  for (const auto& a : aggregates) {
    report += "| " + a.scenario.substr(8) + " | " + formatInterval(a.meanInterferenceDbm, 2) + " | " +
              formatInterval(a.completionStep, 0) + " | " + formatInterval(a.averageSwitches, 2) + " |\n";
    json.push_back({{"clusterer", a.scenario.substr(8)},
                    {"interference_dbm", a.meanInterferenceDbm.mean},
                    {"interference_dbm_ci", {a.meanInterferenceDbm.low, a.meanInterferenceDbm.high}},
                    {"steps", a.completionStep.mean},
                    {"switches", a.averageSwitches.mean}});
  }
  const bool cetaLowest = aggregates[0].meanInterference.mean <= aggregates[1].meanInterference.mean &&
                          aggregates[0].meanInterference.mean <= aggregates[2].meanInterference.mean;
  const bool overlapping = aggregates[0].meanInterferenceDbm.high >= aggregates[1].meanInterferenceDbm.low &&
                           aggregates[1].meanInterferenceDbm.high >= aggregates[0].meanInterferenceDbm.low;
  std::string finding =
      cetaLowest ? "has the lowest mean interference here" : "does not have the lowest mean interference here";
  if (overlapping) {
    finding += cetaLowest ? ", but not significantly: the CETA and k-means intervals overlap"
                          : " (the CETA and k-means intervals overlap)";
  }
  report += std::string("\n**Verdict:** ") + (cetaLowest && !overlapping ? "reproduced" : "differs") + ": CETA " +
            finding + ".\n\n![Fig. 5](fig5.png)\n";
  io::writeJson(out / "fig5.json", json);
  io::writeFileAtomically(out / "report.md", report);
  plot("plot_fig5.py", {out.string()});
  std::cout << report;
  return cli::kExitOk;
}

}  // namespace

void registerFig5(CLI::App& repro, cli::Invocation& invocation) {
  auto* command = repro.add_subcommand("fig5", "Fig. 5: interference vs time with CETA, k-means and FCM");
  auto options = std::make_shared<CommonOptions>();
  addCommonOptions(*command, *options, "results/fig5");
  command->callback([&invocation, options] { invocation.run = [options] { return run(*options); }; });
}

}  // namespace swarmtrack::experiments
