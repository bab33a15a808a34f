// `jssct`: JSSCT-APF, §III-B and Algorithm 2 of the paper: goal-scaled
// repulsion from UAVs, obstacles and jammers (eqs. 7-12), turning angle and
// jitter rule (eqs. 13, 16), balance-point escape (eq. 15, SPEC §4).
#include "apf_planner.hpp"
#include "variants.hpp"

namespace swarmtrack::planning {

std::unique_ptr<Planner> makeJssctPlanner(const config::PlanningConfig& config) {
  return std::make_unique<ApfPlanner>(
      ApfVariant{.name = "jssct", .law = RepulsionLaw::kGoalScaled, .jammerTerms = true, .singularCases = true},
      config);
}

}  // namespace swarmtrack::planning
