// `rrt_connect`: RRT-Connect (J. J. Kuffner, S. M. LaValle, "RRT-Connect: an efficient
// approach to single-query path planning", ICRA 2000) through OMPL's
// geometric::RRTConnect (bidirectional, no goal bias). Static scenes; see sampling_planner.hpp.
#include "sampling_planner.hpp"

#include "swarmtrack/core/config/archive.hpp"

#include <string_view>

#ifdef SWARMTRACK_HAVE_OMPL
#include "ompl_backend.hpp"

#include <ompl/geometric/planners/rrt/RRTConnect.h>

namespace swarmtrack::planning {
namespace {

class SeededRrtConnect final : public ompl::geometric::RRTConnect {
 public:
  SeededRrtConnect(const ompl::base::SpaceInformationPtr& si, std::uint32_t seed) : RRTConnect(si) {
    rng_.setLocalSeed(seed);
  }
};

SamplingResult searchRrtConnect(const SamplingProblem& problem) {
  const config::RrtConfig& rrt = *problem.rrt;
  return solveWithOmpl(problem, [&rrt](const ompl::base::SpaceInformationPtr& si, std::uint32_t seed) {
    auto planner = std::make_shared<SeededRrtConnect>(si, seed);
    if (rrt.range > 0.0) planner->setRange(rrt.range);
    return ompl::base::PlannerPtr(planner);
  });
}

}  // namespace
}  // namespace swarmtrack::planning
#endif

namespace swarmtrack::planning_variants {

PlannerRegistry::Entry rrtConnectEntry() {
  static constexpr std::string_view kName = "rrt_connect";
  return {kName, "OMPL RRTConnect, planned once per UAV in a static scene, flown at step L",
          [](const config::PlanningConfig& c) -> std::unique_ptr<Planner> {
#ifdef SWARMTRACK_HAVE_OMPL
            return std::make_unique<planning::SamplingPlanner>(kName, c, &planning::searchRrtConnect);
#else
            (void)c;
            throw config::ConfigError("planning.planner: rrt_connect needs OMPL, and this build has none");
#endif
          }};
}

}  // namespace swarmtrack::planning_variants
