#pragma once
// World and time parameters (SPEC §1). Units: metres, seconds.

#include "swarmtrack/core/config/archive.hpp"

#include <cmath>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace swarmtrack {
/// The registered motion models' names, in registration order (world/motion.cpp).
std::span<const std::string_view> targetMotionNames();
std::span<const std::string_view> jammerMotionNames();
}  // namespace swarmtrack

namespace swarmtrack::config {

/// Ring targets' headings.
enum class TargetHeading { kRandom, kOutward };
inline constexpr std::array<Named<TargetHeading>, 2> kTargetHeadingNames{
    {{"random", TargetHeading::kRandom}, {"outward", TargetHeading::kOutward}}};

/// Initial UAV placement.
enum class DeploymentKind { kClustered, kUniform };
inline constexpr std::array<Named<DeploymentKind>, 2> kDeploymentKindNames{
    {{"clustered", DeploymentKind::kClustered}, {"uniform", DeploymentKind::kUniform}}};

/// Obstacle kinds (world/obstacle.hpp): box is the original and the default.
enum class ObstacleKindName { kBox, kPrism, kCylinder };
inline constexpr std::array<Named<ObstacleKindName>, 3> kObstacleKindNames{
    {{"box", ObstacleKindName::kBox}, {"prism", ObstacleKindName::kPrism}, {"cylinder", ObstacleKindName::kCylinder}}};

/// Why a footprint ([x, y] pairs) is not a simple polygon: fewer than 3
/// distinct corners, a pair that is not 2 finite numbers, zero area or two
/// edges that cross or touch; empty when it is one (src/world/obstacle.cpp).
std::string footprintProblem(const std::vector<std::vector<double>>& points);

/// One obstacle: an axis-aligned box (min, max; a point obstacle has
/// min == max), a prism (footprint extruded from base to top) or a vertical
/// cylinder (centre, radius, base, top).
struct BoxConfig {
  ObstacleKindName kind = ObstacleKindName::kBox;  ///< box | prism | cylinder
  Vec3 min = Vec3::Zero();                         ///< box: lower corner, m
  Vec3 max = Vec3::Zero();                         ///< box: upper corner, m
  std::vector<std::vector<double>> footprint;      ///< prism: [x, y] corners, either winding, m
  std::vector<double> centre;                      ///< cylinder: [x, y], m
  double radius = 0.0;                             ///< cylinder: radius, m
  double base = 0.0;                               ///< prism, cylinder: bottom height, m
  double top = 0.0;                                ///< prism, cylinder: top height, m

  BoxConfig() = default;
  /// A box (the original two-corner form).
  BoxConfig(const Vec3& lower, const Vec3& upper) : min(lower), max(upper) {}

  template <class A>
  void visit(A& a) {
    a.choice("kind", kind, kObstacleKindNames, "box | prism | cylinder");
    a.field("min", min, "box: lower corner [x, y, z], m");
    a.field("max", max, "box: upper corner [x, y, z], m");
    a.field("footprint", footprint, "prism: corners [[x, y], ...], either winding, m");
    a.field("centre", centre, "cylinder: centre [x, y], m");
    a.field("radius", radius, "cylinder: radius, m", nonNegative());
    a.field("base", base, "prism, cylinder: bottom height, m");
    a.field("top", top, "prism, cylinder: top height, m");
  }
  void validate(const Scope& scope) const {
    if (kind != ObstacleKindName::kBox && base > top) scope.fail("top", top, "below base = " + formatNumber(base));
    if (kind == ObstacleKindName::kPrism) {
      const std::string problem = footprintProblem(footprint);
      if (!problem.empty()) scope.fail("footprint", std::to_string(footprint.size()) + " corners", problem);
    }
    if (kind == ObstacleKindName::kCylinder) {
      if (centre.size() != 2) scope.fail("centre", std::to_string(centre.size()) + " numbers", "must be [x, y]");
      if (!(radius > 0.0)) scope.fail("radius", radius, "a cylinder needs radius > 0");
    }
    if (kind != ObstacleKindName::kBox) return;
    for (int axis = 0; axis < 3; ++axis) {
      if (min[axis] > max[axis]) {
        scope.fail("min", formatValue(min) + " (max " + formatValue(max) + ")",
                   "box has min > max on axis " + std::string(1, "xyz"[axis]));
      }
    }
  }
  bool operator==(const BoxConfig&) const = default;
};

/// Buildings from an OpenStreetMap-style GeoJSON file (world/geojson.hpp):
/// every Polygon and MultiPolygon footprint becomes a prism.
struct BuildingsConfig {
  std::string geojson;               ///< FeatureCollection file, relative to the scenario file; empty: none
  std::vector<double> origin{0, 0};  ///< [lon, lat] of the local frame's origin, degrees
  double default_height = 10.0;      ///< height when a feature has neither height nor building:levels, m
  double level_height = 3.0;         ///< m per building:levels

