// F3 (SPEC §7): CETA + JSSCT-APF without communication, (a) three diverging
// targets, (b) two targets flying at each other; target switches marked.
#include "common.hpp"
#include "process.hpp"
#include "registry.hpp"

#include "swarmtrack/engine/run_output.hpp"
#include "swarmtrack/io/output.hpp"

#include <iostream>

namespace swarmtrack::experiments {

namespace {

int run(const CommonOptions& options) {
  const std::filesystem::path out(options.out);
  std::string report =
      "# F3: target switching without communication (Fig. 3)\n\n"
      "Paper: UAVs replace their target in time and reach all targets; in (a) they fly round the "
      "obstacle, in (b) switches such as 1 -> 2 happen as the targets cross.\n\n"
      "| case | UAVs | targets | completed | steps | re-associations | switches/UAV | collisions "
      "(UAV-UAV, UAV-obstacle, UAV-jammer) |\n|---|---|---|---|---|---|---|---|\n";
  nlohmann::json json = nlohmann::json::array();
  bool allCompleted = true;
  bool crossingSwitched = false;
  for (const char* name : {"fig3a", "fig3b"}) {
    config::ScenarioConfig scenario = loadRepositoryScenario(name);
    if (options.quick) scenario.time.max_steps = 600;
    const Engine engine{Scenario(scenario)};
    RunOptions runOptions;
    runOptions.seed = options.seed;
    const RunResult result = engine.run(runOptions);
    writeRun(out / name, result);
    io::writeFileAtomically(out / name / "config.yaml", config::toYaml(scenario));
    const auto& s = result.summary;
    report += std::string("| ") + name + " | " + std::to_string(scenario.world.uavs) + " | " +
              std::to_string(scenario.world.targets) + " | " + (s.completed ? "yes" : "no") + " | " +
              std::to_string(s.completionStep) + " | " + std::to_string(s.reassociations) + " | " +
              formatNumber(s.averageSwitches, 2) + " | " + std::to_string(s.collisionsUavUav) + ", " +
              std::to_string(s.collisionsUavObstacle) + ", " + std::to_string(s.collisionsUavJammer) + " |\n";
    json.push_back({{"case", name}, {"summary", summaryToJson(s)}});
    allCompleted = allCompleted && s.completed;
    if (std::string(name) == "fig3b") crossingSwitched = s.reassociations > 0;
  }
  report += std::string("\n**Verdict:** ") + (allCompleted && crossingSwitched ? "reproduced" : "differs") +
            ". Every target reached in both cases: " + (allCompleted ? "yes" : "no") +
            "; the crossing in (b) triggers a re-association and switches: " + (crossingSwitched ? "yes" : "no") + "." +
            (allCompleted ? ""
                          : " A run that is not complete at max_steps has a UAV that never got within d_max "
                            "of its target (see the figure; a UAV held in front of the building in (a) is "
                            "the JSSCT balance-point limit of docs/model.md §4).") +
            "\n\n![Fig. 3a](fig3a.png) ![Fig. 3b](fig3b.png)\n";
  io::writeJson(out / "fig3.json", json);
  io::writeFileAtomically(out / "report.md", report);
  plot("plot_fig3.py", {out.string()});
  std::cout << report;
  return cli::kExitOk;
}

}  // namespace

void registerFig3(CLI::App& repro, cli::Invocation& invocation) {
  auto* command = repro.add_subcommand("fig3", "Fig. 3: CETA + JSSCT-APF target switching, two cases");
  auto options = std::make_shared<CommonOptions>();
  addCommonOptions(*command, *options, "results/fig3");
  command->callback([&invocation, options] { invocation.run = [options] { return run(*options); }; });
}

}  // namespace swarmtrack::experiments
