#pragma once
// Trajectory planning parameters (SPEC §4, Algorithm 2).

#include "swarmtrack/core/config/archive.hpp"

#include <string>

namespace swarmtrack::config {

struct RrtConfig {
  double range = 0.0;            ///< maximum tree edge length, m (0: OMPL's default)
  double goal_bias = 0.05;       ///< probability of sampling the goal
  double time_limit = 1.0;       ///< planning time limit, s
  double margin = 0.5;           ///< clearance kept from obstacles (boxes), m
  double jammer_radius = 0.5;    ///< radius of the sphere around each jammer a path must avoid, m
  int dimensions = 3;            ///< 3: plan in x-y-z; 2: plan in the x-y plane at the start altitude (Fig. 13)
  double goal_tolerance = 0.25;  ///< a path ends within this of the goal, m
  int max_iterations = 100000;   ///< iteration cap of one search (the deterministic stop; see time_limit)
  double padding = 10.0;         ///< sampling box = bounding box of the scene plus this, m
  double resolution = 0.02;      ///< motion-check step along an edge, m

  template <class A>
  void visit(A& a) {
    a.field("range", range, "maximum edge length, m (0: OMPL default)", nonNegative());
    a.field("goal_bias", goal_bias, "goal sampling probability", between(0.0, 1.0));
    a.field("time_limit", time_limit, "planning time limit, s (a search stopped by it is not reproducible)",
            positive());
    a.field("margin", margin, "clearance from obstacles, m", nonNegative());
    a.field("jammer_radius", jammer_radius, "keep-out sphere radius around jammers, m", nonNegative());
    a.field("dimensions", dimensions, "planning space: 3 (x, y, z) or 2 (x, y at the start altitude)", between(2, 3));
    a.field("goal_tolerance", goal_tolerance, "path ends within this of the goal, m", positive());
    a.field("max_iterations", max_iterations, "iteration cap of one search", atLeast(1));
    a.field("padding", padding, "sampling box padding around the scene, m", nonNegative());
    a.field("resolution", resolution, "motion-check step along an edge, m", positive());
  }
  bool operator==(const RrtConfig&) const = default;
};

struct PlanningConfig {
  std::string planner = "jssct";                  ///< traditional | sct | jssct | rrt | rrt_connect
  double k_att = 5.0;                             ///< attraction gain (eq. 8)
  double k_rep = 10.0;                            ///< initial UAV repulsion gain k_rep(0) (eqs. 10-11)
  double k_obs = 10.0;                            ///< obstacle repulsion gain
  double k_jam = 10.0;                            ///< initial jammer repulsion gain k_jam(0)
  double k_ext = 5.0;                             ///< external force gain (eq. 15)
  double d0_uav = 5.0;                            ///< influence distance of UAVs, m
  double d0_obstacle = 5.0;                       ///< influence distance of obstacles, m
  double d0_jammer = 5.0;                         ///< influence distance of jammers, m
  double q = 1.0;                                 ///< goal-distance exponent q
  bool jitter_rule = true;                        ///< halve turns of 90 degrees or more (eq. 16)
  double balance_epsilon = 1e-3;                  ///< balance point when |F_tot| <= this * |F_att|
  int balance_window = 10;                        ///< ... or no net progress over this many moving steps
  std::string balance_progress = "displacement";  ///< displacement (SPEC) | goal: see docs/model.md §4
  std::string escape = "tangent";                 ///< tangent | paper (eq. 15 literally)
  int escape_steps = 10;                          ///< longest escape, steps (ends once the field carries on)
  bool escape_slide = true;                       ///< tangent escape slides along sources within d0
  double min_distance = 1e-3;                     ///< distances to sources clamped to >= this, m
  RrtConfig rrt;

  template <class A>
  void visit(A& a) {
    a.choice("planner", planner, {"traditional", "sct", "jssct", "rrt", "rrt_connect"}, "trajectory planner");
    a.field("k_att", k_att, "attraction gain", nonNegative());
    a.field("k_rep", k_rep, "UAV repulsion gain k_rep(0)", nonNegative());
    a.field("k_obs", k_obs, "obstacle repulsion gain", nonNegative());
    a.field("k_jam", k_jam, "jammer repulsion gain k_jam(0)", nonNegative());
    a.field("k_ext", k_ext, "external force gain", nonNegative());
    a.field("d0_uav", d0_uav, "UAV influence distance, m", positive());
    a.field("d0_obstacle", d0_obstacle, "obstacle influence distance, m", positive());
    a.field("d0_jammer", d0_jammer, "jammer influence distance, m", positive());
    a.field("q", q, "goal-distance exponent", positive());
    a.field("jitter_rule", jitter_rule, "halve turns >= 90 degrees (eq. 16)");
    a.field("balance_epsilon", balance_epsilon, "balance point force ratio", nonNegative());
    a.field("balance_window", balance_window, "moving steps without net progress", atLeast(1));
    a.choice("balance_progress", balance_progress, {"displacement", "goal"},
             "no-progress test: net displacement or goal-distance decrease below L");
    a.choice("escape", escape, {"tangent", "paper"}, "external force at a balance point");
    a.field("escape_steps", escape_steps, "maximum escape length, steps", atLeast(1));
    a.field("escape_slide", escape_slide, "tangent escape slides along sources instead of entering them");
    a.field("min_distance", min_distance, "distance clamp near sources, m", positive());
    a.field("rrt", rrt, "");
  }
  bool operator==(const PlanningConfig&) const = default;
};

}  // namespace swarmtrack::config
