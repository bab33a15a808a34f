// OMPL planners: collision-free paths against boxes (+ margin) and jammer
// spheres; reproducible for a seed whatever was planned before.
#include "planning_helpers.hpp"

#include "swarmtrack/planning/trajectory_metrics.hpp"

#include <gtest/gtest.h>

#ifdef SWARMTRACK_HAVE_OMPL

namespace swarmtrack {
namespace {

using testing::plannerConfig;
using testing::single;

double segmentPointDistance(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 ab = b - a;
  const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

struct Planned {
  std::vector<Vec3> path;
  planning::PlanStatus status = planning::PlanStatus::kNone;
};

Planned planOnce(const config::PlanningConfig& config, const testing::SceneSpec& scene, std::uint64_t seed) {
  const auto planner = makePlanner(config);
  auto state = planner->initialState(1);
  const Obstacles sceneObstacles(scene.obstacles);
  PlanningInput input{&scene.start, &scene.goals, &scene.jammers, &sceneObstacles, {}, 0.5, 0.5};
  Points next;
  Rng rng = Rng::stream(seed, 0, "planning");
  planner->step(input, *state, next, rng);
  const auto& sampling = testing::samplingState(*state);
  return {sampling.paths()[0], sampling.planStatus()[0]};
}

testing::SceneSpec wallScene() {
  testing::SceneSpec s;
  s.start = single(Vec3(0, 0, 10));
  s.goals = single(Vec3(40, 0, 10));
  s.obstacles = {Box{Vec3(15, -20, 0), Vec3(25, 20, 30)}, Box::point(Vec3(8, 1, 10))};
  s.jammers.resize(1, 3);
  s.jammers << 32, 0, 10;
  return s;
}

void expectCollisionFree(const Planned& planned, const testing::SceneSpec& scene, const config::RrtConfig& rrt,
                         const char* what) {
  ASSERT_EQ(planned.status, planning::PlanStatus::kExact) << what << ": exact solution expected";
  ASSERT_GE(planned.path.size(), 2u) << what;
  EXPECT_EQ(planned.path.front(), Vec3(scene.start.row(0).transpose())) << what;
  EXPECT_LE((planned.path.back() - scene.goals.row(0).transpose()).norm(), rrt.goal_tolerance + 1e-9) << what;
  double boxClearance = 1e9, jammerClearance = 1e9;
  for (std::size_t k = 1; k < planned.path.size(); ++k) {
    for (const Box& box : scene.obstacles) {
      boxClearance = std::min(boxClearance, segmentBoxDistance(planned.path[k - 1], planned.path[k], box));
    }
    for (Index m = 0; m < static_cast<Index>(scene.jammers.rows()); ++m) {
      jammerClearance = std::min(jammerClearance, segmentPointDistance(planned.path[k - 1], planned.path[k],
                                                                       scene.jammers.row(m).transpose()));
    }
  }
  // Edges are checked every `resolution` m, and distance is 1-Lipschitz.
  EXPECT_GE(boxClearance, rrt.margin - rrt.resolution) << what;
  if (scene.jammers.rows() > 0) {
    EXPECT_GE(jammerClearance, rrt.jammer_radius - rrt.resolution) << what;
  }
}

TEST(Rrt, PathsAreCollisionFreeAgainstBoxesAndJammerSpheres3D) {
  for (const char* name : {"rrt", "rrt_connect"}) {
    auto config = plannerConfig(name);
    config.rrt.margin = 1.0;
    config.rrt.jammer_radius = 3.0;
    const auto scene = wallScene();
    for (std::uint64_t seed : {1u, 2u, 3u}) expectCollisionFree(planOnce(config, scene, seed), scene, config.rrt, name);
  }
}

TEST(Rrt, TwoDimensionalPathsStayInThePlaneAndThroughTheGapClear) {
  testing::SceneSpec gap;
  gap.start = single(Vec3::Zero());
  gap.goals = single(Vec3(15, 15, 0));
  gap.obstacles = testing::gapObstacles();
  for (const char* name : {"rrt", "rrt_connect"}) {
    auto config = plannerConfig(name);
    config.rrt.dimensions = 2;
    config.rrt.margin = 0.25;
    const Planned planned = planOnce(config, gap, 5);
    expectCollisionFree(planned, gap, config.rrt, name);
    for (const Vec3& p : planned.path) EXPECT_EQ(p.z(), 0.0) << name;
  }
}

TEST(Rrt, SameSeedSamePathWhateverWasPlannedBefore) {
  for (const char* name : {"rrt", "rrt_connect"}) {
    const auto config = plannerConfig(name);
    const auto scene = wallScene();
    const Planned first = planOnce(config, scene, 11);
    (void)planOnce(config, scene, 12);  // consumes OMPL's process-wide RNG state
    (void)planOnce(plannerConfig(name), wallScene(), 13);
    const Planned again = planOnce(config, scene, 11);
    ASSERT_EQ(first.path.size(), again.path.size()) << name;
    for (std::size_t k = 0; k < first.path.size(); ++k) EXPECT_EQ(first.path[k], again.path[k]) << name;
    const Planned other = planOnce(config, scene, 12);
    EXPECT_NE(first.path, other.path) << name << ": the seed must matter";
  }
}

TEST(Rrt, AnInvalidStartFailsAndTheUavHolds) {
  testing::SceneSpec s;
  s.start = single(Vec3(5, 5, 5));
  s.goals = single(Vec3(30, 0, 5));
  s.obstacles = {Box{Vec3(0, 0, 0), Vec3(10, 10, 10)}};  // the start is inside
  const auto planner = makePlanner(plannerConfig("rrt"));
  auto state = planner->initialState(1);
  const Obstacles sObstacles(s.obstacles);
  PlanningInput input{&s.start, &s.goals, &s.jammers, &sObstacles, {}, 0.5, 0.5};
  Points next;
  Rng rng(1);
  EXPECT_EQ(testing::samplingState(*state).planStatus()[0], planning::PlanStatus::kNone);
  planner->step(input, *state, next, rng);
  EXPECT_EQ(testing::samplingState(*state).planStatus()[0], planning::PlanStatus::kFailed);
  EXPECT_TRUE(testing::samplingState(*state).paths()[0].empty());
  EXPECT_EQ(next.row(0), s.start.row(0));
}

TEST(Rrt, FliesThePathAtStepLength) {
  const auto config = plannerConfig("rrt_connect");
  const auto scene = wallScene();
  const auto f = testing::fly(*makePlanner(config), scene, 2000);
  EXPECT_TRUE(f.reached);
  for (std::size_t k = 1; k + 1 < f.frames.size(); ++k) {
    EXPECT_LE((f.frames[k].row(0) - f.frames[k - 1].row(0)).norm(), 0.5 + 1e-12);
  }
}

}  // namespace
}  // namespace swarmtrack

#endif
