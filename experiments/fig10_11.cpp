#include "fig10_11.hpp"

#include "process.hpp"

#include "swarmtrack/io/output.hpp"

#include <cmath>
#include <iostream>
#include <span>

namespace swarmtrack::experiments::fig10_11 {

namespace {

const char* const kApproaches[] = {"dynamic", "coop06", "fpc", "uniform"};
constexpr std::size_t kApproachCount = std::size(kApproaches);
// Table IV of the paper: steps and average target switches.
const double kPaperSteps[] = {1481, 1746, 1943, 2214};
const double kPaperSwitches[] = {2.12, 3.46, 3.9, 4.1};
const double kJammerOffsets[] = {3.0, 6.0, 12.0, 20.0};
constexpr const char* kHolds = "holds";
constexpr const char* kDoesNotHold = "does not hold";

// Runs one sweep into OUT/<name>; `label` names it on the progress line.
Sweep sweepInto(std::string name, const std::string& label, std::vector<config::ScenarioConfig> scenarios,
                std::vector<std::uint64_t> seeds, const CommonOptions& options) {
  Sweep sweep{std::move(name), std::move(scenarios), std::move(seeds), {}, {}};
  sweep.runs = runSweepWithProgress("fig10-11 " + label, sweep.scenarios, sweep.seeds,
                                    std::filesystem::path(options.out) / sweep.name, options.threads);
  sweep.aggregates = aggregateSweep(sweep.scenarios, sweep.runs);
  return sweep;
}

std::vector<config::ScenarioConfig> approachScenarios(config::ChannelPlan plan, bool quick) {
  std::vector<config::ScenarioConfig> scenarios;
  for (const char* approach : kApproaches) {
    config::ScenarioConfig scenario = loadRepositoryScenario(approach);
    scenario.channel.plan = plan;
    scenario.name = std::string(approach) + "-" + config::nameOf(plan, config::kChannelPlanNames);
    if (quick) scenario.time.max_steps = 400;
    scenarios.push_back(scenario);
  }
  return scenarios;
}

// The default offset direction (left 6, up 3) scaled to each distance.
std::vector<config::ScenarioConfig> offsetScenarios(bool quick) {
  std::vector<config::ScenarioConfig> scenarios;
  const double defaultLength = std::hypot(6.0, 3.0);
  for (double offset : kJammerOffsets) {
    for (const char* approach : kApproaches) {
      config::ScenarioConfig scenario = loadRepositoryScenario(approach);
      scenario.world.jammer.offset_left = 6.0 * offset / defaultLength;
      scenario.world.jammer.offset_up = 3.0 * offset / defaultLength;
      scenario.name = std::string(approach) + "-jam" + formatNumber(offset, 0);
      if (quick) scenario.time.max_steps = 400;
      scenarios.push_back(scenario);
    }
  }
  return scenarios;
}

double reduction(double ours, double baseline) { return baseline != 0.0 ? 100.0 * (1.0 - ours / baseline) : 0.0; }

// `dynamic` against one baseline: interference (W), steps, switches, per cent.
struct Reduction {
  double interference, steps, switches;
};

Reduction reductionAgainst(const std::vector<SweepAggregate>& a, std::size_t baseline) {
  return {reduction(a[0].meanInterference.mean, a[baseline].meanInterference.mean),
          reduction(a[0].completionStep.mean, a[baseline].completionStep.mean),
          reduction(a[0].averageSwitches.mean, a[baseline].averageSwitches.mean)};
}

// The claim that `value` grows along kApproaches (dynamic best), with the values as evidence.
Check increasing(std::string name, const std::vector<SweepAggregate>& a, double (*value)(const SweepAggregate&)) {
  bool ordered = true;
  std::string values;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ordered = ordered && (k == 0 || value(a[k]) > value(a[k - 1]));
    values += (k > 0 ? ", " : "") + std::string(kApproaches[k]) + " " + formatSignificant(value(a[k]), 4);
  }
  return {std::move(name), ordered ? kHolds : kDoesNotHold, values};
}

}  // namespace

Result compute(const CommonOptions& options) {
  Result result;
  result.firstSeed = options.seed;
  result.seeds = options.runs > 0 ? options.runs : (options.quick ? 2 : 100);
  result.offsetSeeds = options.quick ? 1 : std::max(10, result.seeds / 5);
  // The paper's two plans (k_channels is the study's: experiments/study.cpp).
  for (const auto& plan : std::span(config::kChannelPlanNames).first(2)) {
    result.plans.push_back(sweepInto(plan.name, plan.name, approachScenarios(plan.value, options.quick),
                                     seedRange(options.seed, result.seeds), options));
  }
  result.offsets = sweepInto("jammer_offset", "jammer offsets", offsetScenarios(options.quick),
                             seedRange(options.seed, result.offsetSeeds), options);
  return result;
}

