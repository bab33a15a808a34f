#pragma once
// Trajectory planning parameters (SPEC §4, Algorithm 2).

#include "swarmtrack/core/config/archive.hpp"
#include "swarmtrack/planning/rrt_config.hpp"

#include <span>
#include <string>
#include <string_view>

namespace swarmtrack {
/// The registered variants' names, in registration order (planning/registry.cpp).
std::span<const std::string_view> plannerNames();
}  // namespace swarmtrack

namespace swarmtrack::config {

/// The external force at a balance point.
enum class EscapeRule { kTangent, kPaper };
inline constexpr std::array<Named<EscapeRule>, 2> kEscapeRuleNames{
    {{"tangent", EscapeRule::kTangent}, {"paper", EscapeRule::kPaper}}};

/// The no-progress test of balance-point detection.
enum class BalanceProgress { kDisplacement, kGoal };
inline constexpr std::array<Named<BalanceProgress>, 2> kBalanceProgressNames{
    {{"displacement", BalanceProgress::kDisplacement}, {"goal", BalanceProgress::kGoal}}};

/// The order in which the escape's slide removes components into sources.
enum class SlideOrder { kObstaclesLast, kAsFound };
inline constexpr std::array<Named<SlideOrder>, 2> kSlideOrderNames{
    {{"obstacles_last", SlideOrder::kObstaclesLast}, {"as_found", SlideOrder::kAsFound}}};

/// When an escape may end: after escape_steps, or once the way to the goal is clear.
enum class EscapeLeave { kClear, kSteps };
inline constexpr std::array<Named<EscapeLeave>, 2> kEscapeLeaveNames{
    {{"clear", EscapeLeave::kClear}, {"steps", EscapeLeave::kSteps}}};

/// What a UAV within d_max of its goal does.
enum class HoldRule { kFollow, kStay };
inline constexpr std::array<Named<HoldRule>, 2> kHoldRuleNames{
    {{"follow", HoldRule::kFollow}, {"stay", HoldRule::kStay}}};

/// The safety layer after the planner: none, or moves projected onto the free space.
enum class Safety { kProject, kNone };
inline constexpr std::array<Named<Safety>, 2> kSafetyNames{{{"project", Safety::kProject}, {"none", Safety::kNone}}};

struct PlanningConfig {
  std::string planner = "jssct";  ///< traditional | sct | jssct | rrt | rrt_connect
  double k_att = 5.0;             ///< attraction gain (eq. 8)
  double k_rep = 10.0;            ///< initial UAV repulsion gain k_rep(0) (eqs. 10-11)
  double k_obs = 10.0;            ///< obstacle repulsion gain
  double k_jam = 10.0;            ///< initial jammer repulsion gain k_jam(0)
  double k_ext = 5.0;             ///< external force gain (eq. 15)
  double d0_uav = 5.0;            ///< influence distance of UAVs, m
  double d0_obstacle = 5.0;       ///< influence distance of obstacles, m
  double d0_jammer = 5.0;         ///< influence distance of jammers, m
  double q = 1.0;                 ///< goal-distance exponent q
  bool jitter_rule = true;        ///< halve turns of 90 degrees or more (eq. 16)
  double balance_epsilon = 1e-3;  ///< balance point when |F_tot| <= this * |F_att|
  int balance_window = 10;        ///< ... or no net progress over this many moving steps
  BalanceProgress balance_progress =
      BalanceProgress::kDisplacement;                   ///< displacement (SPEC) | goal: see docs/model.md §4
  EscapeRule escape = EscapeRule::kTangent;             ///< tangent | paper (eq. 15 literally)
  int escape_steps = 10;                                ///< longest escape, steps (ends once the field carries on)
  bool escape_slide = true;                             ///< tangent escape slides along sources within d0
  SlideOrder slide_order = SlideOrder::kObstaclesLast;  ///< obstacles_last | as_found (boxes, jammers, UAVs)
  EscapeLeave escape_leave = EscapeLeave::kClear;       ///< clear: an escape lasts while a building blocks the way
  int escape_max_steps = 400;                           ///< escape_leave: clear: longest escape, steps
  double min_distance = 1e-3;                           ///< distances to sources clamped to >= this, m
  HoldRule hold = HoldRule::kFollow;                    ///< within d_max: follow the target (capped) | stay (SPEC §4)
  double follow_radius = 0.5;                           ///< hold: follow also closes in to this fraction of d_max
  Safety safety = Safety::kProject;                     ///< project: no move enters a box or comes within r_collide
  double safety_clearance = 0.01;                       ///< the safety layer's margin to boxes and beyond r_collide, m
  RrtConfig rrt;

  template <class A>
  void visit(A& a) {
    a.choice("planner", planner, plannerNames(), "trajectory planner");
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
    a.choice("balance_progress", balance_progress, kBalanceProgressNames,
             "no-progress test: net displacement or goal-distance decrease below L");
    a.choice("escape", escape, kEscapeRuleNames, "external force at a balance point");
    a.field("escape_steps", escape_steps, "maximum escape length, steps", atLeast(1));
    a.field("escape_slide", escape_slide, "tangent escape slides along sources instead of entering them");
    a.choice("slide_order", slide_order, kSlideOrderNames,
             "escape slide order: obstacles last (a wall is never re-entered) or as found");
    a.choice("escape_leave", escape_leave, kEscapeLeaveNames,
             "escape ends: clear = not before the way to the goal is free of buildings; steps = after escape_steps");
    a.field("escape_max_steps", escape_max_steps, "escape_leave: clear: longest escape, steps", atLeast(1));
    a.field("min_distance", min_distance, "distance clamp near sources, m", positive());
    a.choice("hold", hold, kHoldRuleNames,
             "within d_max of the goal: follow its velocity (at most L and v_max per step) or stay");
    a.field("follow_radius", follow_radius, "hold: follow closes in to this fraction of d_max", between(0.0, 1.0));
    a.choice("safety", safety, kSafetyNames,
             "safety layer: project moves out of buildings, jammers and other UAVs, or none");
    a.field("safety_clearance", safety_clearance, "safety layer margin, m", positive());
    a.field("rrt", rrt, "");
  }
  bool operator==(const PlanningConfig&) const = default;
};

}  // namespace swarmtrack::config
