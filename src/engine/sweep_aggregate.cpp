// A sweep's aggregate: per group mean and 95 % interval of every metric.
#include "swarmtrack/engine/sweep.hpp"

#include "swarmtrack/io/output.hpp"

#include <sstream>

namespace swarmtrack {

namespace {

// Mean and interval of every metric over `runs` (a group's finished runs).
void fillMetrics(SweepAggregate& a, const std::vector<const RunSummary*>& runs) {
  auto collect = [&](auto field) {
    std::vector<double> values;
    values.reserve(runs.size());
    for (const RunSummary* run : runs) values.push_back(field(*run));
    return meanInterval(values);
  };
  a.runs = static_cast<int>(runs.size());
  a.completionStep = collect([](const RunSummary& r) { return static_cast<double>(r.completionStep); });
  a.completed = collect([](const RunSummary& r) { return r.completed ? 1.0 : 0.0; });
  a.averageSwitches = collect([](const RunSummary& r) { return r.averageSwitches; });
  a.reassociations = collect([](const RunSummary& r) { return static_cast<double>(r.reassociations); });
  a.collisionsUavUav = collect([](const RunSummary& r) { return static_cast<double>(r.collisionsUavUav); });
  a.collisionsUavObstacle = collect([](const RunSummary& r) { return static_cast<double>(r.collisionsUavObstacle); });
  a.collisionsUavJammer = collect([](const RunSummary& r) { return static_cast<double>(r.collisionsUavJammer); });
  a.meanInterference = collect([](const RunSummary& r) { return r.meanInterference; });
  a.meanInterferenceDbm = collect([](const RunSummary& r) { return r.meanInterferenceDbm; });
  a.meanJamming = collect([](const RunSummary& r) { return r.meanJamming; });
  a.meanJammingDbm = collect([](const RunSummary& r) { return r.meanJammingDbm; });
  a.meanSinrDb = collect([](const RunSummary& r) { return r.meanSinrDb; });
  a.meanOutage = collect([](const RunSummary& r) { return r.meanOutage; });
}

nlohmann::json intervalJson(const MeanInterval& m) {
  return {{"mean", m.mean}, {"ci95_low", m.low}, {"ci95_high", m.high}, {"sd", m.sd}, {"n", m.count}};
}

std::string cell(const MeanInterval& m, int precision) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(precision);
  text << m.mean << " [" << m.low << ", " << m.high << "]";
  return text.str();
}

nlohmann::json aggregateJson(const SweepAggregate& a) {
  nlohmann::json entry = {{"scenario", a.scenario}};
  if (!a.grid.empty()) {
    nlohmann::json grid = nlohmann::json::object();
    for (const auto& [key, value] : a.grid) grid[key] = value;
    entry["grid"] = grid;
  }
  nlohmann::json failures = nlohmann::json::array();
  for (const auto& [seed, error] : a.failures) failures.push_back({{"seed", seed}, {"error", error}});
  entry.update({{"runs", a.runs},
                {"failed", a.failed},
                {"failed_runs", failures},
                {"completion_step", intervalJson(a.completionStep)},
                {"completed", intervalJson(a.completed)},
                {"average_switches", intervalJson(a.averageSwitches)},
                {"reassociations", intervalJson(a.reassociations)},
                {"collisions_uav_uav", intervalJson(a.collisionsUavUav)},
                {"collisions_uav_obstacle", intervalJson(a.collisionsUavObstacle)},
                {"collisions_uav_jammer", intervalJson(a.collisionsUavJammer)},
                {"mean_interference_w", intervalJson(a.meanInterference)},
                {"mean_interference_dbm", intervalJson(a.meanInterferenceDbm)},
                {"mean_jamming_dbm", intervalJson(a.meanJammingDbm)},
                {"mean_sinr_db", intervalJson(a.meanSinrDb)},
                {"mean_outage", intervalJson(a.meanOutage)}});
  return entry;
}

std::string markdownTable(const std::vector<SweepAggregate>& aggregates) {
  std::string header = "| scenario |";
  std::string rule = "|---|";
  for (const auto& [key, value] : aggregates.front().grid) {
    header += " " + key + " |";
    rule += "---|";
  }
  std::string markdown = header +
                         " runs | failed | completion step | completed | switches/UAV | interference (dBm) | SINR (dB) "
                         "| outage | UAV-UAV collisions | UAV-obstacle | UAV-jammer |\n" +
                         rule + "---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& a : aggregates) {
    markdown += "| " + a.scenario + " | ";
    for (const auto& [key, value] : a.grid) markdown += value + " | ";
    markdown += std::to_string(a.runs) + " | " + std::to_string(a.failed) + " | " + cell(a.completionStep, 0) + " | " +
                cell(a.completed, 2) + " | " + cell(a.averageSwitches, 2) + " | " + cell(a.meanInterferenceDbm, 2) +
                " | " + cell(a.meanSinrDb, 2) + " | " + cell(a.meanOutage, 3) + " | " + cell(a.collisionsUavUav, 1) +
                " | " + cell(a.collisionsUavObstacle, 1) + " | " + cell(a.collisionsUavJammer, 1) + " |\n";
  }
  return markdown;
}

