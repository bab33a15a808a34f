// `traditional`: Khatib's APF (O. Khatib, "Real-time obstacle avoidance for
// manipulators and mobile robots", IJRR 1986) as the paper's baseline in
// Fig. 13: repulsion k (1/d - 1/d0)/d^2 n without the goal-distance factor,
// attraction k_att rho n_im, no balance-point escape, no jitter rule. Jammers
// exert no force (the jamming-sensitive term is JSSCT's).
#include "apf_planner.hpp"

namespace swarmtrack::planning_variants {

PlannerRegistry::Entry traditionalEntry() {
  static constexpr planning::ApfVariant kVariant{
      .name = "traditional", .law = planning::RepulsionLaw::kKhatib, .jammerTerms = false, .singularCases = false};
  return {kVariant.name, "Khatib APF: no goal factor, no escape, no jitter rule (Fig. 13 baseline)",
          [](const config::PlanningConfig& c) -> std::unique_ptr<Planner> {
            return std::make_unique<planning::ApfPlanner>(kVariant, c);
          }};
}

}  // namespace swarmtrack::planning_variants
