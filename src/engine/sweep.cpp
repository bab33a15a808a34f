#include "swarmtrack/engine/sweep.hpp"

#include "swarmtrack/core/config/archive.hpp"
#include "swarmtrack/engine/run_output.hpp"
#include "swarmtrack/io/output.hpp"

#include <omp.h>

#include <exception>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace swarmtrack {

std::filesystem::path sweepRunDirectory(const std::filesystem::path& out, const std::string& scenario,
                                        std::uint64_t seed) {
  return out / scenario / ("seed-" + std::to_string(seed));
}

namespace {

// Scenario names name the output folders, so they must be unique.
void checkUniqueNames(const std::vector<config::ScenarioConfig>& scenarios) {
  std::set<std::string> names;
  for (const auto& scenario : scenarios) {
    if (!names.insert(scenario.name).second) {
      throw config::ConfigError("sweep: two scenarios are both named '" + scenario.name +
                                "'; names must be unique (they name the output folders)");
    }
  }
}

// A folder's finished runs are resumed only for the configuration that
// made them: each scenario folder keeps the resolved config it was run
// with (its top-level seed blanked: a sweep sets the seeds), and a
// different one, or runs without a stamp, are refused rather than mixed
// in. Every folder is checked before any stamp is written. Returns the
// stamps, one per scenario.
std::vector<std::string> checkStamps(const std::vector<config::ScenarioConfig>& scenarios,
                                     const std::filesystem::path& out) {
  std::vector<std::string> stamps;
  for (const auto& scenario : scenarios) {
    config::ScenarioConfig unseeded = scenario;
    unseeded.seed = 0;
    stamps.push_back(config::toYaml(unseeded));
    const auto folder = out / scenario.name;
    const auto stamp = folder / "sweep-config.yaml";
    if (std::filesystem::exists(stamp)) {
      std::ifstream in(stamp);
      std::stringstream previous;
      previous << in.rdbuf();
      if (previous.str() != stamps.back()) {
        throw config::ConfigError("sweep: " + folder.string() + " holds runs of a different configuration of '" +
                                  scenario.name + "'; choose another --out or delete that folder");
      }
    } else if (std::filesystem::exists(folder) && !std::filesystem::is_empty(folder)) {
      throw config::ConfigError("sweep: " + folder.string() +
                                " holds runs without a sweep-config.yaml (their configuration is unknown); "
                                "choose another --out or delete that folder");
    }
  }
  return stamps;
}

void writeStamps(const std::vector<config::ScenarioConfig>& scenarios, const std::vector<std::string>& stamps,
                 const std::filesystem::path& out) {
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    const auto stamp = out / scenarios[k].name / "sweep-config.yaml";
    if (std::filesystem::exists(stamp)) continue;
    io::writeFileAtomically(stamp, stamps[k]);  // creates the folder
  }
}

// One run of the sweep into `directory`, or its summary read back when the
// run has finished before (`resumed` tells which).
RunSummary runOrResume(const Engine& engine, const std::filesystem::path& directory, std::uint64_t seed,
                       const SweepOptions& options, bool& resumed) {
  resumed = std::filesystem::exists(directory / "summary.json");
  if (resumed) {
    std::ifstream in(directory / "summary.json");
    return summaryFromJson(nlohmann::json::parse(in));
  }
  RunOptions runOptions;
  runOptions.seed = seed;
  runOptions.recordTrajectories = options.recordTrajectories;
  const RunResult run = engine.run(runOptions);
  writeRun(directory, run);
  return run.summary;
}

}  // namespace

