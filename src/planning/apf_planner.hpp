#pragma once
// The stepping loop shared by the APF variants (traditional, sct, jssct):
// field (forces.hpp) -> balance point and escape (eq. 15) -> direction ->
// jitter rule (eq. 16) -> step of L (eq. 14). A variant is a set of flags.
// Internal to the library.

#include "swarmtrack/planning/apf_state.hpp"
#include "swarmtrack/planning/forces.hpp"
#include "swarmtrack/planning/planner.hpp"

#include <string_view>

namespace swarmtrack::planning {

struct ApfVariant {
  std::string_view name;
  RepulsionLaw law = RepulsionLaw::kGoalScaled;
  bool jammerTerms = true;    ///< jammers repel (jssct only)
  bool singularCases = true;  ///< jitter rule and balance-point escape (sct, jssct); off: traditional
};

class ApfPlanner final : public Planner {
 public:
  ApfPlanner(const ApfVariant& variant, const config::PlanningConfig& config);

  [[nodiscard]] std::string_view name() const override { return variant_.name; }
  [[nodiscard]] std::unique_ptr<PlannerState> initialState(int uavCount) const override;
  void step(const PlanningInput& input, PlannerState& state, Points& next, Rng& rng) const override;

 private:
  /// From this many UAVs a step runs its moves on the OpenMP threads.
  static constexpr Index kThreadedAbove = 2048;

  /// UAV i's move of one step into next.row(i) (the neighbour lists and jammer cells are built).
  void moveUav(Index i, const PlanningInput& input, const FieldParams& params, const Obstacles& obstacles,
               const Points& jammers, ApfState& state, Points& next) const;
  /// Balance detection and escape for UAV i: returns the force to move along
  /// (the field's, or F_ext during an escape).
  Vec3 balanceAndEscape(Index i, const Vec3& x, const Vec3& goal, const Field& field, const Vec3& force,
                        const PlanningInput& input, const FieldParams& params, ApfState& state) const;
  /// Starts an escape at a balance point: counts it and fixes the tangent direction.
  void startEscape(Index i, const Field& field, ApfState& state) const;
  /// A building on the way towards the goal, within d0 + L.
  bool wayBlocked(const Vec3& x, const Field& field, const PlanningInput& input, const FieldParams& params) const;
  /// The tangent escape direction with the component into nearby sources removed.
  Vec3 slide(Index i, const Vec3& x, const Vec3& direction, const Vec3& nGoal, const PlanningInput& input,
             const FieldParams& params, const ApfState& state) const;

  ApfVariant variant_;
  FieldParams params_;  ///< kRep and kJam are replaced by PlanningInput::gains each step
  bool jitterRule_;
  bool escapeEnabled_;
  bool progressByGoal_;
  config::EscapeRule escape_;
  bool slide_;
  config::SlideOrder slideOrder_;
  double balanceEpsilon_;
  int window_;
  int escapeSteps_;
  bool leaveWhenClear_;  ///< escape_leave: clear (tangent escapes only)
  int escapeMaxSteps_;
  double kExt_;
};

}  // namespace swarmtrack::planning
