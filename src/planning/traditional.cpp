// `traditional`: Khatib's APF (O. Khatib, "Real-time obstacle avoidance for
// manipulators and mobile robots", IJRR 1986) as the paper's baseline in
// Fig. 13: repulsion k (1/d - 1/d0)/d^2 n without the goal-distance factor,
// attraction k_att rho n_im, no balance-point escape, no jitter rule. Jammers
// exert no force (the jamming-sensitive term is JSSCT's).
#include "apf_planner.hpp"
#include "variants.hpp"

namespace swarmtrack::planning {

std::unique_ptr<Planner> makeTraditionalPlanner(const config::PlanningConfig& config) {
  return std::make_unique<ApfPlanner>(
      ApfVariant{.name = "traditional", .law = RepulsionLaw::kKhatib, .jammerTerms = false, .singularCases = false},
      config);
}

}  // namespace swarmtrack::planning
