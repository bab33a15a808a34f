// `rrt`: RRT (S. M. LaValle, "Rapidly-exploring random trees: a new tool for
// path planning", TR 98-11, 1998) through OMPL's geometric::RRT, the paper's
// sampling baseline in Fig. 13 ([47]). Static scenes; see sampling_planner.hpp.
#include "sampling_planner.hpp"
#include "variants.hpp"

#include <stdexcept>

#ifdef SWARMTRACK_HAVE_OMPL
#include "ompl_backend.hpp"

#include <ompl/geometric/planners/rrt/RRT.h>
#endif

namespace swarmtrack::planning {

#ifdef SWARMTRACK_HAVE_OMPL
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
#endif

std::unique_ptr<Planner> makeRrtPlanner(const config::PlanningConfig& config) {
#ifdef SWARMTRACK_HAVE_OMPL
  return std::make_unique<SamplingPlanner>("rrt", config, &searchRrt);
#else
  (void)config;
  throw std::invalid_argument("planning.planner: rrt needs OMPL, and this build has none");
#endif
}

}  // namespace swarmtrack::planning
