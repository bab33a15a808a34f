// `swarmtrack repro fig13`: Fig. 13a/13b (SPEC §7 F13). One UAV in the plane
// z = 0, start (0, 0); case a: target (10, 10) with a point obstacle on the
// line; case b: target (15, 15) through a gap under 1 m wide. Runs the
// traditional APF, JSSCT-APF with both escapes, each JSSCT variant with the
// jitter rule off, RRT and RRTConnect; writes trajectories, a metrics table
// and one PNG per case. Geometry and its reasons: docs/model.md §4.
#include "fig13.hpp"

#include "swarmtrack/io/output.hpp"
#include "swarmtrack/planning/apf_state.hpp"
#include "swarmtrack/planning/config.hpp"
#include "swarmtrack/planning/planner.hpp"
#include "swarmtrack/planning/sampling_state.hpp"
#include "swarmtrack/planning/trajectory_metrics.hpp"
#include "swarmtrack/world/collisions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace swarmtrack::experiments {

namespace {

constexpr double kStepLength = 0.5;   // L, m (SPEC §1)
constexpr double kReachRadius = 0.5;  // Fig. 13's own reach radius, m (SPEC §1)
constexpr double kCollide = 0.5;      // r_collide, m
constexpr double kHalfHeight = 5.0;   // the 2-D boxes are extruded over z in [-5, 5] m

struct Case {
  std::string id;
  std::string title;
  Vec3 start;
  Vec3 goal;
  std::vector<Box> obstacles;
  std::string geometry;  ///< one line for the report
};

struct Run {
  std::string id;
  std::string label;
  config::PlanningConfig planning;
};

struct Result {
  std::vector<Vec3> path;
  TrajectoryMetrics metrics;
  int planStatus = 0;
};

/// Case a: a point obstacle on the start-target line. At (5, 5) the
/// traditional APF's force balance (k_att rho = k_obs (1/d - 1/d0)/d^2) lies
/// 0.61 m before it, between two positions of its 0.5-m lattice: it parks there.
Case caseA() {
  Case c{"a",
         "Fig. 13a: balance point (target (10, 10), point obstacle at (5, 5))",
         Vec3::Zero(),
         Vec3(10.0, 10.0, 0.0),
         {Box::point(Vec3(5.0, 5.0, 0.0))},
         ""};
  c.geometry = "point obstacle at (5, 5) on the line from (0, 0) to (10, 10)";
  return c;
}

/// Case b: a gap of width 0.8 m between the facing corners of two 3 x 3 m
/// buildings, one each side of the start-target line, its centre at (3, 3)
/// shifted 0.05 m across the line so that the two corners do not cancel
/// exactly (a perfectly symmetric gap is flown straight through or not at all).
Case caseB() {
  constexpr double kWidth = 0.8;    // corner-to-corner gap, m (< 1 m)
  constexpr double kCentre = 3.0;   // gap centre on the diagonal, m
  constexpr double kOffset = 0.05;  // shift of the gap across the line, m
  constexpr double kSize = 3.0;     // building footprint side, m
  const double half = kWidth / (2.0 * std::sqrt(2.0));
  const double sx = -kOffset / std::sqrt(2.0);
  const double sy = kOffset / std::sqrt(2.0);
  // Upper-left building: its lower-right corner is (c - half, c + half); lower-right building: upper-left (c + half, c
  // - half).
  const Box upperLeft{Vec3(kCentre - half - kSize + sx, kCentre + half + sy, -kHalfHeight),
                      Vec3(kCentre - half + sx, kCentre + half + kSize + sy, kHalfHeight)};
  const Box lowerRight{Vec3(kCentre + half + sx, kCentre - half - kSize + sy, -kHalfHeight),
                       Vec3(kCentre + half + kSize + sx, kCentre - half + sy, kHalfHeight)};
  Case c{"b",
         "Fig. 13b: narrow gap (target (15, 15), 0.8 m gap between two buildings)",
         Vec3::Zero(),
         Vec3(15.0, 15.0, 0.0),
         {upperLeft, lowerRight},
         ""};
  std::ostringstream text;
  text << std::setprecision(4) << "two 3 x 3 m buildings whose facing corners (" << upperLeft.max.x() << ", "
       << upperLeft.min.y() << ") and (" << lowerRight.min.x() << ", " << lowerRight.max.y()
       << ") leave a 0.8 m gap centred 0.05 m off the line at (3, 3)";
  c.geometry = text.str();
  return c;
}

std::vector<Run> runs() {
  std::vector<Run> list;
  const auto add = [&](std::string id, std::string label, auto edit) {
    config::PlanningConfig planning;
    edit(planning);
    list.push_back(Run{std::move(id), std::move(label), planning});
  };
  add("traditional", "traditional APF", [](auto& p) { p.planner = "traditional"; });
  add("jssct_tangent", "JSSCT-APF, escape tangent", [](auto& p) { p.planner = "jssct"; });
  add("jssct_paper", "JSSCT-APF, escape paper", [](auto& p) {
    p.planner = "jssct";
    p.escape = config::EscapeRule::kPaper;
  });
  add("jssct_tangent_nojitter", "JSSCT-APF, escape tangent, jitter rule off", [](auto& p) {
    p.planner = "jssct";
    p.jitter_rule = false;
  });
  add("jssct_paper_nojitter", "JSSCT-APF, escape paper, jitter rule off", [](auto& p) {
    p.planner = "jssct";
    p.escape = config::EscapeRule::kPaper;
    p.jitter_rule = false;
  });
  // Not in the brief's list: the SPEC's no-progress test (net displacement)
  // misses a UAV that the jitter rule keeps circling a balance point; this row
  // shows the same planner with the goal-distance test.
  add("jssct_tangent_goalprogress", "JSSCT-APF, escape tangent, no-progress test on goal distance", [](auto& p) {
    p.planner = "jssct";
    p.balance_progress = config::BalanceProgress::kGoal;
  });
  const auto sampling = [](config::PlanningConfig& p, const char* name) {
    p.planner = name;
    p.rrt.dimensions = 2;
    p.rrt.margin = 0.25;  // a 0.8 m gap leaves a 0.3 m corridor
  };
  add("rrt", "RRT (OMPL, seeded)", [&](auto& p) { sampling(p, "rrt"); });
  add("rrt_connect", "RRTConnect (OMPL, seeded)", [&](auto& p) { sampling(p, "rrt_connect"); });
  return list;
}

/// What the paper's figure shows for a run (Fig. 13 and its text in §IV-B).
std::string paperSays(const std::string& caseId, const std::string& runId) {
  if (runId.find("nojitter") != std::string::npos) return "not in the paper (ablation)";
  if (runId.find("goalprogress") != std::string::npos) return "not in the paper (detection variant)";
  if (runId == "rrt_connect") return "not in the paper (SPEC addition)";
  if (caseId == "a") {
    if (runId == "traditional") return "parks at the balance point, never reaches";
    if (runId == "rrt") return "reaches";
    return "reaches (the paper has one JSSCT curve)";
  }
  if (runId == "traditional") return "jitters in the narrow space";
  if (runId == "rrt") return "no jitter; longer, random path";
  return "no jitter; shorter and smoother than RRT (one JSSCT curve)";
}

Result runOne(const Case& scene, const Run& run, std::uint64_t seed, int maxSteps) {
  const auto planner = makePlanner(run.planning);
  const std::unique_ptr<PlannerState> state = planner->initialState(1);
  Points uav(1, 3);
  uav.row(0) = scene.start.transpose();
  Points goals(1, 3);
  goals.row(0) = scene.goal.transpose();
  const Points jammers(0, 3);
  PlanningInput input;
  input.uavs = &uav;
  input.goals = &goals;
  input.jammers = &jammers;
  input.obstacles = &scene.obstacles;
  input.gains = PlannerGains{run.planning.k_rep, run.planning.k_jam};
  input.stepLength = kStepLength;
  input.holdRadius = kReachRadius;

  Rng rng = Rng::stream(seed, 0, "planning");
  TrajectoryRecorder recorder(1, kReachRadius, scene.obstacles);
  recorder.start(uav, goals);
  CellList scratch;
  std::vector<int> perUav;
  Points next;
  Result result;
  result.path.push_back(scene.start);
  for (int step = 0; step < maxSteps && !recorder.metrics()[0].reached; ++step) {
    planner->step(input, *state, next, rng);
    perUav.assign(1, 0);
    countCollisions(next, scene.obstacles, jammers, kCollide, scratch, &perUav);
    recorder.record(uav, next, goals, &perUav);
    uav = next;
    result.path.push_back(uav.row(0).transpose());
  }
  if (const auto* apf = dynamic_cast<const planning::ApfState*>(state.get())) {
    recorder.setBalanceEvents(apf->balanceEvents());
  }
  result.metrics = recorder.metrics()[0];
  if (const auto* sampling = dynamic_cast<const planning::SamplingState*>(state.get())) {
    result.planStatus = static_cast<int>(sampling->planStatus()[0]);
  }
  return result;
}

std::string fixed(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

nlohmann::json boxesJson(const std::vector<Box>& boxes) {
  nlohmann::json list = nlohmann::json::array();
  for (const Box& box : boxes) {
    list.push_back({{"min", {box.min.x(), box.min.y()}}, {"max", {box.max.x(), box.max.y()}}});
  }
  return list;
}

int runFig13(const std::string& out, std::uint64_t seed, int maxSteps, bool plot) {
  const std::filesystem::path directory(out);
  const std::vector<Case> cases{caseA(), caseB()};
  const std::vector<Run> runList = runs();
  const config::PlanningConfig defaults;

  io::CsvTable metricsCsv({"case", "run", "reached", "steps", "path_length_m", "turn_sum_deg", "turn_max_deg",
                           "turns_ge_90", "balance_events", "collisions", "min_clearance_m", "obstacle_crossings",
                           "plan_status"});
  std::ostringstream md;
  md << "# F13: Fig. 13a/13b, one UAV in 2-D (`swarmtrack repro fig13`)\n\n"
     << "Seed " << seed << ", step L = " << kStepLength << " m, reach radius " << kReachRadius << " m, at most "
     << maxSteps << " steps; gains k_att = " << defaults.k_att << ", k_obs = " << defaults.k_obs
     << ", d0 = " << defaults.d0_obstacle << " m, k_ext = " << defaults.k_ext << ", W = " << defaults.balance_window
     << ", escape_steps = " << defaults.escape_steps << ". RRT/RRTConnect: OMPL, 2-D, margin 0.25 m, seeded.\n\n"
     << "Columns: steps = first step within the reach radius (the cap if never); turns between successive moves; "
     << "collisions = steps inside a box (SPEC §1); min clearance and crossings are measured on the flown "
     << "segments, so a segment through a point obstacle counts as a crossing.\n\n";
  nlohmann::json scene = {{"seed", seed},
                          {"d0", defaults.d0_obstacle},
                          {"reach_radius", kReachRadius},
                          {"rrt_margin", 0.25},
                          {"cases", nlohmann::json::array()}};
  std::ostringstream findings;

  for (const Case& c : cases) {
    md << "## Case " << c.id << ": " << c.title << "\n\nGeometry: " << c.geometry << ".\n\n"
       << "| run | reached | steps | path (m) | sum turn (deg) | max turn (deg) | turns >= 90 | balance events | "
          "collisions | min clearance (m) | crossings | paper's Fig. 13 |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    io::CsvTable trajectories({"run", "step", "x", "y"});
    nlohmann::json caseJson = {{"id", c.id},
                               {"title", c.title},
                               {"start", {c.start.x(), c.start.y()}},
                               {"goal", {c.goal.x(), c.goal.y()}},
                               {"obstacles", boxesJson(c.obstacles)},
                               {"runs", nlohmann::json::array()}};
    std::vector<std::pair<std::string, Result>> results;
    for (const Run& run : runList) {
      Result r = runOne(c, run, seed, maxSteps);
      const TrajectoryMetrics& m = r.metrics;
      for (std::size_t k = 0; k < r.path.size(); ++k) {
        trajectories.rowText({run.id, std::to_string(k), io::formatCell(r.path[k].x()), io::formatCell(r.path[k].y())});
      }
      metricsCsv.rowText({c.id, run.id, m.reached ? "1" : "0", std::to_string(m.steps), io::formatCell(m.pathLength),
                          io::formatCell(m.turnSum), io::formatCell(m.turnMax), std::to_string(m.sharpTurns),
                          std::to_string(m.balanceEvents), std::to_string(m.collisions), io::formatCell(m.minClearance),
                          std::to_string(m.obstacleCrossings), std::to_string(r.planStatus)});
      md << "| " << run.label << " | " << (m.reached ? "yes" : "no") << " | " << m.steps << " | "
         << fixed(m.pathLength, 2) << " | " << fixed(m.turnSum, 0) << " | " << fixed(m.turnMax, 1) << " | "
         << m.sharpTurns << " | " << m.balanceEvents << " | " << m.collisions << " | " << fixed(m.minClearance, 3)
         << " | " << m.obstacleCrossings << " | " << paperSays(c.id, run.id) << " |\n";
      caseJson["runs"].push_back({{"id", run.id}, {"label", run.label}, {"reached", m.reached}});
      results.emplace_back(run.id, std::move(r));
    }
    md << "\n";
    // The sampling planners are random: the seed above is one draw; over 20 seeds:
    md << "Sampling planners over seeds " << seed << ".." << seed + 19 << " (mean, min-max):\n\n"
       << "| run | reached | steps | path (m) | max turn (deg) |\n|---|---|---|---|---|\n";
    for (const Run& run : runList) {
      if (run.planning.planner != "rrt" && run.planning.planner != "rrt_connect") continue;
      int reached = 0;
      double steps = 0.0, length = 0.0, turn = 0.0;
      double minLength = 1e300, maxLength = 0.0;
      constexpr int kSeeds = 20;
      for (int k = 0; k < kSeeds; ++k) {
        const TrajectoryMetrics m = runOne(c, run, seed + static_cast<std::uint64_t>(k), maxSteps).metrics;
        reached += m.reached ? 1 : 0;
        steps += m.steps;
        length += m.pathLength;
        turn += m.turnMax;
        minLength = std::min(minLength, m.pathLength);
        maxLength = std::max(maxLength, m.pathLength);
      }
      md << "| " << run.label << " | " << reached << "/" << kSeeds << " | " << fixed(steps / kSeeds, 1) << " | "
         << fixed(length / kSeeds, 2) << " (" << fixed(minLength, 1) << "-" << fixed(maxLength, 1) << ") | "
         << fixed(turn / kSeeds, 1) << " |\n";
    }
    md << "\n";
    trajectories.write(directory / ("fig13" + c.id + "_trajectories.csv"));
    scene["cases"].push_back(caseJson);

    // Plain statements derived from the numbers above (not written by hand).
    const auto find = [&](const std::string& id) -> const TrajectoryMetrics& {
      for (const auto& [runId, r] : results) {
        if (runId == id) return r.metrics;
      }
      throw std::logic_error("fig13: no run " + id);
    };
    const auto& traditional = find("traditional");
    findings << "- Case " << c.id << ": traditional APF " << (traditional.reached ? "reaches" : "does not reach")
             << " the target (" << traditional.sharpTurns << " turns >= 90 deg in " << traditional.steps
             << " steps).\n";
    for (const char* escape : {"tangent", "paper"}) {
      const auto& on = find(std::string("jssct_") + escape);
      const auto& off = find(std::string("jssct_") + escape + "_nojitter");
      findings << "- Case " << c.id << ", escape " << escape
               << ": jitter rule on: " << (on.reached ? "reaches" : "does not reach") << " in " << on.steps
               << " steps with " << on.balanceEvents << " balance events and max turn " << fixed(on.turnMax, 1)
               << " deg; jitter rule off: " << (off.reached ? "reaches" : "does not reach") << " in " << off.steps
               << " steps with " << off.balanceEvents << " balance events, " << off.obstacleCrossings
               << " segment(s) through an obstacle, min clearance " << fixed(off.minClearance, 3) << " m.\n";
    }
  }
  md << "## Findings (generated from the table)\n\n" << findings.str() << "\n";
  md << "Which mechanism escapes: with the jitter rule on, a run whose balance events are 0 got out by the "
        "jitter rule alone (the half turn of a reversal is a 90-degree side step); with it off, only the "
        "balance-point escape can get the UAV out. A crossing > 0 for escape `paper` means eq. (15) pushed the UAV "
        "along n_im through the obstacle.\n";

  metricsCsv.write(directory / "fig13_metrics.csv");
  io::writeFileAtomically(directory / "fig13_metrics.md", md.str());
  io::writeJson(directory / "fig13_scene.json", scene);
  std::cout << md.str();
  std::cout << "wrote fig13_metrics.md, fig13_metrics.csv, fig13a_trajectories.csv, fig13b_trajectories.csv, "
               "fig13_scene.json to "
            << directory.string() << "\n";

  if (plot) {
    const std::string command = std::string(SWARMTRACK_PYTHON) + " \"" + SWARMTRACK_SOURCE_DIR +
                                "/python/plot_fig13.py\" \"" + directory.string() + "\"";
    if (std::system(command.c_str()) != 0) {
      std::cerr << "error: plotting failed: " << command << "\n";
      return cli::kExitFailure;
    }
    std::cout << "wrote fig13a.png, fig13b.png\n";
  }
  return cli::kExitOk;
}

}  // namespace

void registerFig13(CLI::App& repro, cli::Invocation& invocation) {
  auto* command = repro.add_subcommand("fig13", "Fig. 13a/13b: one UAV, APF variants vs RRT, balance point and gap");
  auto out = std::make_shared<std::string>("results/fig13");
  auto seed = std::make_shared<std::uint64_t>(1);
  auto maxSteps = std::make_shared<int>(600);
  auto noPlot = std::make_shared<bool>(false);
  command->add_option("--out", *out, "output directory")->capture_default_str();
  command->add_option("--seed", *seed, "seed of the sampling planners")->capture_default_str();
  command->add_option("--max-steps", *maxSteps, "step cap per run")->capture_default_str()->check(CLI::PositiveNumber);
  command->add_flag("--no-plot", *noPlot, "skip the PNGs");
  command->callback([&invocation, out, seed, maxSteps, noPlot] {
    invocation.run = [out, seed, maxSteps, noPlot] { return runFig13(*out, *seed, *maxSteps, !*noPlot); };
  });
}

}  // namespace swarmtrack::experiments
