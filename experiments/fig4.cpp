// F4 (SPEC §7): 3-D trajectories of seven UAVs in the full paper scenario
// (dynamic collaboration), with their target switches.
#include "common.hpp"
#include "process.hpp"
#include "registry.hpp"

#include "swarmtrack/engine/run_output.hpp"
#include "swarmtrack/io/output.hpp"

#include <iostream>
#include <map>

namespace swarmtrack::experiments {

namespace {

int run(const CommonOptions& options) {
  const std::filesystem::path out(options.out);
  config::ScenarioConfig scenario = loadRepositoryScenario("dynamic");
  scenario.engine.trajectory_decimation = 5;
  if (options.quick) scenario.time.max_steps = 400;
  const Engine engine{Scenario(scenario)};
  RunOptions runOptions;
  runOptions.seed = options.seed;
  const RunResult result = engine.run(runOptions);
  writeRun(out / "run", result);
  io::writeFileAtomically(out / "run" / "config.yaml", config::toYaml(scenario));

  // The seven UAVs drawn: evenly spaced ids; list each one's target sequence.
  const int n = scenario.world.uavs;
  std::vector<int> chosen;
  for (int k = 0; k < 7; ++k) chosen.push_back(k * (n - 1) / 6);
  std::map<int, std::vector<int>> sequence;
  for (const auto& sample : result.trajectories) {
    auto& targets = sequence[sample.uav];
    if (targets.empty() || targets.back() != sample.target) targets.push_back(sample.target);
  }
  const auto& s = result.summary;
  std::string report =
      "# F4: seven UAVs in the full scenario (Fig. 4)\n\n"
      "Paper: UAVs reach their targets without collisions with obstacles, UAVs or jammers; some "
      "change targets (UAV 3: target 1 then 2).\n\nSeed " +
      std::to_string(options.seed) + ": completed " + (s.completed ? "yes" : "no") + " at step " +
      std::to_string(s.completionStep) + ", " + std::to_string(s.reassociations) +
      " re-associations, collisions UAV-UAV " + std::to_string(s.collisionsUavUav) + ", UAV-obstacle " +
      std::to_string(s.collisionsUavObstacle) + ", UAV-jammer " + std::to_string(s.collisionsUavJammer) +
      " (step-pairs, whole swarm).\n\n"
      "| UAV | targets in order |\n|---|---|\n";
  nlohmann::json uavs = nlohmann::json::array();
  for (int uav : chosen) {
    std::string text;
    for (int target : sequence[uav]) text += (text.empty() ? "" : " -> ") + std::to_string(target);
    report += "| " + std::to_string(uav) + " | " + text + " |\n";
    uavs.push_back({{"uav", uav}, {"targets", sequence[uav]}});
  }
  const bool clean = s.collisionsUavUav == 0 && s.collisionsUavObstacle == 0 && s.collisionsUavJammer == 0;
  report += std::string("\n**Verdict:** ") + (s.completed && clean ? "reproduced" : "differs") + ": targets reached " +
            (s.completed ? "yes" : "no") + ", collision-free " + (clean ? "yes" : "no") + ", target switches " +
            (s.reassociations > 0 ? "yes"
                                  : "none (the paper shows some; with targets leaving a ring the trigger "
                                    "rarely fires, SPEC §8)") +
            ".\n\n![Fig. 4](fig4.png)\n";
  io::writeJson(out / "fig4.json", {{"summary", summaryToJson(s)}, {"uavs", uavs}});
  io::writeFileAtomically(out / "report.md", report);
  std::vector<std::string> arguments{out.string()};
  for (int uav : chosen) arguments.push_back(std::to_string(uav));
  plot("plot_fig4.py", arguments);
  std::cout << report;
  return cli::kExitOk;
}

}  // namespace

void registerFig4(CLI::App& repro, cli::Invocation& invocation) {
  auto* command = repro.add_subcommand("fig4", "Fig. 4: 3-D trajectories of seven UAVs in the paper scenario");
  auto options = std::make_shared<CommonOptions>();
  addCommonOptions(*command, *options, "results/fig4");
  command->callback([&invocation, options] { invocation.run = [options] { return run(*options); }; });
}

}  // namespace swarmtrack::experiments