std::vector<PlanClaims> judge(const Result& result) {
  const double threshold = config::ChannelConfig{}.sinr_threshold_db;
  std::vector<PlanClaims> claims;
  for (const Sweep& plan : result.plans) {
    const auto& a = plan.aggregates;
    const auto sinr = [&](std::size_t k) {
      return Check{std::string("mean SINR of ") + kApproaches[k] + " above the threshold",
                   a[k].meanSinrDb.mean >= threshold ? kHolds : kDoesNotHold,
                   formatNumber(a[k].meanSinrDb.mean, 2) + " dB"};
    };
    claims.push_back(
        {plan.name,
         {increasing("steps dynamic < coop06 < fpc < uniform", a,
                     [](const SweepAggregate& x) { return x.completionStep.mean; }),
          increasing("switches in the same order", a, [](const SweepAggregate& x) { return x.averageSwitches.mean; }),
          increasing("interference in the same order", a,
                     [](const SweepAggregate& x) { return x.meanInterference.mean; }),
          sinr(0), sinr(1)}});
  }
  return claims;
}

namespace {

std::string isOrNot(const Check& check) { return check.verdict == kHolds ? "is" : "is not"; }

// Collision counts summed over the runs (UAV-steps, step-pairs): the safe
// planner's guarantee is that they are 0.
std::string summed(const MeanInterval& perRun, int runs) { return formatNumber(perRun.mean * runs, 0); }

std::string table4(const Sweep& plan) {
  report::Table table({"approach", "steps (paper)", "steps (ours)", "completed", "runs completed",
                       "switches/UAV (paper)", "switches/UAV (ours)", "interference (dBm)", "SINR (dB)", "outage",
                       "UAV-in-box steps", "UAV-jammer collisions", "UAV-UAV collisions"});
  for (std::size_t k = 0; k < plan.aggregates.size(); ++k) {
    const auto& a = plan.aggregates[k];
    const std::string completedRuns = formatNumber(a.completed.mean * a.runs, 0) + " / " + std::to_string(a.runs);
    table.row({kApproaches[k], formatNumber(kPaperSteps[k], 0), formatInterval(a.completionStep, 0),
               formatNumber(a.completed.mean, 2), completedRuns, formatNumber(kPaperSwitches[k], 2),
               formatInterval(a.averageSwitches, 2), formatInterval(a.meanInterferenceDbm, 2),
               formatInterval(a.meanSinrDb, 2), formatNumber(a.meanOutage.mean, 3),
               summed(a.collisionsUavObstacle, a.runs), summed(a.collisionsUavJammer, a.runs),
               summed(a.collisionsUavUav, a.runs)});
  }
  return table.text() +
         "\nCollision columns are sums over the runs (UAV-steps inside a building, UAV-jammer and UAV-UAV "
         "step-pairs closer than r_collide), with the planner's defaults: the safety layer, `hold: follow` and "
         "the escape that lasts until the way is clear (docs/model.md §4).\n";
}

std::string planSection(const Sweep& plan, const PlanClaims& claims) {
  report::Table headline({"baseline", "interference (W)", "steps", "switches"});
  for (std::size_t k = 1; k < plan.aggregates.size(); ++k) {
    const Reduction r = reductionAgainst(plan.aggregates, k);
    headline.row({kApproaches[k], formatNumber(r.interference, 1) + " %", formatNumber(r.steps, 1) + " %",
                  formatNumber(r.switches, 1) + " %"});
  }
  const Checks& c = claims.checks;
  return "## Channel plan `" + plan.name + "`\n\n" + table4(plan) +
         "\nHeadline (H), reduction of `dynamic` against each baseline (paper: 28 % interference, 33 % steps, 48 % "
         "switches, against the weakest baseline):\n\n" +
         headline.text() + "\nClaims: " + c[0].name + " " + c[0].verdict + "; " + c[1].name + " " + c[1].verdict +
         "; " + c[2].name + " " + c[2].verdict + "; mean SINR of dynamic " + isOrNot(c[3]) +
         " above the 3 dB threshold (" + c[3].evidence + "), of coop06 " + isOrNot(c[4]) + " (" + c[4].evidence +
         ").\n\n" + report::image("Fig. 10 and 11, " + plan.name, "fig10_11_" + plan.name + ".png") + "\n\n";
}

std::string offsetSection(const Result& result) {
  std::vector<std::string> header{"offset (m)"};
  for (const char* approach : kApproaches)
    header.push_back(std::string(approach) + ": interference dBm, jamming dBm, steps");
  report::Table table(header);
  for (std::size_t o = 0; o < std::size(kJammerOffsets); ++o) {
    std::vector<std::string> row{formatNumber(kJammerOffsets[o], 0)};
    for (std::size_t k = 0; k < kApproachCount; ++k) {
      const auto& a = result.offsets.aggregates[o * kApproachCount + k];
      row.push_back(formatNumber(a.meanInterferenceDbm.mean, 2) + ", " + formatNumber(a.meanJammingDbm.mean, 1) + ", " +
                    formatNumber(a.completionStep.mean, 0));
    }
    table.row(row);
  }
  return "## Jammer offset sweep (shared channel, " + std::to_string(result.offsetSeeds) +
         " seeds each; offset along the default direction, left 6 : up 3)\n\n" + table.text() + "\n" +
         report::image("jammer offset", "jammer_offset.png") + "\n";
}

}  // namespace

