#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/world/box.hpp"
#include "swarmtrack/world/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace swarmtrack;

TEST(Box, DistanceInsideEdgeCornerOutside) {
  const Box box{Vec3(0, 0, 0), Vec3(2, 4, 6)};
  EXPECT_DOUBLE_EQ(box.distance(Vec3(1, 1, 1)), 0.0);  // inside
  EXPECT_TRUE(box.contains(Vec3(1, 1, 1)));
  EXPECT_DOUBLE_EQ(box.distance(Vec3(2, 2, 3)), 0.0);  // on a face
  EXPECT_TRUE(box.contains(Vec3(2, 2, 3)));
  EXPECT_FALSE(box.containsStrictly(Vec3(2, 2, 3)));
  EXPECT_DOUBLE_EQ(box.distance(Vec3(5, 2, 3)), 3.0);     // outside a face
  EXPECT_DOUBLE_EQ(box.distance(Vec3(5, 8, 3)), 5.0);     // outside an edge: (3, 4, 0)
  EXPECT_DOUBLE_EQ(box.distance(Vec3(-1, -2, -2)), 3.0);  // outside a corner: (1, 2, 2)
  EXPECT_DOUBLE_EQ(box.squaredDistance(Vec3(-1, -2, -2)), 9.0);
  EXPECT_FALSE(box.contains(Vec3(-1, -2, -2)));
  EXPECT_TRUE((box.nearestPoint(Vec3(5, 8, 3)) - Vec3(2, 4, 3)).norm() < 1e-15);
}

TEST(Box, ZeroSizeBoxIsAPoint) {
  const Box point = Box::point(Vec3(1, 2, 3));
  EXPECT_DOUBLE_EQ(point.distance(Vec3(1, 2, 3)), 0.0);
  EXPECT_TRUE(point.contains(Vec3(1, 2, 3)));
  EXPECT_FALSE(point.containsStrictly(Vec3(1, 2, 3)));
  EXPECT_DOUBLE_EQ(point.distance(Vec3(4, 6, 3)), 5.0);
  EXPECT_FALSE(point.contains(Vec3(1, 2, 3.001)));
}

namespace {
Scenario paperScenario() {
  return Scenario(config::loadScenario(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/paper.yaml"));
}
}  // namespace

TEST(World, InitialStateIsSeededAndReproducible) {
  const Scenario scenario = paperScenario();
  const WorldState a = makeInitialState(scenario, 7, 0);
  const WorldState b = makeInitialState(scenario, 7, 0);
  const WorldState c = makeInitialState(scenario, 8, 0);
  const WorldState d = makeInitialState(scenario, 7, 1);
  EXPECT_EQ(a.uavs, b.uavs);
  EXPECT_EQ(a.targetVelocities, b.targetVelocities);
  EXPECT_NE(a.uavs, c.uavs);
  EXPECT_NE(a.uavs, d.uavs);
  EXPECT_EQ(a.uavs.rows(), 100);
  EXPECT_EQ(a.targets.rows(), 5);
  EXPECT_EQ(a.jammers.rows(), 5);
}

TEST(World, TargetsOnRingWithSpeedAndJammerLeftOfHeading) {
  const Scenario scenario = paperScenario();
  const WorldState s = makeInitialState(scenario, 3, 0);
  for (int m = 0; m < 5; ++m) {
    const Vec3 target = s.targets.row(m).transpose();
    const double angle = 2.0 * M_PI * m / 5;
    EXPECT_NEAR(target.x(), 350.0 * std::cos(angle), 1e-9);
    EXPECT_NEAR(target.y(), 350.0 * std::sin(angle), 1e-9);
    EXPECT_DOUBLE_EQ(target.z(), 30.0);
    const Vec3 velocity = s.targetVelocities.row(m).transpose();
    EXPECT_NEAR(velocity.norm(), 3.0, 1e-12);
    const Vec3 offset = (s.jammers.row(m) - s.targets.row(m)).transpose();
    EXPECT_NEAR(offset.z(), 3.0, 1e-12);
    EXPECT_NEAR(std::hypot(offset.x(), offset.y()), 6.0, 1e-12);
    // Left of the heading: the cross product heading x offset points up.
    EXPECT_GT(velocity.x() * offset.y() - velocity.y() * offset.x(), 0.0);
    EXPECT_NEAR(velocity.x() * offset.x() + velocity.y() * offset.y(), 0.0, 1e-9);
  }
}

TEST(World, TargetsAndJammersMoveTogether) {
  const Scenario scenario = paperScenario();
  WorldState s = makeInitialState(scenario, 3, 0);
  const Points start = s.targets;
  const Points offsets = s.jammers - s.targets;
  Points predictedTargets;
  Points predictedJammers;
  s.predictTargets(10, 0.1, predictedTargets, predictedJammers);
  for (int k = 0; k < 10; ++k) s.advanceTargets(0.1);
  EXPECT_EQ(s.step, 10);
  EXPECT_LT((s.targets - (start + s.targetVelocities * 1.0)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((s.jammers - s.targets - offsets).cwiseAbs().maxCoeff(), 1e-9);
  // A prediction is bitwise what the execution sees (the engine relies on it).
  EXPECT_TRUE(predictedTargets == s.targets);
  EXPECT_TRUE(predictedJammers == s.jammers);
}

TEST(World, ClusteredDeploymentHasGroupsOfTheConfiguredSpread) {
  config::WorldConfig world;
  world.uavs = 2000;
  world.deployment.groups = 4;
  world.deployment.sigma = 2.0;
  Rng rng(17);
  const Points uavs = deployUavs(world, rng);
  // Groups are consecutive blocks of 500; their spread per axis is sigma.
  for (int g = 0; g < 4; ++g) {
    const auto block = uavs.middleRows(g * 500, 500);
    const Eigen::RowVector3d mean = block.colwise().mean();
    const double variance = (block.rowwise() - mean).squaredNorm() / (3.0 * 499.0);
    EXPECT_NEAR(std::sqrt(variance), 2.0, 0.1);
    EXPECT_NEAR(mean.z(), 40.0, 0.5);
    EXPECT_LE(std::abs(mean.x()), 121.1 / 2 + 0.5);
  }
}

TEST(World, UniformDeploymentStaysInBox) {
  config::WorldConfig world;
  world.deployment.kind = config::DeploymentKind::kUniform;
  Rng rng(5);
  const Points uavs = deployUavs(world, rng);
  for (Eigen::Index i = 0; i < uavs.rows(); ++i) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(uavs(i, a), world.deployment.box_min[a]);
      EXPECT_LE(uavs(i, a), world.deployment.box_max[a]);
    }
  }
}
