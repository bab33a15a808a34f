#ifdef SWARMTRACK_HAVE_OMPL
#include "ompl_backend.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <memory>
#include <mutex>

namespace swarmtrack::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

/// Uniform sampling from our own stream, so a search depends only on its seed
/// (OMPL's RNG instances draw their seeds from a process-wide sequence).
class SeededSampler final : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed) : ob::StateSampler(space), random_(seed) {}

  void sampleUniform(ob::State* state) override {
    const auto& bounds = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t k = 0; k < bounds.low.size(); ++k) values[k] = random_.uniform(bounds.low[k], bounds.high[k]);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto& bounds = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto* center = near->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t k = 0; k < bounds.low.size(); ++k) {
      values[k] =
          std::clamp(random_.uniform(center[k] - distance, center[k] + distance), bounds.low[k], bounds.high[k]);
    }
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    const auto& bounds = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto* center = mean->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t k = 0; k < bounds.low.size(); ++k) {
      values[k] = std::clamp(center[k] + stdDev * random_.normal(), bounds.low[k], bounds.high[k]);
    }
  }

 private:
  Rng random_;
};

void configureOmplOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Before any OMPL RNG exists: fixes the process-wide seed sequence. Every
    // RNG a search uses is also seeded locally (sampler, planner), which is
    // what makes a search reproducible whatever ran before it.
    ompl::RNG::setSeed(20230401U);
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // status is reported through planStatus
  });
}

}  // namespace

SamplingResult solveWithOmpl(const SamplingProblem& problem, const OmplPlannerFactory& factory) {
  configureOmplOnce();
  const config::RrtConfig& rrt = *problem.rrt;
  const int dims = rrt.dimensions;
  const double altitude = problem.start.z();
  const Obstacles obstacles = *problem.obstacles;
  const Points jammers = *problem.jammers;

  // Sampling box: everything in the scene, padded.
  Vec3 low = problem.start.cwiseMin(problem.goal);
  Vec3 high = problem.start.cwiseMax(problem.goal);
  for (const Obstacle& o : obstacles) {
    low = low.cwiseMin(o.bounds().min);
    high = high.cwiseMax(o.bounds().max);
  }
  for (Index m = 0; m < static_cast<Index>(jammers.rows()); ++m) {
    low = low.cwiseMin(jammers.row(m).transpose());
    high = high.cwiseMax(jammers.row(m).transpose());
  }
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(dims));
  ob::RealVectorBounds bounds(static_cast<unsigned>(dims));
  for (int k = 0; k < dims; ++k) {
    bounds.setLow(static_cast<unsigned>(k), low[k] - rrt.padding);
    bounds.setHigh(static_cast<unsigned>(k), high[k] + rrt.padding);
  }
  space->setBounds(bounds);
  const std::uint64_t samplerSeed = problem.seed;
  space->setStateSamplerAllocator(
      [samplerSeed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, samplerSeed); });

  const auto toPoint = [dims, altitude](const ob::State* state) {
    const auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    return dims == 3 ? Vec3(v[0], v[1], v[2]) : Vec3(v[0], v[1], altitude);
  };
  auto si = std::make_shared<ob::SpaceInformation>(space);
  const double margin = rrt.margin;
  const double jammerRadius = rrt.jammer_radius;
  si->setStateValidityChecker([obstacles, jammers, toPoint, margin, jammerRadius](const ob::State* state) {
    return pointIsFree(toPoint(state), obstacles, jammers, margin, jammerRadius);
  });
  si->setStateValidityCheckingResolution(std::min(1.0, rrt.resolution / space->getMaximumExtent()));
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  for (int k = 0; k < dims; ++k) {
    start[static_cast<unsigned>(k)] = problem.start[k];
    goal[static_cast<unsigned>(k)] = problem.goal[k];
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal, rrt.goal_tolerance);

  const auto plannerSeed = static_cast<std::uint32_t>(problem.seed >> 32) ^ static_cast<std::uint32_t>(problem.seed);
  ob::PlannerPtr planner = factory(si, plannerSeed);
  planner->setProblemDefinition(pdef);
  planner->setup();
  // The iteration cap is the reproducible stop; the time limit only guards
  // against a runaway search (a search it stops is not reproducible).
  auto iterations = std::make_shared<long>(0);
  const long cap = rrt.max_iterations;
  const ob::PlannerTerminationCondition byIterations([iterations, cap] { return ++*iterations > cap; });
  const ob::PlannerStatus status = planner->solve(
      ob::plannerOrTerminationCondition(byIterations, ob::timedPlannerTerminationCondition(rrt.time_limit)));

  SamplingResult result;
  if (status != ob::PlannerStatus::EXACT_SOLUTION && status != ob::PlannerStatus::APPROXIMATE_SOLUTION) {
    result.status = PlanStatus::kFailed;
    return result;
  }
  result.status = status == ob::PlannerStatus::EXACT_SOLUTION ? PlanStatus::kExact : PlanStatus::kApproximate;
  const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  result.path.reserve(path->getStateCount());
  for (std::size_t k = 0; k < path->getStateCount(); ++k)
    result.path.push_back(toPoint(path->getState(static_cast<unsigned>(k))));
  if (dims == 2 && !result.path.empty()) result.path.front() = problem.start;
  return result;
}

}  // namespace swarmtrack::planning
#endif
