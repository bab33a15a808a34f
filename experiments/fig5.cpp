#include "fig5.hpp"

#include "process.hpp"

#include "swarmtrack/io/output.hpp"

#include <iostream>

namespace swarmtrack::experiments::fig5 {

namespace {

constexpr std::size_t kPrefix = std::string_view("dynamic-").size();  // scenario name = dynamic-<clusterer>

std::string clustererOf(const SweepAggregate& a) { return a.scenario.substr(kPrefix); }

}  // namespace

Result compute(const CommonOptions& options) {
  Result result;
  result.seeds = options.runs > 0 ? options.runs : (options.quick ? 2 : 30);
  for (const char* clusterer : {"ceta", "kmeans", "fcm"}) {
    config::ScenarioConfig scenario = loadRepositoryScenario("dynamic");
    scenario.association.clusterer = clusterer;
    scenario.name = std::string("dynamic-") + clusterer;
    if (options.quick) scenario.time.max_steps = 400;
    result.scenarios.push_back(scenario);
  }
  result.seedList = seedRange(options.seed, result.seeds);
  result.sweep = runSweepWithProgress("fig5", result.scenarios, result.seedList, options.out, options.threads);
  result.aggregates = aggregateSweep(result.scenarios, result.sweep);
  return result;
}

Checks judge(const Result& result) {
  const auto& a = result.aggregates;
  const bool cetaLowest = a[0].meanInterference.mean <= a[1].meanInterference.mean &&
                          a[0].meanInterference.mean <= a[2].meanInterference.mean;
  const bool overlapping = a[0].meanInterferenceDbm.high >= a[1].meanInterferenceDbm.low &&
                           a[1].meanInterferenceDbm.high >= a[0].meanInterferenceDbm.low;
  std::string finding =
      cetaLowest ? "has the lowest mean interference here" : "does not have the lowest mean interference here";
  if (overlapping) {
    finding += cetaLowest ? ", but not significantly: the CETA and k-means intervals overlap"
                          : " (the CETA and k-means intervals overlap)";
  }
  return {{"Fig. 5: CETA gives the lowest average total interference",
           cetaLowest && !overlapping ? "reproduced" : "differs", "CETA " + finding + "."}};
}

std::string markdown(const Result& result, const Checks& checks) {
  report::Table table({"clusterer", "interference (dBm)", "steps", "switches/UAV"});
  for (const auto& a : result.aggregates) {
    table.row({clustererOf(a), formatInterval(a.meanInterferenceDbm, 2), formatInterval(a.completionStep, 0),
               formatInterval(a.averageSwitches, 2)});
  }
  return "# F5: interference with three clusterers in the dynamic approach (Fig. 5)\n\n" +
         std::to_string(result.seeds) +
         " seeds each. Paper: CETA gives the lowest average total interference (its sub-swarms are the most "
         "compact).\n\n" +
         table.text() + "\n" + report::verdictLine(checks.at(0), ": ") + "\n" + report::image("Fig. 5", "fig5.png") +
         "\n";
}

void write(const Result& result, const Checks& checks, const std::filesystem::path& out) {
  writeSweepAggregate(out, result.aggregates, result.sweep, result.seedList);
  nlohmann::json json = nlohmann::json::array();
  for (const auto& a : result.aggregates) {
    json.push_back({{"clusterer", clustererOf(a)},
                    {"interference_dbm", a.meanInterferenceDbm.mean},
                    {"interference_dbm_ci", {a.meanInterferenceDbm.low, a.meanInterferenceDbm.high}},
                    {"steps", a.completionStep.mean},
                    {"switches", a.averageSwitches.mean}});
  }
  io::writeJson(out / "fig5.json", json);
  io::writeFileAtomically(out / "report.md", markdown(result, checks));
}

namespace {

void run(const CommonOptions& options) {
  const Result result = compute(options);
  const Checks checks = judge(result);
  write(result, checks, options.out);
  plot("plot_fig5.py", {options.out});
  std::cout << markdown(result, checks);
}

}  // namespace

Target target() {
  return commonTarget("fig5", "Fig. 5: interference vs time with CETA, k-means and FCM", "results/fig5", run);
}

}  // namespace swarmtrack::experiments::fig5
