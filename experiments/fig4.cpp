#include "fig4.hpp"

#include "process.hpp"

#include "swarmtrack/engine/run_output.hpp"
#include "swarmtrack/io/output.hpp"

#include <iostream>

namespace swarmtrack::experiments::fig4 {

Result compute(const CommonOptions& options) {
  Result result;
  result.seed = options.seed;
  result.scenario = loadRepositoryScenario("dynamic");
  result.scenario.engine.trajectory_decimation = 5;
  if (options.quick) result.scenario.time.max_steps = 400;
  const Engine engine{Scenario(result.scenario)};
  RunOptions runOptions;
  runOptions.seed = options.seed;
  result.run = engine.run(runOptions);
  const int n = result.scenario.world.uavs;
  for (int k = 0; k < 7; ++k) result.shown.push_back(k * (n - 1) / 6);
  for (const auto& sample : result.run.trajectories) {
    auto& targets = result.targetOrder[sample.uav];
    if (targets.empty() || targets.back() != sample.target) targets.push_back(sample.target);
  }
  return result;
}

Checks judge(const Result& result) {
  const RunSummary& s = result.run.summary;
  const bool clean = s.collisionsUavUav == 0 && s.collisionsUavObstacle == 0 && s.collisionsUavJammer == 0;
  return {{"Fig. 4: UAVs reach their targets without collisions; some change targets",
           s.completed && clean ? "reproduced" : "differs",
           std::string("targets reached ") + report::yesNo(s.completed) + ", collision-free " + report::yesNo(clean) +
               ", target switches " +
               (s.reassociations > 0 ? "yes"
                                     : "none (the paper shows some; with targets leaving a ring the trigger rarely "
                                       "fires, SPEC §8)") +
               "."}};
}

namespace {

std::vector<int> targetsOf(const Result& result, int uav) {
  const auto found = result.targetOrder.find(uav);
  return found == result.targetOrder.end() ? std::vector<int>{} : found->second;
}

}  // namespace

std::string markdown(const Result& result, const Checks& checks) {
  const RunSummary& s = result.run.summary;
  report::Table table({"UAV", "targets in order"});
  for (int uav : result.shown) {
    std::string text;
    for (int target : targetsOf(result, uav)) text += (text.empty() ? "" : " -> ") + std::to_string(target);
    table.row({std::to_string(uav), text});
  }
  return "# F4: seven UAVs in the full scenario (Fig. 4)\n\n"
         "Paper: UAVs reach their targets without collisions with obstacles, UAVs or jammers; some change targets "
         "(UAV 3: target 1 then 2).\n\nSeed " +
         std::to_string(result.seed) + ": completed " + (s.completed ? "yes" : "no") + " at step " +
         std::to_string(s.completionStep) + ", " + std::to_string(s.reassociations) +
         " re-associations, collisions UAV-UAV " + std::to_string(s.collisionsUavUav) + ", UAV-obstacle " +
         std::to_string(s.collisionsUavObstacle) + ", UAV-jammer " + std::to_string(s.collisionsUavJammer) +
         " (step-pairs, whole swarm).\n\n" + table.text() + "\n" + report::verdictLine(checks.at(0), ": ") + "\n" +
         report::image("Fig. 4", "fig4.png") + "\n";
}

void write(const Result& result, const Checks& checks, const std::filesystem::path& out) {
  writeRun(out / "run", result.run);
  io::writeFileAtomically(out / "run" / "config.yaml", config::toYaml(result.scenario));
  nlohmann::json uavs = nlohmann::json::array();
  for (int uav : result.shown) uavs.push_back({{"uav", uav}, {"targets", targetsOf(result, uav)}});
  io::writeJson(out / "fig4.json", {{"summary", summaryToJson(result.run.summary)}, {"uavs", uavs}});
  io::writeFileAtomically(out / "report.md", markdown(result, checks));
}

namespace {

void run(const CommonOptions& options) {
  const Result result = compute(options);
  const Checks checks = judge(result);
  write(result, checks, options.out);
  std::vector<std::string> arguments{options.out};
  for (int uav : result.shown) arguments.push_back(std::to_string(uav));
  plot("plot_fig4.py", arguments);
  std::cout << markdown(result, checks);
}

}  // namespace

Target target() {
  return commonTarget("fig4", "Fig. 4: 3-D trajectories of seven UAVs in the paper scenario", "results/fig4", run);
}

}  // namespace swarmtrack::experiments::fig4
