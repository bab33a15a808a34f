// hold: follow keeps a UAV with a moving target (stay leaves it behind), and
// escape_leave: clear takes a UAV round a wide building that a fixed-length
// tangent escape cannot get it past.
#include "planning_helpers.hpp"

#include <gtest/gtest.h>

namespace swarmtrack {
namespace {

using testing::plannerConfig;
using testing::single;

struct Chase {
  double worst = 0.0;  ///< largest distance to the target after the UAV first got within d_max
  double last = 0.0;   ///< distance at the end
};

/// Flies one UAV after a target moving at `velocity` (m/s) for `steps` steps.
Chase chase(config::HoldRule hold, const Vec3& velocity, int steps) {
  const auto planner = makePlanner(plannerConfig("jssct"));
  auto state = planner->initialState(1);
  Points uav = single(Vec3::Zero());
  Points target = single(Vec3(30, 0, 0));
  const Points velocities = single(velocity);
  const Points jammers(0, 3);
  const Obstacles none;
  PlanningInput input{&uav, &target, &jammers, &none, {}, 0.5, 10.0};
  input.hold = hold;
  input.goalVelocities = &velocities;
  input.stepDuration = 0.1;
  input.maxSpeed = 20.0;
  input.followRadius = 5.0;
  Rng rng(3);
  Points next;
  bool reached = false;
  Chase result;
  for (int k = 0; k < steps; ++k) {
    target.row(0) += velocity.transpose() * input.stepDuration;  // targets move first (SPEC §1)
    planner->step(input, *state, next, rng);
    uav = next;
    const double d = (uav - target).norm();
    reached = reached || d <= input.holdRadius;
    if (reached) result.worst = std::max(result.worst, d);
    result.last = d;
  }
  EXPECT_TRUE(reached);
  return result;
}

TEST(Hold, FollowKeepsTheUavWithinDmaxOfAMovingTarget) {
  const Vec3 away(3.0, 1.0, 0.0);  // v_tar = 3.2 m/s < v_max, below L / dt = 5 m/s
  const Chase follow = chase(config::HoldRule::kFollow, away, 3000);
  EXPECT_LE(follow.worst, 10.0);
  EXPECT_LE(follow.last, 5.0 + 1e-9);  // closed in to the follow radius and kept there
  // SPEC §4's stay: the held UAV is left behind and steps back in at the
  // d_max boundary, one target step from falling out (the test can fail).
  const Chase stay = chase(config::HoldRule::kStay, away, 3000);
  EXPECT_LE(stay.worst, 10.0);
  EXPECT_GT(stay.last, 9.5);
}

TEST(Hold, FollowClosesInToTheFollowRadiusAndIsCappedByTheStep) {
  PlanningInput input;
  const Points velocities = single(Vec3(1.0, 0.0, 0.0));  // 0.1 m per step
  input.hold = config::HoldRule::kFollow;
  input.goalVelocities = &velocities;
  input.followRadius = 5.0;
  const Vec3 x = Vec3::Zero();
  // 8 m from the goal: 0.1 m with the goal, then 0.4 m towards it (L = 0.5 in all).
  const Vec3 end = holdPosition(input, 0, x, Vec3(0, 8, 0));
  EXPECT_NEAR((end - Vec3(0.1, 0.4, 0.0)).norm(), 0.0, 1e-12);
  // Within the follow radius: with the goal only.
  EXPECT_NEAR((holdPosition(input, 0, x, Vec3(0, 3, 0)) - Vec3(0.1, 0, 0)).norm(), 0.0, 1e-12);
  // A goal faster than L per step: capped at L.
  const Points fast = single(Vec3(9.0, 0.0, 0.0));
  input.goalVelocities = &fast;
  EXPECT_NEAR((holdPosition(input, 0, x, Vec3(0, 8, 0)) - Vec3(0.5, 0, 0)).norm(), 0.0, 1e-12);
  input.hold = config::HoldRule::kStay;
  EXPECT_EQ(holdPosition(input, 0, x, Vec3(0, 8, 0)), x);
}

TEST(Escape, UntilClearGoesRoundAWideBuildingThatFixedStepsCannot) {
  // A 20 m wide, tall building square across the line to the goal: the
  // UAV stalls at its face (a balance of attraction and repulsion, Fig. 3a).
  testing::SceneSpec wall;
  wall.start = single(Vec3(0, 0, 0));
  wall.goals = single(Vec3(0, 30, 0));
  wall.obstacles = {Box{Vec3(-10, 10, -20), Vec3(10, 14, 20)}};
  auto config = plannerConfig("jssct");
  config.escape_leave = config::EscapeLeave::kSteps;
  EXPECT_FALSE(testing::fly(*makePlanner(config), wall, 1500).reached);
  config.escape_leave = config::EscapeLeave::kClear;
  const auto f = testing::fly(*makePlanner(config), wall, 1500);
  EXPECT_TRUE(f.reached);
  EXPECT_LT(f.steps, 300);
}

}  // namespace
}  // namespace swarmtrack
