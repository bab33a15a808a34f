#include "fig3.hpp"

#include "process.hpp"

#include "swarmtrack/engine/run_output.hpp"
#include "swarmtrack/io/output.hpp"

#include <iostream>

namespace swarmtrack::experiments::fig3 {

Result compute(const CommonOptions& options) {
  Result result;
  for (const auto& [name, crossing] : {std::pair{"fig3a", false}, std::pair{"fig3b", true}}) {
    config::ScenarioConfig scenario = loadRepositoryScenario(name);
    if (options.quick) scenario.time.max_steps = 600;
    const Engine engine{Scenario(scenario)};
    RunOptions runOptions;
    runOptions.seed = options.seed;
    RunResult run = engine.run(runOptions);
    result.cases.push_back({name, crossing, std::move(scenario), std::move(run)});
  }
  return result;
}

Checks judge(const Result& result) {
  bool allCompleted = true;
  bool crossingSwitched = false;
  for (const Case& c : result.cases) {
    allCompleted = allCompleted && c.run.summary.completed;
    if (c.crossing) crossingSwitched = c.run.summary.reassociations > 0;
  }
  std::string evidence =
      std::string("Every target reached in both cases: ") + report::yesNo(allCompleted) +
      "; the crossing in (b) triggers a re-association and switches: " + report::yesNo(crossingSwitched) + ".";
  if (!allCompleted) {
    evidence +=
        " A run that is not complete at max_steps has a UAV that never got within d_max of its target (see "
        "the figure; a UAV held in front of the building in (a) is the JSSCT balance-point limit of "
        "docs/model.md §4).";
  }
  return {{"Fig. 3: UAVs replace their targets in time and reach all of them",
           allCompleted && crossingSwitched ? "reproduced" : "differs", evidence}};
}

std::string markdown(const Result& result, const Checks& checks) {
  report::Table table({"case", "UAVs", "targets", "completed", "steps", "re-associations", "switches/UAV",
                       "collisions (UAV-UAV, UAV-obstacle, UAV-jammer)"});
  for (const Case& c : result.cases) {
    const RunSummary& s = c.run.summary;
    table.row({c.name, std::to_string(c.scenario.world.uavs), std::to_string(c.scenario.world.targets),
               s.completed ? "yes" : "no", std::to_string(s.completionStep), std::to_string(s.reassociations),
               formatNumber(s.averageSwitches, 2),
               std::to_string(s.collisionsUavUav) + ", " + std::to_string(s.collisionsUavObstacle) + ", " +
                   std::to_string(s.collisionsUavJammer)});
  }
  return "# F3: target switching without communication (Fig. 3)\n\n"
         "Paper: UAVs replace their target in time and reach all targets; in (a) they fly round the obstacle, in "
         "(b) switches such as 1 -> 2 happen as the targets cross.\n\n" +
         table.text() + "\n" + report::verdictLine(checks.at(0), ". ") + "\n" + report::image("Fig. 3a", "fig3a.png") +
         " " + report::image("Fig. 3b", "fig3b.png") + "\n";
}

void write(const Result& result, const Checks& checks, const std::filesystem::path& out) {
  nlohmann::json json = nlohmann::json::array();
  for (const Case& c : result.cases) {
    writeRun(out / c.name, c.run);
    io::writeFileAtomically(out / c.name / "config.yaml", config::toYaml(c.scenario));
    json.push_back({{"case", c.name}, {"summary", summaryToJson(c.run.summary)}});
  }
  io::writeJson(out / "fig3.json", json);
  io::writeFileAtomically(out / "report.md", markdown(result, checks));
}

namespace {

void run(const CommonOptions& options) {
  const Result result = compute(options);
  const Checks checks = judge(result);
  write(result, checks, options.out);
  plot("plot_fig3.py", {options.out});
  std::cout << markdown(result, checks);
}

}  // namespace

Target target() {
  return commonTarget("fig3", "Fig. 3: CETA + JSSCT-APF target switching, two cases", "results/fig3", run);
}

}  // namespace swarmtrack::experiments::fig3
