// `sct`: the singular-case-tolerant APF of the paper's baselines ([06]):
// JSSCT-APF (eqs. 7-16) without the jammer terms. Gain adaptation is the
// engine's: it passes k_rep(0) for the baselines.
#include "apf_planner.hpp"
#include "variants.hpp"

namespace swarmtrack::planning {

std::unique_ptr<Planner> makeSctPlanner(const config::PlanningConfig& config) {
  return std::make_unique<ApfPlanner>(
      ApfVariant{.name = "sct", .law = RepulsionLaw::kGoalScaled, .jammerTerms = false, .singularCases = true}, config);
}

}  // namespace swarmtrack::planning