  template <class A>
  void visit(A& a) {
    a.field("geojson", geojson, "GeoJSON FeatureCollection of footprints (relative to the scenario file)");
    a.field("origin", origin, "[lon, lat] of the local east-north origin, degrees");
    a.field("default_height", default_height, "height without height or building:levels, m", positive());
    a.field("level_height", level_height, "m per building:levels", positive());
  }
  void validate(const Scope& scope) const {
    if (origin.size() != 2 || !(std::abs(origin[1]) < 90.0) || !std::isfinite(origin[0]))
      scope.fail("origin", std::to_string(origin.size()) + " numbers", "must be [lon, lat] with |lat| < 90");
  }
  bool operator==(const BuildingsConfig&) const = default;
};

/// A target given explicitly (overrides the ring when the list is non-empty).
struct TargetSpec {
  Vec3 position = Vec3::Zero();  ///< start position, m
  Vec3 velocity = Vec3::Zero();  ///< constant velocity, m/s

  template <class A>
  void visit(A& a) {
    a.field("position", position, "start position, m");
    a.field("velocity", velocity, "constant velocity, m/s");
  }
  bool operator==(const TargetSpec&) const = default;
};

struct DeploymentConfig {
  DeploymentKind kind = DeploymentKind::kClustered;  ///< clustered | uniform
  int groups = 5;                                    ///< clustered: number of launch groups
  double launch_square = 121.1;                      ///< clustered: side of the square of launch points, m
  Vec3 launch_center{0.0, 0.0, 40.0};                ///< clustered: centre of that square (z = altitude), m
  double sigma = 5.72;                               ///< clustered: isotropic Gaussian spread per axis, m
  Vec3 box_min{-60.0, -60.0, 30.0};                  ///< uniform: lower corner of the deployment box, m
  Vec3 box_max{60.0, 60.0, 50.0};                    ///< uniform: upper corner, m
  std::vector<Vec3> centers;  ///< clustered: explicit launch points (overrides the square; one per group)

  template <class A>
  void visit(A& a) {
    a.choice("kind", kind, kDeploymentKindNames, "initial UAV placement");
    a.field("groups", groups, "clustered: number of launch groups", atLeast(1));
    a.field("launch_square", launch_square, "clustered: side of the launch square, m", nonNegative());
    a.field("launch_center", launch_center, "clustered: centre of the launch square, m");
    a.field("sigma", sigma, "clustered: Gaussian spread per axis, m", nonNegative());
    a.field("box_min", box_min, "uniform: lower corner, m");
    a.field("box_max", box_max, "uniform: upper corner, m");
    a.field("centers", centers, "clustered: explicit launch points, one per group (overrides the square)");
  }
  void validate(const Scope& scope) const {
    for (int axis = 0; axis < 3; ++axis) {
      if (box_min[axis] > box_max[axis]) scope.fail("box_min", formatValue(box_min), "box has min > max");
    }
    if (!centers.empty() && static_cast<int>(centers.size()) != groups) {
      scope.fail("centers", std::to_string(centers.size()) + " entries",
                 "must list exactly groups = " + std::to_string(groups) + " launch points");
    }
  }
  bool operator==(const DeploymentConfig&) const = default;
};

/// crossing: targets 2k and 2k+1 reach the same point at `time`, their
/// headings `angle_deg` apart (an odd last target keeps its ring motion).
struct CrossingConfig {
  double angle_deg = 90.0;  ///< angle between the two headings of a pair, degrees
  double time = 60.0;       ///< when the pair meets, s