std::string failureList(const std::vector<SweepAggregate>& aggregates) {
  std::string text;
  for (const auto& a : aggregates) {
    for (const auto& [seed, error] : a.failures) {
      text += "- " + a.scenario;
      for (const auto& [key, value] : a.grid) text += " " + key + "=" + value;
      text += " seed " + std::to_string(seed) + ": " + error + "\n";
    }
  }
  return text.empty() ? text : "\nFailed runs (not in the means):\n\n" + text;
}

// One row per run of the plan: the grid values, the metrics (empty for a
// failed run) and the status.
io::CsvTable runsTable(const std::vector<SweepAggregate>& aggregates, const SweepResult& result,
                       const std::vector<std::uint64_t>& seeds) {
  std::vector<std::string> header{"scenario"};
  for (const auto& [key, value] : aggregates.front().grid) header.push_back(key);
  for (const char* name : {"seed", "completion_step", "completed", "average_switches", "reassociations",
                           "mean_interference_w", "mean_interference_dbm", "mean_sinr_db", "mean_outage",
                           "collisions_uav_uav", "collisions_uav_obstacle", "collisions_uav_jammer", "status"}) {
    header.emplace_back(name);
  }
  io::CsvTable runs(header);
  for (std::size_t k = 0; k < aggregates.size(); ++k) {
    for (std::size_t j = 0; j < seeds.size(); ++j) {
      std::vector<std::string> cells{aggregates[k].scenario};
      for (const auto& [key, value] : aggregates[k].grid) cells.push_back(value);
      cells.push_back(std::to_string(seeds[j]));
      const bool failed = std::any_of(result.failed.begin(), result.failed.end(),
                                      [&](const FailedRun& f) { return f.group == k && f.seed == seeds[j]; });
      const auto& r = result.summaries[k][j];
      for (std::string metric :
           {std::to_string(r.completionStep), std::string(r.completed ? "1" : "0"), io::formatCell(r.averageSwitches),
            std::to_string(r.reassociations), io::formatCell(r.meanInterference), io::formatCell(r.meanInterferenceDbm),
            io::formatCell(r.meanSinrDb), io::formatCell(r.meanOutage), std::to_string(r.collisionsUavUav),
            std::to_string(r.collisionsUavObstacle), std::to_string(r.collisionsUavJammer)}) {
        cells.push_back(failed ? "" : metric);
      }
      cells.emplace_back(failed ? "failed" : "ok");
      runs.rowText(cells);
    }
  }
  return runs;
}

}  // namespace

std::vector<SweepAggregate> aggregateSweep(const SweepPlan& plan, const SweepResult& result) {
  std::vector<SweepAggregate> aggregates;
  for (std::size_t g = 0; g < plan.groups.size(); ++g) {
    SweepAggregate a;
    a.scenario = plan.groups[g].config.name;
    a.grid = plan.groups[g].grid;
    std::vector<const RunSummary*> finished;
    for (std::size_t j = 0; j < plan.seeds.size(); ++j) {
      const auto failure = std::find_if(result.failed.begin(), result.failed.end(),
                                        [&](const FailedRun& f) { return f.group == g && f.seed == plan.seeds[j]; });
      if (failure == result.failed.end()) {
        finished.push_back(&result.summaries[g][j]);
      } else {
        a.failures.emplace_back(failure->seed, failure->error);
      }
    }
    fillMetrics(a, finished);
    a.failed = static_cast<int>(a.failures.size());
    aggregates.push_back(std::move(a));
  }
  return aggregates;
}

std::vector<SweepAggregate> aggregateSweep(const std::vector<config::ScenarioConfig>& scenarios,
                                           const SweepResult& result) {
  SweepPlan plan;
  for (const auto& scenario : scenarios) plan.groups.push_back({scenario, {}, scenario.name});
  for (const auto& run : result.summaries.front()) plan.seeds.push_back(run.seed);
  return aggregateSweep(plan, result);
}

void writeSweepAggregate(const std::filesystem::path& out, const std::vector<SweepAggregate>& aggregates,
                         const SweepResult& result, const std::vector<std::uint64_t>& seeds) {
  SWARMTRACK_CHECK(!aggregates.empty(), "writeSweepAggregate: no groups");
  nlohmann::json json = nlohmann::json::array();
  for (const auto& a : aggregates) json.push_back(aggregateJson(a));
  const io::CsvTable runs = runsTable(aggregates, result, seeds);
  io::writeJson(out / "aggregate.json", json);
  io::writeFileAtomically(out / "aggregate.md",
                          "Mean [95 % interval] over seeds (finished runs); collisions are step-pairs summed over a "
                          "run.\n\n" +
                              markdownTable(aggregates) + failureList(aggregates));
  runs.write(out / "runs.csv");
}

}  // namespace swarmtrack
