#pragma once
// Tunables of the sampling planners (OMPL RRT, RRTConnect).

#include "swarmtrack/core/config/archive.hpp"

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

}  // namespace swarmtrack::config