SweepResult runSweep(const std::vector<config::ScenarioConfig>& scenarios, const std::vector<std::uint64_t>& seeds,
                     const std::filesystem::path& out, const SweepOptions& options) {
  checkUniqueNames(scenarios);
  writeStamps(scenarios, checkStamps(scenarios, out), out);
  std::vector<Engine> engines;
  engines.reserve(scenarios.size());
  for (const auto& scenario : scenarios) engines.emplace_back(Scenario(scenario));

  SweepResult result;
  result.summaries.assign(scenarios.size(), std::vector<RunSummary>(seeds.size()));
  const int total = static_cast<int>(scenarios.size() * seeds.size());
  int done = 0;
  int resumed = 0;
  std::vector<std::exception_ptr> failures(static_cast<std::size_t>(total));
  // Jobs are independent; each writes only its own folder and its own slot of
  // `result`, so the outcome does not depend on the thread count or order.
#pragma omp parallel for schedule(dynamic, 1) num_threads(options.threads)
  for (int job = 0; job < total; ++job) {
    const auto k = static_cast<std::size_t>(job) / seeds.size();
    const auto j = static_cast<std::size_t>(job) % seeds.size();
    try {
      bool wasResumed = false;
      result.summaries[k][j] =
          runOrResume(engines[k], sweepRunDirectory(out, scenarios[k].name, seeds[j]), seeds[j], options, wasResumed);
#pragma omp critical(sweep_progress)
      {
        ++done;
        if (wasResumed) ++resumed;
        if (options.progress) options.progress(done, total, resumed);
      }
    } catch (...) {
      failures[static_cast<std::size_t>(job)] = std::current_exception();
    }
  }
  // The first failed job's own exception, so its kind (bad input or a bug) is
  // kept and the report does not depend on the threads.
  for (const auto& failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }
  result.resumed = resumed;
  return result;
}

std::vector<SweepAggregate> aggregateSweep(const std::vector<config::ScenarioConfig>& scenarios,
                                           const SweepResult& result) {
  std::vector<SweepAggregate> aggregates;
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    const auto& runs = result.summaries[k];
    auto collect = [&](auto field) {
      std::vector<double> values;
      values.reserve(runs.size());
      for (const auto& run : runs) values.push_back(field(run));
      return meanInterval(values);
    };
    SweepAggregate a;
    a.scenario = scenarios[k].name;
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
    aggregates.push_back(a);
  }
  return aggregates;
}

namespace {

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

}  // namespace

void writeSweepAggregate(const std::filesystem::path& out, const std::vector<SweepAggregate>& aggregates,
                         const SweepResult& result, const std::vector<std::uint64_t>& seeds) {
  nlohmann::json json = nlohmann::json::array();
  std::string markdown =
      "| scenario | runs | completion step | completed | switches/UAV | interference (dBm) | SINR (dB) | outage | "
      "UAV-UAV collisions | UAV-obstacle | UAV-jammer |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& a : aggregates) {
    json.push_back({{"scenario", a.scenario},
                    {"runs", a.runs},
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
    markdown += "| " + a.scenario + " | " + std::to_string(a.runs) + " | " + cell(a.completionStep, 0) + " | " +
                cell(a.completed, 2) + " | " + cell(a.averageSwitches, 2) + " | " + cell(a.meanInterferenceDbm, 2) +
                " | " + cell(a.meanSinrDb, 2) + " | " + cell(a.meanOutage, 3) + " | " + cell(a.collisionsUavUav, 1) +
                " | " + cell(a.collisionsUavObstacle, 1) + " | " + cell(a.collisionsUavJammer, 1) + " |\n";
  }
  io::writeJson(out / "aggregate.json", json);
  io::writeFileAtomically(
      out / "aggregate.md",
      "Mean [95 % interval] over seeds; collisions are step-pairs summed over a run.\n\n" + markdown);
  io::CsvTable runs({"scenario", "seed", "completion_step", "completed", "average_switches", "reassociations",
                     "mean_interference_w", "mean_interference_dbm", "mean_sinr_db", "mean_outage",
                     "collisions_uav_uav", "collisions_uav_obstacle", "collisions_uav_jammer"});
  for (std::size_t k = 0; k < aggregates.size(); ++k) {
    for (std::size_t j = 0; j < seeds.size(); ++j) {
      const auto& r = result.summaries[k][j];
      runs.rowText({aggregates[k].scenario, std::to_string(seeds[j]), std::to_string(r.completionStep),
                    r.completed ? "1" : "0", io::formatCell(r.averageSwitches), std::to_string(r.reassociations),
                    io::formatCell(r.meanInterference), io::formatCell(r.meanInterferenceDbm),
                    io::formatCell(r.meanSinrDb), io::formatCell(r.meanOutage), std::to_string(r.collisionsUavUav),
                    std::to_string(r.collisionsUavObstacle), std::to_string(r.collisionsUavJammer)});
    }
  }
  runs.write(out / "runs.csv");
}

}  // namespace swarmtrack
