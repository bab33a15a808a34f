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
      BalanceProgress::kDisplacement;        ///< displacement (SPEC) | goal: see docs/model.md §4
  EscapeRule escape = EscapeRule::kTangent;  ///< tangent | paper (eq. 15 literally)
  int escape_steps = 10;                     ///< longest escape, steps (ends once the field carries on)
  bool escape_slide = true;                  ///< tangent escape slides along sources within d0
  double min_distance = 1e-3;                ///< distances to sources clamped to >= this, m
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
    a.field("min_distance", min_distance, "distance clamp near sources, m", positive());
    a.field("rrt", rrt, "");
  }
  bool operator==(const PlanningConfig&) const = default;
};

}  // namespace swarmtrack::config
