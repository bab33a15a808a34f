#include "fig13.hpp"

#include "process.hpp"

#include "swarmtrack/core/check.hpp"
#include "swarmtrack/core/streams.hpp"
#include "swarmtrack/io/output.hpp"
#include "swarmtrack/planning/apf_state.hpp"
#include "swarmtrack/planning/planner.hpp"
#include "swarmtrack/planning/sampling_state.hpp"
#include "swarmtrack/world/collisions.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string_view>

namespace swarmtrack::experiments::fig13 {

namespace {

constexpr double kStepLength = 0.5;   // L, m (SPEC §1)
constexpr double kReachRadius = 0.5;  // Fig. 13's own reach radius, m (SPEC §1)
constexpr double kCollide = 0.5;      // r_collide, m
constexpr double kHalfHeight = 5.0;   // the 2-D boxes are extruded over z in [-5, 5] m
constexpr double kRrtMargin = 0.25;   // m: a 0.8 m gap leaves a 0.3 m corridor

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

std::vector<Variant> variants() {
  std::vector<Variant> list;
  const auto add = [&](std::string id, std::string label, auto edit) {
    Variant variant{std::move(id), std::move(label), {}, false};
    edit(variant);
    list.push_back(std::move(variant));
  };
  add("traditional", "traditional APF", [](Variant& v) { v.planning.planner = "traditional"; });
  add("jssct_tangent", "JSSCT-APF, escape tangent", [](Variant& v) { v.planning.planner = "jssct"; });
  add("jssct_paper", "JSSCT-APF, escape paper", [](Variant& v) {
    v.planning.planner = "jssct";
    v.planning.escape = config::EscapeRule::kPaper;
  });
  add("jssct_tangent_nojitter", "JSSCT-APF, escape tangent, jitter rule off", [](Variant& v) {
    v.planning.planner = "jssct";
    v.planning.jitter_rule = false;
  });
  add("jssct_paper_nojitter", "JSSCT-APF, escape paper, jitter rule off", [](Variant& v) {
    v.planning.planner = "jssct";
    v.planning.escape = config::EscapeRule::kPaper;
    v.planning.jitter_rule = false;
  });
  // A detection variant beyond the paper: the SPEC's no-progress test (net displacement)
  // misses a UAV that the jitter rule keeps circling a balance point; this row
  // shows the same planner with the goal-distance test.
  add("jssct_tangent_goalprogress", "JSSCT-APF, escape tangent, no-progress test on goal distance", [](Variant& v) {
    v.planning.planner = "jssct";
    v.planning.balance_progress = config::BalanceProgress::kGoal;
  });
  const auto sampling = [](Variant& v, const char* planner) {
    v.planning.planner = planner;
    v.planning.rrt.dimensions = 2;
    v.planning.rrt.margin = kRrtMargin;
    v.sampling = true;
  };
  add("rrt", "RRT (OMPL, seeded)", [&](Variant& v) { sampling(v, "rrt"); });
  add("rrt_connect", "RRTConnect (OMPL, seeded)", [&](Variant& v) { sampling(v, "rrt_connect"); });
  return list;
}

/// What the paper's figure shows for each variant (Fig. 13 and its text in §IV-B), per case.
struct PaperNote {
  std::string_view variant;
  std::string_view caseA;
  std::string_view caseB;
};

constexpr std::string_view kJssctA = "reaches (the paper has one JSSCT curve)";
constexpr std::string_view kJssctB = "no jitter; shorter and smoother than RRT (one JSSCT curve)";
constexpr std::string_view kAblation = "not in the paper (ablation)";
constexpr std::string_view kDetection = "not in the paper (detection variant)";
constexpr std::string_view kAddition = "not in the paper (SPEC addition)";
constexpr PaperNote kPaperNotes[] = {
    {"traditional", "parks at the balance point, never reaches", "jitters in the narrow space"},
    {"jssct_tangent", kJssctA, kJssctB},
    {"jssct_paper", kJssctA, kJssctB},
    {"jssct_tangent_nojitter", kAblation, kAblation},
    {"jssct_paper_nojitter", kAblation, kAblation},
    {"jssct_tangent_goalprogress", kDetection, kDetection},
    {"rrt", "reaches", "no jitter; longer, random path"},
    {"rrt_connect", kAddition, kAddition},
};

std::string paperSays(const Case& scene, const Variant& variant) {
  for (const PaperNote& note : kPaperNotes) {
    if (note.variant == variant.id) return std::string(scene.id == "a" ? note.caseA : note.caseB);
  }
  throw InternalError("fig13: no paper note for variant " + variant.id);
}

Flight fly(const Case& scene, const Variant& variant, std::uint64_t seed, int maxSteps) {
  const auto planner = makePlanner(variant.planning);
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
  const Obstacles sceneObstacles(scene.obstacles);
  input.obstacles = &sceneObstacles;
  input.gains = PlannerGains{variant.planning.k_rep, variant.planning.k_jam};
  input.stepLength = kStepLength;
  input.holdRadius = kReachRadius;

  Rng rng = Rng::stream(seed, 0, streams::kSingleFlight);
  TrajectoryRecorder recorder(1, kReachRadius, sceneObstacles);
  recorder.start(uav, goals);
  CellList scratch;
  std::vector<int> perUav;
  Points next;
  Flight flight;
  flight.path.push_back(scene.start);
  for (int step = 0; step < maxSteps && !recorder.metrics()[0].reached; ++step) {
    planner->step(input, *state, next, rng);
    perUav.assign(1, 0);
    countCollisions(next, sceneObstacles, jammers, kCollide, scratch, &perUav);
    recorder.record(uav, next, goals, &perUav);
    uav = next;
    flight.path.push_back(uav.row(0).transpose());
  }
  if (const auto* apf = dynamic_cast<const planning::ApfState*>(state.get())) {
    recorder.setBalanceEvents(apf->balanceEvents());
  }
  flight.metrics = recorder.metrics()[0];
  if (const auto* sampling = dynamic_cast<const planning::SamplingState*>(state.get())) {
    flight.planStatus = static_cast<int>(sampling->planStatus()[0]);
  }
  return flight;
}

// The sampling planners are random: the seed is one draw; this is kSpreadSeeds of them.
Spread spread(const Case& scene, const Variant& variant, std::uint64_t seed, int maxSteps) {
  Spread s;
  s.label = variant.label;
  for (int k = 0; k < kSpreadSeeds; ++k) {
    const TrajectoryMetrics m = fly(scene, variant, seed + static_cast<std::uint64_t>(k), maxSteps).metrics;
    s.reached += m.reached ? 1 : 0;
    s.steps += m.steps;
    s.length += m.pathLength;
    s.turnMax += m.turnMax;
    s.minLength = std::min(s.minLength, m.pathLength);
    s.maxLength = std::max(s.maxLength, m.pathLength);
  }
  return s;
}

const TrajectoryMetrics& metricsOf(const Result& result, const CaseResult& c, std::string_view id) {
  for (std::size_t k = 0; k < result.variants.size(); ++k) {
    if (result.variants[k].id == id) return c.flights[k].metrics;
  }
  throw InternalError("fig13: no variant " + std::string(id));
}

}  // namespace

Result compute(const Options& options) {
  Result result;
  result.options = options;
  result.variants = variants();
  for (const Case& scene : {caseA(), caseB()}) {
    CaseResult c;
    c.scene = scene;
    for (const Variant& variant : result.variants) {
      c.flights.push_back(fly(scene, variant, options.seed, options.maxSteps));
    }
    for (const Variant& variant : result.variants) {
      if (variant.sampling) c.spreads.push_back(spread(scene, variant, options.seed, options.maxSteps));
    }
    result.cases.push_back(std::move(c));
  }
  return result;
}

// Plain statements derived from the numbers (not written by hand).
Checks judge(const Result& result) {
  Checks findings;
  const auto reaches = [](const TrajectoryMetrics& m) { return m.reached ? "reaches" : "does not reach"; };
  for (const CaseResult& c : result.cases) {
    const std::string caseName = "Case " + c.scene.id;
    const TrajectoryMetrics& traditional = metricsOf(result, c, "traditional");
    findings.push_back({caseName + ": traditional APF", reaches(traditional),
                        "the target (" + std::to_string(traditional.sharpTurns) + " turns >= 90 deg in " +
                            std::to_string(traditional.steps) + " steps)"});
    for (const std::string escape : {"tangent", "paper"}) {
      const TrajectoryMetrics& on = metricsOf(result, c, "jssct_" + escape);
      const TrajectoryMetrics& off = metricsOf(result, c, "jssct_" + escape + "_nojitter");
      findings.push_back({caseName + ", escape " + escape + ": jitter rule on", reaches(on),
                          "in " + std::to_string(on.steps) + " steps with " + std::to_string(on.balanceEvents) +
                              " balance events and max turn " + formatNumber(on.turnMax, 1) + " deg"});
      findings.push_back({caseName + ", escape " + escape + ": jitter rule off", reaches(off),
                          "in " + std::to_string(off.steps) + " steps with " + std::to_string(off.balanceEvents) +
                              " balance events, " + std::to_string(off.obstacleCrossings) +
                              " segment(s) through an obstacle, min clearance " + formatNumber(off.minClearance, 3) +
                              " m"});
    }
  }
  return findings;
}

namespace {

std::string header(const Options& options) {
  const config::PlanningConfig defaults;
  std::ostringstream md;
  md << "# F13: Fig. 13a/13b, one UAV in 2-D (`swarmtrack repro fig13`)\n\n"
     << "Seed " << options.seed << ", step L = " << kStepLength << " m, reach radius " << kReachRadius << " m, at most "
     << options.maxSteps << " steps; gains k_att = " << defaults.k_att << ", k_obs = " << defaults.k_obs
     << ", d0 = " << defaults.d0_obstacle << " m, k_ext = " << defaults.k_ext << ", W = " << defaults.balance_window
     << ", escape_steps = " << defaults.escape_steps << ". RRT/RRTConnect: OMPL, 2-D, margin " << kRrtMargin
     << " m, seeded.\n\n"
     << "Columns: steps = first step within the reach radius (the cap if never); turns between successive moves; "
     << "collisions = steps inside a box (SPEC §1); min clearance and crossings are measured on the flown "
     << "segments, so a segment through a point obstacle counts as a crossing.\n\n";
  return md.str();
}

std::string caseSection(const Result& result, const CaseResult& c) {
  report::Table table({"run", "reached", "steps", "path (m)", "sum turn (deg)", "max turn (deg)", "turns >= 90",
                       "balance events", "collisions", "min clearance (m)", "crossings", "paper's Fig. 13"});
  for (std::size_t k = 0; k < result.variants.size(); ++k) {
    const TrajectoryMetrics& m = c.flights[k].metrics;
    table.row({result.variants[k].label, report::yesNo(m.reached), std::to_string(m.steps),
               formatNumber(m.pathLength, 2), formatNumber(m.turnSum, 0), formatNumber(m.turnMax, 1),
               std::to_string(m.sharpTurns), std::to_string(m.balanceEvents), std::to_string(m.collisions),
               formatNumber(m.minClearance, 3), std::to_string(m.obstacleCrossings),
               paperSays(c.scene, result.variants[k])});
  }
  report::Table spreads({"run", "reached", "steps", "path (m)", "max turn (deg)"});
  for (const Spread& s : c.spreads) {
    spreads.row({s.label, std::to_string(s.reached) + "/" + std::to_string(kSpreadSeeds),
                 formatNumber(s.steps / kSpreadSeeds, 1),
                 formatNumber(s.length / kSpreadSeeds, 2) + " (" + formatNumber(s.minLength, 1) + "-" +
                     formatNumber(s.maxLength, 1) + ")",
                 formatNumber(s.turnMax / kSpreadSeeds, 1)});
  }
  const std::uint64_t seed = result.options.seed;
  return "## Case " + c.scene.id + ": " + c.scene.title + "\n\nGeometry: " + c.scene.geometry + ".\n\n" + table.text() +
         "\nSampling planners over seeds " + std::to_string(seed) + ".." + std::to_string(seed + kSpreadSeeds - 1) +
         " (mean, min-max):\n\n" + spreads.text() + "\n";
}

// A finding line; the jitter rule's pair (on, off) shares one line.
std::string findingLines(const Checks& findings) {
  std::string text;
  for (std::size_t k = 0; k < findings.size(); ++k) {
    const Check& f = findings[k];
    const bool pair = f.name.ends_with(": jitter rule on") && k + 1 < findings.size();
    if (!pair) {
      text += "- " + f.name + " " + f.verdict + " " + f.evidence + ".\n";
      continue;
    }
    const Check& off = findings[++k];
    text += "- " + f.name + ": " + f.verdict + " " + f.evidence + "; jitter rule off: " + off.verdict + " " +
            off.evidence + ".\n";
  }
  return text;
}

}  // namespace

std::string markdown(const Result& result, const Checks& findings) {
  std::string text = header(result.options);
  for (const CaseResult& c : result.cases) text += caseSection(result, c);
  return text + "## Findings (generated from the table)\n\n" + findingLines(findings) +
         "\nWhich mechanism escapes: with the jitter rule on, a run whose balance events are 0 got out by the jitter "
         "rule alone (the half turn of a reversal is a 90-degree side step); with it off, only the balance-point "
         "escape can get the UAV out. A crossing > 0 for escape `paper` means eq. (15) pushed the UAV along n_im "
         "through the obstacle.\n";
}

namespace {

nlohmann::json boxesJson(const std::vector<Box>& boxes) {
  nlohmann::json list = nlohmann::json::array();
  for (const Box& box : boxes) {
    list.push_back({{"min", {box.min.x(), box.min.y()}}, {"max", {box.max.x(), box.max.y()}}});
  }
  return list;
}

void writeTrajectories(const Result& result, const CaseResult& c, const std::filesystem::path& file) {
  io::CsvTable trajectories({"run", "step", "x", "y"});
  for (std::size_t k = 0; k < result.variants.size(); ++k) {
    const std::vector<Vec3>& path = c.flights[k].path;
    for (std::size_t step = 0; step < path.size(); ++step) {
      trajectories.rowText({result.variants[k].id, std::to_string(step), io::formatCell(path[step].x()),
                            io::formatCell(path[step].y())});
    }
  }
  trajectories.write(file);
}

void writeMetrics(const Result& result, const std::filesystem::path& file) {
  io::CsvTable csv({"case", "run", "reached", "steps", "path_length_m", "turn_sum_deg", "turn_max_deg", "turns_ge_90",
                    "balance_events", "collisions", "min_clearance_m", "obstacle_crossings", "plan_status"});
  for (const CaseResult& c : result.cases) {
    for (std::size_t k = 0; k < result.variants.size(); ++k) {
      const TrajectoryMetrics& m = c.flights[k].metrics;
      csv.rowText({c.scene.id, result.variants[k].id, m.reached ? "1" : "0", std::to_string(m.steps),
                   io::formatCell(m.pathLength), io::formatCell(m.turnSum), io::formatCell(m.turnMax),
                   std::to_string(m.sharpTurns), std::to_string(m.balanceEvents), std::to_string(m.collisions),
                   io::formatCell(m.minClearance), std::to_string(m.obstacleCrossings),
                   std::to_string(c.flights[k].planStatus)});
    }
  }
  csv.write(file);
}

nlohmann::json sceneJson(const Result& result) {
  nlohmann::json scene = {{"seed", result.options.seed},
                          {"d0", config::PlanningConfig{}.d0_obstacle},
                          {"reach_radius", kReachRadius},
                          {"rrt_margin", kRrtMargin},
                          {"cases", nlohmann::json::array()}};
  for (const CaseResult& c : result.cases) {
    nlohmann::json runs = nlohmann::json::array();
    for (std::size_t k = 0; k < result.variants.size(); ++k) {
      const Variant& v = result.variants[k];
      runs.push_back({{"id", v.id}, {"label", v.label}, {"reached", c.flights[k].metrics.reached}});
    }
    scene["cases"].push_back({{"id", c.scene.id},
                              {"title", c.scene.title},
                              {"start", {c.scene.start.x(), c.scene.start.y()}},
                              {"goal", {c.scene.goal.x(), c.scene.goal.y()}},
                              {"obstacles", boxesJson(c.scene.obstacles)},
                              {"runs", runs}});
  }
  return scene;
}

}  // namespace

void write(const Result& result, const Checks& findings, const std::filesystem::path& out) {
  for (const CaseResult& c : result.cases)
    writeTrajectories(result, c, out / ("fig13" + c.scene.id + "_trajectories.csv"));
  writeMetrics(result, out / "fig13_metrics.csv");
  io::writeFileAtomically(out / "fig13_metrics.md", markdown(result, findings));
  io::writeJson(out / "fig13_scene.json", sceneJson(result));
}

namespace {

void run(const Options& options) {
  const Result result = compute(options);
  const Checks findings = judge(result);
  const std::filesystem::path out(options.out);
  write(result, findings, out);
  std::cout << markdown(result, findings);
  std::cout << "wrote fig13_metrics.md, fig13_metrics.csv, fig13a_trajectories.csv, fig13b_trajectories.csv, "
               "fig13_scene.json to "
            << out.string() << "\n";
  if (options.noPlot) return;
  plot("plot_fig13.py", {out.string()});
  std::cout << "wrote fig13a.png, fig13b.png\n";
}

}  // namespace

Target target() {
  return {"fig13", "Fig. 13a/13b: one UAV, APF variants vs RRT, balance point and gap", [](CLI::App& command) {
            auto options = std::make_shared<Options>();
            command.add_option("--out", options->out, "output directory")->capture_default_str();
            command.add_option("--seed", options->seed, "seed of the sampling planners")->capture_default_str();
            command.add_option("--max-steps", options->maxSteps, "step cap per run")
                ->capture_default_str()
                ->check(CLI::PositiveNumber);
            command.add_flag("--no-plot", options->noPlot, "skip the PNGs");
            return Run([options] { run(*options); });
          }};
}

}  // namespace swarmtrack::experiments::fig13
