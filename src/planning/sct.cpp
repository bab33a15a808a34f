// `sct`: the singular-case-tolerant APF of the paper's baselines ([06]):
// JSSCT-APF (eqs. 7-16) without the jammer terms. Gain adaptation is the
// engine's: it passes k_rep(0) for the baselines.
#include "apf_planner.hpp"

namespace swarmtrack::planning_variants {

PlannerRegistry::Entry sctEntry() {
  static constexpr planning::ApfVariant kVariant{
      .name = "sct", .law = planning::RepulsionLaw::kGoalScaled, .jammerTerms = false, .singularCases = true};
  return {kVariant.name, "singular-case-tolerant APF without jammer terms (the paper's baselines)",
          [](const config::PlanningConfig& c) -> std::unique_ptr<Planner> {
            return std::make_unique<planning::ApfPlanner>(kVariant, c);
          }};
}

}  // namespace swarmtrack::planning_variants
