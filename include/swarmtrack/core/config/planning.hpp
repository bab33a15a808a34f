#pragma once
// Trajectory planning parameters (SPEC §4, Algorithm 2).

#include "swarmtrack/core/config/archive.hpp"

#include <string>

namespace swarmtrack::config {

struct RrtConfig {
  double range = 0.0;          ///< maximum tree edge length, m (0: OMPL's default)
  double goal_bias = 0.05;     ///< probability of sampling the goal
  double time_limit = 1.0;     ///< planning time limit, s
  double margin = 0.5;         ///< clearance kept from obstacles and jammers, m

  template <class A>
  void visit(A& a) {
    a.field("range", range, "maximum edge length, m (0: OMPL default)", nonNegative());
    a.field("goal_bias", goal_bias, "goal sampling probability", between(0.0, 1.0));
    a.field("time_limit", time_limit, "planning time limit, s", positive());
    a.field("margin", margin, "clearance from obstacles and jammers, m", nonNegative());
  }
  bool operator==(const RrtConfig&) const = default;
};

struct PlanningConfig {
  std::string planner = "jssct";   ///< traditional | sct | jssct | rrt | rrt_connect
  double k_att = 5.0;              ///< attraction gain (eq. 8)
  double k_rep = 10.0;             ///< initial UAV repulsion gain k_rep(0) (eqs. 10-11)
  double k_obs = 10.0;             ///< obstacle repulsion gain
  double k_jam = 10.0;             ///< initial jammer repulsion gain k_jam(0)
  double k_ext = 5.0;              ///< external force gain (eq. 15)
  double d0_uav = 5.0;             ///< influence distance of UAVs, m
  double d0_obstacle = 5.0;        ///< influence distance of obstacles, m
  double d0_jammer = 5.0;          ///< influence distance of jammers, m
  double q = 1.0;                  ///< goal-distance exponent q
  bool jitter_rule = true;         ///< halve turns of 90 degrees or more (eq. 16)
  double balance_epsilon = 1e-3;   ///< balance point when |F_tot| <= this * |F_att|
  int balance_window = 10;         ///< ... or no net progress over this many moving steps
  std::string escape = "tangent";  ///< tangent | paper (eq. 15 literally)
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
    a.choice("escape", escape, {"tangent", "paper"}, "external force at a balance point");
    a.field("rrt", rrt, "");
  }
  bool operator==(const PlanningConfig&) const = default;
};

}  // namespace swarmtrack::config
