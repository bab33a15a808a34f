// `rrt`: RRT (S. M. LaValle, "Rapidly-exploring random trees: a new tool for
// path planning", TR 98-11, 1998) through OMPL's geometric::RRT, the paper's
// sampling baseline in Fig. 13 ([47]). Static scenes; see sampling_planner.hpp.
#include "sampling_planner.hpp"

#include "swarmtrack/core/config/archive.hpp"

#include <string_view>

#ifdef SWARMTRACK_HAVE_OMPL
#include "ompl_backend.hpp"

#include <ompl/geometric/planners/rrt/RRT.h>

namespace swarmtrack::planning {
namespace {

class SeededRrt final : public ompl::geometric::RRT {
 public:
  SeededRrt(const ompl::base::SpaceInformationPtr& si, std::uint32_t seed) : RRT(si) { rng_.setLocalSeed(seed); }
};

SamplingResult searchRrt(const SamplingProblem& problem) {
  const config::RrtConfig& rrt = *problem.rrt;
  return solveWithOmpl(problem, [&rrt](const ompl::base::SpaceInformationPtr& si, std::uint32_t seed) {
    auto planner = std::make_shared<SeededRrt>(si, seed);
    planner->setGoalBias(rrt.goal_bias);
    if (rrt.range > 0.0) planner->setRange(rrt.range);
    return ompl::base::PlannerPtr(planner);
  });
}

}  // namespace
}  // namespace swarmtrack::planning
#endif

namespace swarmtrack::planning_variants {

PlannerRegistry::Entry rrtEntry() {
  static constexpr std::string_view kName = "rrt";
  return {kName, "OMPL RRT, planned once per UAV in a static scene, flown at step L",
          [](const config::PlanningConfig& c) -> std::unique_ptr<Planner> {
#ifdef SWARMTRACK_HAVE_OMPL
            return std::make_unique<planning::SamplingPlanner>(kName, c, &planning::searchRrt);
#else
            (void)c;
            throw config::ConfigError("planning.planner: rrt needs OMPL, and this build has none");
#endif
          }};
}

}  // namespace swarmtrack::planning_variants
