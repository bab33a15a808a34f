// Trajectory metrics on constructed paths.
#include "swarmtrack/planning/trajectory_metrics.hpp"
#include "swarmtrack/core/rng.hpp"

#include <gtest/gtest.h>

namespace swarmtrack {
namespace {

Points at(double x, double y) {
  Points p(1, 3);
  p << x, y, 0;
  return p;
}

TEST(TrajectoryMetrics, LengthTurnsReachAndSteps) {
  // Right, up, back left (a reversal of 180 after a 90), then to the goal.
  const std::vector<Points> frames{at(0, 0), at(1, 0), at(1, 1), at(0, 1), at(0, 1), at(0, 3)};
  const Points goal = at(0, 3);
  TrajectoryRecorder recorder(1, 0.5, {Box::point(Vec3(2, 0.5, 0))});
  recorder.start(frames[0], goal);
  std::vector<int> collisions{1};
  for (std::size_t k = 1; k < frames.size(); ++k) recorder.record(frames[k - 1], frames[k], goal, &collisions);
  const TrajectoryMetrics& m = recorder.metrics()[0];
  EXPECT_TRUE(m.reached);
  EXPECT_EQ(m.steps, 5);
  EXPECT_DOUBLE_EQ(m.pathLength, 5.0);
  EXPECT_NEAR(m.turnSum, 90 + 90 + 90, 1e-9);  // the hold is skipped: left -> up is 90
  EXPECT_NEAR(m.turnMax, 90, 1e-9);
  EXPECT_EQ(m.sharpTurns, 3);
  EXPECT_EQ(m.collisions, 5);
  EXPECT_NEAR(m.minClearance, 1.0, 1e-9);  // segment (1,0)-(1,1) passes 1 m from (2, 0.5)
  EXPECT_EQ(m.obstacleCrossings, 0);
}

TEST(TrajectoryMetrics, NotReachedCountsAllStepsAndCrossingsAreFound) {
  TrajectoryRecorder recorder(1, 0.5, {Box::point(Vec3(1, 1, 0)), Box{Vec3(5, -1, -1), Vec3(6, 1, 1)}});
  const Points goal = at(20, 0);
  recorder.start(at(0, 0), goal);
  recorder.record(at(0, 0), at(2, 2), goal);  // through the point obstacle
  recorder.record(at(2, 2), at(2, 0), goal);
  recorder.record(at(2, 0), at(7, 0), goal);  // through the box
  const TrajectoryMetrics& m = recorder.metrics()[0];
  EXPECT_FALSE(m.reached);
  EXPECT_EQ(m.steps, 3);
  EXPECT_EQ(m.obstacleCrossings, 2);
  EXPECT_NEAR(m.minClearance, 0.0, 1e-9);
}

TEST(TrajectoryMetrics, SegmentBoxDistanceMatchesDenseSampling) {
  Rng rng(8);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 lo(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
    const Box box{lo, lo + Vec3(rng.uniform(0, 3), rng.uniform(0, 3), rng.uniform(0, 3))};
    const Vec3 a(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10));
    const Vec3 b(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10));
    double sampled = 1e9;
    for (int k = 0; k <= 20000; ++k) sampled = std::min(sampled, box.distance(a + (k / 20000.0) * (b - a)));
    const double exact = segmentBoxDistance(a, b, box);
    EXPECT_LE(exact, sampled + 1e-9);
    EXPECT_GE(exact, sampled - (b - a).norm() / 20000.0 - 1e-9);
  }
}

}  // namespace
}  // namespace swarmtrack
