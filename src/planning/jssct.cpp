// `jssct`: JSSCT-APF, §III-B and Algorithm 2 of the paper: goal-scaled
// repulsion from UAVs, obstacles and jammers (eqs. 7-12), turning angle and
// jitter rule (eqs. 13, 16), balance-point escape (eq. 15, SPEC §4).
#include "apf_planner.hpp"

namespace swarmtrack::planning_variants {

PlannerRegistry::Entry jssctEntry() {
  static constexpr planning::ApfVariant kVariant{
      .name = "jssct", .law = planning::RepulsionLaw::kGoalScaled, .jammerTerms = true, .singularCases = true};
  return {kVariant.name, "JSSCT-APF (eqs. 7-16): jammer terms, jitter rule, balance-point escape",
          [](const config::PlanningConfig& c) -> std::unique_ptr<Planner> {
            return std::make_unique<planning::ApfPlanner>(kVariant, c);
          }};
}

}  // namespace swarmtrack::planning_variants
