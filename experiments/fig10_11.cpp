// F10-11, T4, H (SPEC §7): the four approaches compared over many seeds, for
// a shared channel and per-sub-swarm channels, plus a sweep of the jammer
// offset. Writes Table IV, the headline reductions and Figs. 10-11.
#include "common.hpp"
#include "process.hpp"
#include "registry.hpp"

#include "swarmtrack/io/output.hpp"

#include <cmath>
#include <iostream>

namespace swarmtrack::experiments {

namespace {

const char* const kApproaches[] = {"dynamic", "coop06", "fpc", "uniform"};
// Table IV of the paper: steps and average target switches.
const double kPaperSteps[] = {1481, 1746, 1943, 2214};
const double kPaperSwitches[] = {2.12, 3.46, 3.9, 4.1};
const double kJammerOffsets[] = {3.0, 6.0, 12.0, 20.0};

struct PlanResult {
  std::string plan;
  std::vector<SweepAggregate> aggregates;  // in kApproaches order
};

std::vector<config::ScenarioConfig> approachScenarios(const std::string& plan, const std::string& suffix, bool quick) {
  std::vector<config::ScenarioConfig> scenarios;
  for (const char* approach : kApproaches) {
    config::ScenarioConfig scenario = loadRepositoryScenario(approach);
    scenario.channel.plan = plan;
    scenario.name = std::string(approach) + "-" + suffix;
    if (quick) scenario.time.max_steps = 400;
    scenarios.push_back(scenario);
  }
  return scenarios;
}

double reduction(double ours, double baseline) { return baseline != 0.0 ? 100.0 * (1.0 - ours / baseline) : 0.0; }

std::string verdictOrder(const std::vector<double>& values, bool increasing) {
  bool ordered = true;
  for (std::size_t k = 1; k < values.size(); ++k)
    ordered = ordered && (increasing ? values[k] > values[k - 1] : values[k] < values[k - 1]);
  return ordered ? "holds" : "does not hold";
}

int run(const CommonOptions& options) {
  const std::filesystem::path out(options.out);
  const int seeds = options.runs > 0 ? options.runs : (options.quick ? 2 : 100);
  const int offsetSeeds = options.quick ? 1 : std::max(10, seeds / 5);
  const std::vector<std::uint64_t> seedList = seedRange(options.seed, seeds);

  std::vector<PlanResult> plans;
  for (const std::string plan : {"shared", "per_subswarm"}) {
    const auto scenarios = approachScenarios(plan, plan, options.quick);
    const SweepResult result =
        runSweepWithProgress("fig10-11 " + plan, scenarios, seedList, out / plan, options.threads);
    PlanResult planResult{plan, aggregateSweep(scenarios, result)};
    writeSweepAggregate(out / plan, planResult.aggregates, result, seedList);
    plans.push_back(planResult);
  }

  // Jammer offset sweep (shared channel): the default offset direction (left 6, up 3) scaled to each distance.
  std::vector<config::ScenarioConfig> offsetScenarios;
  const double defaultLength = std::hypot(6.0, 3.0);
  for (double offset : kJammerOffsets) {
    for (const char* approach : kApproaches) {
      config::ScenarioConfig scenario = loadRepositoryScenario(approach);
      scenario.world.jammer.offset_left = 6.0 * offset / defaultLength;
      scenario.world.jammer.offset_up = 3.0 * offset / defaultLength;
      scenario.name = std::string(approach) + "-jam" + formatNumber(offset, 0);
      if (options.quick) scenario.time.max_steps = 400;
      offsetScenarios.push_back(scenario);
    }
  }
  const auto offsetSeedList = seedRange(options.seed, offsetSeeds);
  const SweepResult offsetResult = runSweepWithProgress("fig10-11 jammer offsets", offsetScenarios, offsetSeedList,
                                                        out / "jammer_offset", options.threads);
  const auto offsetAggregates = aggregateSweep(offsetScenarios, offsetResult);
  writeSweepAggregate(out / "jammer_offset", offsetAggregates, offsetResult, offsetSeedList);

  // Table IV, headline and claims.
  nlohmann::json json;
  std::string report = "# F10-11, T4, H: the four approaches (Figs. 10-11, Table IV, abstract)\n\n";
  report += std::to_string(seeds) + " seeds per approach (seeds " + std::to_string(options.seed) + ".." +
            std::to_string(options.seed + static_cast<std::uint64_t>(seeds) - 1) +
            "), mean [95 % interval]. Steps: first step at which every UAV is within d_max of its target "
            "(max_steps when never). Collisions are UAV-UAV step-pairs summed over a run.\n\n";
  for (const auto& plan : plans) {
    report += "## Channel plan `" + plan.plan + "`\n\n";
    report +=
        "| approach | steps (paper) | steps (ours) | completed | switches/UAV (paper) | switches/UAV (ours) | "
        "interference (dBm) | SINR (dB) | outage | UAV-UAV collisions |\n|---|---|---|---|---|---|---|---|---|---|\n";
    nlohmann::json rows = nlohmann::json::array();
    std::vector<double> steps, switches, interference, sinr;
    for (std::size_t k = 0; k < plan.aggregates.size(); ++k) {
      const auto& a = plan.aggregates[k];
      report += std::string("| ") + kApproaches[k] + " | " + formatNumber(kPaperSteps[k], 0) + " | " +
                formatInterval(a.completionStep, 0) + " | " + formatNumber(a.completed.mean, 2) + " | " +
                formatNumber(kPaperSwitches[k], 2) + " | " + formatInterval(a.averageSwitches, 2) + " | " +
                formatInterval(a.meanInterferenceDbm, 2) + " | " + formatInterval(a.meanSinrDb, 2) + " | " +
                formatNumber(a.meanOutage.mean, 3) + " | " + formatNumber(a.collisionsUavUav.mean, 1) + " |\n";
      steps.push_back(a.completionStep.mean);
      switches.push_back(a.averageSwitches.mean);
      interference.push_back(a.meanInterference.mean);
      sinr.push_back(a.meanSinrDb.mean);
      rows.push_back({{"approach", kApproaches[k]},
                      {"steps", a.completionStep.mean},
                      {"steps_ci", {a.completionStep.low, a.completionStep.high}},
                      {"completed", a.completed.mean},
                      {"switches", a.averageSwitches.mean},
                      {"switches_ci", {a.averageSwitches.low, a.averageSwitches.high}},
                      {"interference_w", a.meanInterference.mean},
                      {"interference_dbm", a.meanInterferenceDbm.mean},
                      {"sinr_db", a.meanSinrDb.mean},
                      {"outage", a.meanOutage.mean},
                      {"paper_steps", kPaperSteps[k]},
                      {"paper_switches", kPaperSwitches[k]}});
    }
    report +=
        "\nHeadline (H), reduction of `dynamic` against each baseline (paper: 28 % interference, 33 % steps, "
        "48 % switches, against the weakest baseline):\n\n| baseline | interference (W) | steps | switches "
        "|\n|---|---|---|---|\n";
    nlohmann::json headline = nlohmann::json::array();
    for (std::size_t k = 1; k < plan.aggregates.size(); ++k) {
      const double ri = reduction(interference[0], interference[k]);
      const double rs = reduction(steps[0], steps[k]);
      const double rw = reduction(switches[0], switches[k]);
      report += std::string("| ") + kApproaches[k] + " | " + formatNumber(ri, 1) + " % | " + formatNumber(rs, 1) +
                " % | " + formatNumber(rw, 1) + " % |\n";
      headline.push_back(
          {{"baseline", kApproaches[k]}, {"interference_pct", ri}, {"steps_pct", rs}, {"switches_pct", rw}});
    }
    const double threshold = config::ChannelConfig{}.sinr_threshold_db;
    report += "\nClaims: steps dynamic < coop06 < fpc < uniform " + verdictOrder(steps, true) +
              "; switches in the same order " + verdictOrder(switches, true) + "; interference in the same order " +
              verdictOrder(interference, true) + "; mean SINR of dynamic " + (sinr[0] >= threshold ? "is" : "is not") +
              " above the 3 dB threshold (" + formatNumber(sinr[0], 2) + " dB), of coop06 " +
              (sinr[1] >= threshold ? "is" : "is not") + " (" + formatNumber(sinr[1], 2) + " dB).\n\n";
    report += "![Fig. 10 and 11, " + plan.plan + "](fig10_11_" + plan.plan + ".png)\n\n";
    json[plan.plan] = {{"table4", rows}, {"headline", headline}};
  }
  report += "## Jammer offset sweep (shared channel, " + std::to_string(offsetSeeds) +
            " seeds each; offset along the default direction, left 6 : up 3)\n\n| offset (m) |";
  for (const char* approach : kApproaches)
    report += std::string(" ") + approach + ": interference dBm, jamming dBm, steps |";
  report += "\n|---|---|---|---|---|\n";
  nlohmann::json offsets = nlohmann::json::array();
  for (std::size_t o = 0; o < std::size(kJammerOffsets); ++o) {
    report += "| " + formatNumber(kJammerOffsets[o], 0) + " |";
    for (std::size_t k = 0; k < std::size(kApproaches); ++k) {
      const auto& a = offsetAggregates[o * std::size(kApproaches) + k];
      report += " " + formatNumber(a.meanInterferenceDbm.mean, 2) + ", " + formatNumber(a.meanJammingDbm.mean, 1) +
                ", " + formatNumber(a.completionStep.mean, 0) + " |";
      offsets.push_back({{"offset_m", kJammerOffsets[o]},
                         {"approach", kApproaches[k]},
                         {"interference_dbm", a.meanInterferenceDbm.mean},
                         {"jamming_dbm", a.meanJammingDbm.mean},
                         {"steps", a.completionStep.mean},
                         {"switches", a.averageSwitches.mean}});
    }
    report += "\n";
  }
  report += "\n![jammer offset](jammer_offset.png)\n";
  json["jammer_offset"] = offsets;
  json["seeds"] = seeds;
  json["first_seed"] = options.seed;
  io::writeJson(out / "fig10_11.json", json);
  io::writeFileAtomically(out / "report.md", report);
  plot("plot_fig10_11.py", {out.string()});
  std::cout << report;
  return cli::kExitOk;
}

}  // namespace

void registerFig10_11(CLI::App& repro, cli::Invocation& invocation) {
  auto* command = repro.add_subcommand(
      "fig10-11", "Figs. 10-11, Table IV and the headline: four approaches, two channel plans, jammer offsets");
  auto options = std::make_shared<CommonOptions>();
  addCommonOptions(*command, *options, "results/fig10-11");
  command->callback([&invocation, options] { invocation.run = [options] { return run(*options); }; });
}

}  // namespace swarmtrack::experiments