  template <class A>
  void visit(A& a) {
    a.field("angle_deg", angle_deg, "angle between a pair's headings, degrees");
    a.field("time", time, "when a pair's paths cross, s", nonNegative());
  }
  bool operator==(const CrossingConfig&) const = default;
};

/// random_waypoint: fly to a uniform point of the box at a uniform speed,
/// pause, repeat.
struct RandomWaypointConfig {
  Vec3 box_min{-350.0, -350.0, 30.0};  ///< lower corner of the waypoint box, m
  Vec3 box_max{350.0, 350.0, 30.0};    ///< upper corner, m
  double speed_min = 2.0;              ///< m/s
  double speed_max = 4.0;              ///< m/s
  double pause = 5.0;                  ///< pause at each waypoint, s

  template <class A>
  void visit(A& a) {
    a.field("box_min", box_min, "waypoint box lower corner, m");
    a.field("box_max", box_max, "waypoint box upper corner, m");
    a.field("speed_min", speed_min, "slowest leg speed, m/s", positive());
    a.field("speed_max", speed_max, "fastest leg speed, m/s", positive());
    a.field("pause", pause, "pause at a waypoint, s", nonNegative());
  }
  void validate(const Scope& scope) const {
    for (int axis = 0; axis < 3; ++axis) {
      if (box_min[axis] > box_max[axis]) scope.fail("box_min", formatValue(box_min), "box has min > max");
    }
    if (speed_min > speed_max) scope.fail("speed_min", speed_min, "must not exceed speed_max");
  }
  bool operator==(const RandomWaypointConfig&) const = default;
};

struct TargetsConfig {
  double ring_radius = 350.0;                      ///< targets start on a ring of this radius around the origin, m
  double altitude = 30.0;                          ///< target altitude, m
  double speed = 3.0;                              ///< v_tar, m/s (same for all)
  TargetHeading heading = TargetHeading::kRandom;  ///< random (uniform per seed) | outward (radial)
  std::vector<TargetSpec> list;                    ///< explicit targets; when non-empty, overrides the ring
  std::string motion = "radial";  ///< radial | crossing | random_waypoint | evasive | circle | from_file
  CrossingConfig crossing;
  RandomWaypointConfig random_waypoint;
  double evade_radius = 30.0;   ///< evasive: flees the nearest UAV closer than this, m
  double circle_radius = 50.0;  ///< circle: radius of each target's circle (centre left of its heading), m
  std::string file;             ///< from_file: CSV target,time,x,y,z (relative to the working folder)

  template <class A>
  void visit(A& a) {
    a.field("ring_radius", ring_radius, "start ring radius, m", nonNegative());
    a.field("altitude", altitude, "altitude, m");
    a.field("speed", speed, "v_tar, m/s", nonNegative());
    a.choice("heading", heading, kTargetHeadingNames, "ring targets' headings");
    a.field("list", list, "explicit targets (position, velocity); overrides the ring");
    a.choice("motion", motion, targetMotionNames(), "target motion model");
    a.field("crossing", crossing, "");
    a.field("random_waypoint", random_waypoint, "");
    a.field("evade_radius", evade_radius, "evasive: flee radius, m", nonNegative());
    a.field("circle_radius", circle_radius, "circle: radius, m", positive());
    a.field("file", file, "from_file: CSV of timed waypoints (target,time,x,y,z)");
  }
  bool operator==(const TargetsConfig&) const = default;
};

/// Jammer m keeps a fixed offset from target m, in the target's heading frame.
struct JammerConfig {
  double offset_left = 6.0;              ///< horizontal offset to the left of the heading, m
  double offset_up = 3.0;                ///< vertical offset, m
  double offset_forward = 0.0;           ///< offset along the heading, m
  std::string motion = "follow_target";  ///< follow_target | static | pursue
  double speed = 3.0;                    ///< pursue: jammer speed, m/s