std::string markdown(const Result& result, const std::vector<PlanClaims>& claims) {
  std::string text = "# F10-11, T4, H: the four approaches (Figs. 10-11, Table IV, abstract)\n\n" +
                     std::to_string(result.seeds) + " seeds per approach (seeds " + std::to_string(result.firstSeed) +
                     ".." + std::to_string(result.firstSeed + static_cast<std::uint64_t>(result.seeds) - 1) +
                     "), mean [95 % interval]. Steps: first step at which every UAV is within d_max of its target "
                     "(max_steps when never).\n\n";
  for (std::size_t p = 0; p < result.plans.size(); ++p) text += planSection(result.plans[p], claims.at(p));
  return text + offsetSection(result);
}

namespace {

nlohmann::json planJson(const Sweep& plan) {
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t k = 0; k < plan.aggregates.size(); ++k) {
    const auto& a = plan.aggregates[k];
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
  nlohmann::json headline = nlohmann::json::array();
  for (std::size_t k = 1; k < plan.aggregates.size(); ++k) {
    const Reduction r = reductionAgainst(plan.aggregates, k);
    headline.push_back({{"baseline", kApproaches[k]},
                        {"interference_pct", r.interference},
                        {"steps_pct", r.steps},
                        {"switches_pct", r.switches}});
  }
  return {{"table4", rows}, {"headline", headline}};
}

nlohmann::json offsetsJson(const Sweep& offsets) {
  nlohmann::json json = nlohmann::json::array();
  for (std::size_t o = 0; o < std::size(kJammerOffsets); ++o) {
    for (std::size_t k = 0; k < kApproachCount; ++k) {
      const auto& a = offsets.aggregates[o * kApproachCount + k];
      json.push_back({{"offset_m", kJammerOffsets[o]},
                      {"approach", kApproaches[k]},
                      {"interference_dbm", a.meanInterferenceDbm.mean},
                      {"jamming_dbm", a.meanJammingDbm.mean},
                      {"steps", a.completionStep.mean},
                      {"switches", a.averageSwitches.mean}});
    }
  }
  return json;
}

}  // namespace

void write(const Result& result, const std::vector<PlanClaims>& claims, const std::filesystem::path& out) {
  nlohmann::json json;
  for (const Sweep& plan : result.plans) {
    writeSweepAggregate(out / plan.name, plan.aggregates, plan.runs, plan.seeds);
    json[plan.name] = planJson(plan);
  }
  writeSweepAggregate(out / result.offsets.name, result.offsets.aggregates, result.offsets.runs, result.offsets.seeds);
  json["jammer_offset"] = offsetsJson(result.offsets);
  json["seeds"] = result.seeds;
  json["first_seed"] = result.firstSeed;
  io::writeJson(out / "fig10_11.json", json);
  io::writeFileAtomically(out / "report.md", markdown(result, claims));
}

namespace {

void run(const CommonOptions& options) {
  const Result result = compute(options);
  const std::vector<PlanClaims> claims = judge(result);
  write(result, claims, options.out);
  plot("plot_fig10_11.py", {options.out});
  std::cout << markdown(result, claims);
}

}  // namespace

Target target() {
  return commonTarget("fig10-11",
                      "Figs. 10-11, Table IV and the headline: four approaches, two channel plans, jammer offsets",
                      "results/fig10-11", run);
}

}  // namespace swarmtrack::experiments::fig10_11
