// The hold rule shared by every planner: what a UAV within d_max of its goal does.
#include "swarmtrack/planning/planner.hpp"

#include <algorithm>

namespace swarmtrack {

// hold: follow moves with the goal, so a UAV that has reached a moving target
// stays within d_max of it (SPEC §4's hold-at-d_max leaves it behind). It
// also closes in to followRadius: UAVs that hold at the d_max boundary would
// keep later ones (repelled by them) outside it.
Vec3 holdPosition(const PlanningInput& input, Index i, const Vec3& x, const Vec3& goal) {
  if (input.hold == config::HoldRule::kStay || input.goalVelocities == nullptr) return x;
  const double cap = std::min(input.stepLength, input.maxSpeed * input.stepDuration);
  Vec3 step = input.goalVelocities->row(i).transpose() * input.stepDuration;
  const double length = step.norm();
  if (length >= cap) return x + step * (cap / length);
  const Vec3 toGoal = goal - x;
  const double rho = toGoal.norm();
  const double closing = std::min(rho - input.followRadius, cap - length);
  if (closing > 0.0) step += toGoal * (closing / rho);
  return x + step;
}

}  // namespace swarmtrack