  template <class A>
  void visit(A& a) {
    a.field("offset_left", offset_left, "offset left of the target's heading, m");
    a.field("offset_up", offset_up, "offset up, m");
    a.field("offset_forward", offset_forward, "offset along the heading, m");
    a.choice("motion", motion, jammerMotionNames(), "jammer motion model");
    a.field("speed", speed, "pursue: jammer speed, m/s", nonNegative());
  }
  bool operator==(const JammerConfig&) const = default;
};

/// The paper's density at any N (scaledWorld): `per_group` UAVs per launch
/// group, one target and one jammer per group, and the launch square and
/// target ring scaled by sqrt(groups / base_groups). Off when per_group = 0.
struct ScaleConfig {
  int per_group = 0;    ///< UAVs per launch group (the paper: 20); 0 = the fields as written
  int base_groups = 5;  ///< the group count the written launch_square and ring_radius are for

  template <class A>
  void visit(A& a) {
    a.field("per_group", per_group, "UAVs per group: groups = targets = round(N / per_group); 0 = off", atLeast(0));
    a.field("base_groups", base_groups, "groups the written launch_square and ring_radius are for", atLeast(1));
  }
  bool operator==(const ScaleConfig&) const = default;
};

struct WorldConfig {
  int uavs = 100;            ///< N
  int targets = 5;           ///< M (also the number of jammers)
  double step_length = 0.5;  ///< L, m per step
  double v_max = 20.0;       ///< V_max, m/s (P1g)
  double d_max = 10.0;       ///< completion radius (P1e), m
  double r_collide = 0.5;    ///< collision distance UAV–UAV and UAV–jammer, m
  DeploymentConfig deployment;
  TargetsConfig target;
  JammerConfig jammer;
  std::vector<BoxConfig> obstacles;  ///< K obstacles (boxes, prisms, cylinders)
  BuildingsConfig buildings;         ///< more obstacles: prisms from a GeoJSON file
  ScaleConfig scale;                 ///< density kept from N alone (scaledWorld)

  template <class A>
  void visit(A& a) {
    a.field("uavs", uavs, "N, number of UAVs", atLeast(2));
    a.field("targets", targets, "M, number of targets (and jammers)", atLeast(1));
    a.field("step_length", step_length, "L, UAV step length per step, m", positive());
    a.field("v_max", v_max, "V_max, maximum UAV speed, m/s", positive());
    a.field("d_max", d_max, "completion radius around the associated target, m", positive());
    a.field("r_collide", r_collide, "collision distance, m", positive());
    a.field("deployment", deployment, "");
    a.field("target", target, "");
    a.field("jammer", jammer, "");
    a.field("obstacles", obstacles, "boxes (min, max; a point obstacle has min == max), prisms, cylinders");
    a.field("buildings", buildings, "");
    a.field("scale", scale, "");
  }
  void validate(const Scope& scope) const {
    if (targets > uavs && scale.per_group == 0)
      scope.fail("targets", std::to_string(targets), "M must not exceed N = " + std::to_string(uavs));
    if (!target.list.empty() && static_cast<int>(target.list.size()) != targets) {
      scope.fail("target.list", std::to_string(target.list.size()) + " entries",
                 "must list exactly M = " + std::to_string(targets) + " targets");
    }
  }
  bool operator==(const WorldConfig&) const = default;
};

struct TimeConfig {
  double slot_duration = 10.0;  ///< T, s
  int subslots = 100;           ///< Y, steps per slot (Δt = T/Y)
  int slots = 15;               ///< Λ, nominal horizon in slots
  int max_steps = 6000;         ///< a run stops here if not complete

  template <class A>
  void visit(A& a) {
    a.field("slot_duration", slot_duration, "T, slot length, s", positive());
    a.field("subslots", subslots, "Y, sub-slots (steps) per slot", atLeast(1));
    a.field("slots", slots, "Lambda, nominal number of slots", atLeast(1));
    a.field("max_steps", max_steps, "a run stops after this many steps", atLeast(1));
  }
  [[nodiscard]] double stepDuration() const { return slot_duration / subslots; }
  bool operator==(const TimeConfig&) const = default;
};

}  // namespace swarmtrack::config
