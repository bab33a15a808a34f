// The planner registry. A new planner is one file (defining its
// `<name>Entry()`) and one line in SWARMTRACK_PLANNERS.
#include "swarmtrack/planning/planner.hpp"

namespace swarmtrack {

#define SWARMTRACK_PLANNERS(X) X(traditional) X(sct) X(jssct) X(rrt) X(rrtConnect)

namespace planning_variants {
#define SWARMTRACK_DECLARE(variant) PlannerRegistry::Entry variant##Entry();
SWARMTRACK_PLANNERS(SWARMTRACK_DECLARE)
#undef SWARMTRACK_DECLARE
}  // namespace planning_variants

const PlannerRegistry& plannerRegistry() {
#define SWARMTRACK_ENTRY(variant) planning_variants::variant##Entry(),
  static const PlannerRegistry registry{SWARMTRACK_PLANNERS(SWARMTRACK_ENTRY)};
#undef SWARMTRACK_ENTRY
  return registry;
}

std::span<const std::string_view> plannerNames() { return plannerRegistry().names(); }

std::unique_ptr<Planner> makePlanner(const config::PlanningConfig& config) {
  return plannerRegistry().make(config.planner, config);
}

}  // namespace swarmtrack
