#pragma once
// F13 (SPEC §7): Fig. 13a/13b, a single UAV in 2-D, APF variants vs RRT.
// One UAV in the plane z = 0, start (0, 0); case a: target (10, 10) with a
// point obstacle on the line; case b: target (15, 15) through a gap under
// 1 m wide. Runs the traditional APF, JSSCT-APF with both escapes, each JSSCT
// variant with the jitter rule off, RRT and RRTConnect. Geometry and its
// reasons: docs/model.md §4.

#include "report.hpp"
#include "target.hpp"

#include "swarmtrack/planning/config.hpp"
#include "swarmtrack/planning/trajectory_metrics.hpp"
#include "swarmtrack/world/box.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace swarmtrack::experiments::fig13 {

struct Options {
  std::string out = "results/fig13";
  std::uint64_t seed = 1;  ///< seed of the sampling planners
  int maxSteps = 600;      ///< step cap per flight
  bool noPlot = false;
};

struct Case {
  std::string id;
  std::string title;
  Vec3 start;
  Vec3 goal;
  std::vector<Box> obstacles;
  std::string geometry;  ///< one line for the report
};

/// A planner with its settings, as one row of the table.
struct Variant {
  std::string id;
  std::string label;
  config::PlanningConfig planning;
  bool sampling = false;  ///< a sampling planner (RRT): also flown over 20 seeds
};

struct Flight {
  std::vector<Vec3> path;
  TrajectoryMetrics metrics;
  int planStatus = 0;
};

/// A sampling planner over kSpreadSeeds seeds: mean, and the range of path lengths.
struct Spread {
  std::string label;
  int reached = 0;
  double steps = 0.0, length = 0.0, turnMax = 0.0;
  double minLength = 1e300, maxLength = 0.0;
};
inline constexpr int kSpreadSeeds = 20;

struct CaseResult {
  Case scene;
  std::vector<Flight> flights;  ///< one per variant, in Result::variants order
  std::vector<Spread> spreads;  ///< the sampling variants
};

struct Result {
  Options options;
  std::vector<Variant> variants;
  std::vector<CaseResult> cases;  ///< a, b
};

/// Flies every variant in both cases, the sampling ones over kSpreadSeeds seeds too.
Result compute(const Options& options);
/// The findings, per case: traditional APF, then for escape tangent and
/// paper the jitter rule on and off (whether each reaches, and how).
Checks judge(const Result& result);
/// fig13_metrics.md.
std::string markdown(const Result& result, const Checks& findings);
/// fig13_metrics.csv, fig13{a,b}_trajectories.csv, fig13_metrics.md, fig13_scene.json.
void write(const Result& result, const Checks& findings, const std::filesystem::path& out);

Target target();

}  // namespace swarmtrack::experiments::fig13
