// The target and jammer motion models (world/motion.hpp).
#include "swarmtrack/world/motion.hpp"
#include "swarmtrack/world/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

using namespace swarmtrack;

namespace {

constexpr double kDt = 0.1;

config::WorldConfig world(const std::string& motion) {
  config::WorldConfig w;
  w.target.motion = motion;
  return w;
}

double horizontalDistance(const Points& a, Eigen::Index i, const Points& b, Eigen::Index j) {
  return std::hypot(a(i, 0) - b(j, 0), a(i, 1) - b(j, 1));
}

}  // namespace

TEST(TargetMotion, RadialIsConstantVelocityFromTheRing) {
  WorldState s = makeInitialState(world("radial"), 3, 0);
  const Points start = s.targets;
  const Points velocity = s.targetVelocities;
  for (int k = 0; k < 50; ++k) s.advanceTargets(kDt);
  EXPECT_LT((s.targets - (start + velocity * 5.0)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((s.jammers - (s.targets + s.jammerOffsets)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(TargetMotion, CrossingPairsMeetAtTheStatedTimeAndAngle) {
  config::WorldConfig w = world("crossing");
  w.target.crossing.angle_deg = 60.0;
  w.target.crossing.time = 20.0;
  for (std::uint64_t seed : {1U, 2U, 3U}) {
    WorldState s = makeInitialState(w, seed, 0);
    ASSERT_EQ(s.targets.rows(), 5);
    const double startGap = (s.targets.row(0) - s.targets.row(1)).norm();
    EXPECT_GT(startGap, 10.0);
    for (int k = 0; k < 200; ++k) s.advanceTargets(kDt);  // t = 20 s
    for (int pair : {0, 2}) {
      EXPECT_LT((s.targets.row(pair) - s.targets.row(pair + 1)).norm(), 1e-9) << "seed " << seed;
      const Vec3 a = s.targetVelocities.row(pair).transpose();
      const Vec3 b = s.targetVelocities.row(pair + 1).transpose();
      EXPECT_NEAR(std::acos(a.dot(b) / (a.norm() * b.norm())) * 180.0 / std::numbers::pi, 60.0, 1e-6);
      EXPECT_NEAR(a.norm(), w.target.speed, 1e-12);
    }
    for (int k = 0; k < 50; ++k) s.advanceTargets(kDt);  // and part again
    EXPECT_GT((s.targets.row(0) - s.targets.row(1)).norm(), 1.0);
  }
}

TEST(TargetMotion, RandomWaypointReachesItsWaypointsAndPausesInTheBox) {
  config::WorldConfig w = world("random_waypoint");
  w.target.random_waypoint.box_min = Vec3(-40, -40, 30);
  w.target.random_waypoint.box_max = Vec3(40, 40, 30);
  w.target.random_waypoint.pause = 1.0;
  WorldState s = makeInitialState(w, 5, 0);
  std::vector<int> pauses(5, 0);
  std::vector<int> stillSteps(5, 0);
  for (int step = 0; step < 6000; ++step) {
    const Points before = s.targets;
    s.advanceTargets(kDt);
    for (int k = 0; k < 5; ++k) {
      const double moved = (s.targets.row(k) - before.row(k)).norm();
      EXPECT_LE(moved, w.target.random_waypoint.speed_max * kDt + 1e-9);
      stillSteps[k] = moved == 0.0 ? stillSteps[k] + 1 : 0;
      if (stillSteps[k] == 9) {  // a pause of 1 s: the waypoint was reached
        ++pauses[k];
        for (int axis = 0; axis < 2; ++axis) EXPECT_LE(std::abs(s.targets(k, axis)), 40.0 + 1e-9);
      }
    }
  }
  // From the ring (350 m) to the box, then legs of at most ~113 m at >= 2 m/s.
  for (int k = 0; k < 5; ++k) EXPECT_GE(pauses[k], 3) << "target " << k;
}

TEST(TargetMotion, RandomWaypointIsSeeded) {
  const config::WorldConfig w = world("random_waypoint");
  WorldState a = makeInitialState(w, 7, 0);
  WorldState b = makeInitialState(w, 7, 0);
  WorldState c = makeInitialState(w, 8, 0);
  WorldState copy = a;  // a copied world (the engine's prediction) moves the same
  for (int k = 0; k < 3000; ++k) {
    a.advanceTargets(kDt);
    b.advanceTargets(kDt);
    c.advanceTargets(kDt);
  }
  for (int k = 0; k < 3000; ++k) copy.advanceTargets(kDt);
  EXPECT_EQ(a.targets, b.targets);
  EXPECT_EQ(a.targets, copy.targets);
  EXPECT_GT((a.targets - c.targets).cwiseAbs().maxCoeff(), 1.0);
}

TEST(TargetMotion, EvasiveKeepsItsDistanceFromASlowerUav) {
  config::WorldConfig w = world("evasive");
  w.targets = 1;
  w.target.list = {config::TargetSpec{Vec3(0, 0, 30), Vec3(0, 3, 0)}};
  w.target.evade_radius = 30.0;
  WorldState s = makeInitialState(w, 1, 0);
  Points uav(1, 3);
  uav << -20.0, 0.0, 40.0;
  const MotionView view{&uav, nullptr};
  double closest = horizontalDistance(s.targets, 0, uav, 0);
  for (int step = 0; step < 600; ++step) {
    s.advanceTargets(kDt, view);
    // the UAV chases at 2.5 m/s (< 3 m/s): the target keeps its distance
    const Vec3 toTarget(s.targets(0, 0) - uav(0, 0), s.targets(0, 1) - uav(0, 1), 0.0);
    uav.row(0) += (toTarget.normalized() * 2.5 * kDt).transpose();
    closest = std::min(closest, horizontalDistance(s.targets, 0, uav, 0));
  }
  EXPECT_GE(closest, 20.0 - 1e-9);  // never closer than it started
  EXPECT_NEAR(s.targetVelocities.row(0).norm(), 3.0, 1e-12);
  // Far from every UAV it flies on as it was.
  WorldState calm = makeInitialState(w, 1, 0);
  Points far(1, 3);
  far << 500.0, 500.0, 40.0;
  calm.advanceTargets(kDt, MotionView{&far, nullptr});
  EXPECT_NEAR(calm.targets(0, 1), 0.3, 1e-12);
  EXPECT_NEAR(calm.targets(0, 0), 0.0, 1e-12);
}

TEST(TargetMotion, EvasiveIsCaughtByAFasterUav) {
  config::WorldConfig w = world("evasive");
  w.targets = 1;
  w.target.list = {config::TargetSpec{Vec3(0, 0, 30), Vec3(3, 0, 0)}};
  WorldState s = makeInitialState(w, 1, 0);
  Points uav(1, 3);
  uav << -20.0, 0.0, 30.0;
  for (int step = 0; step < 600; ++step) {
    s.advanceTargets(kDt, MotionView{&uav, nullptr});
    const Vec3 toTarget = (s.targets.row(0) - uav.row(0)).transpose();
    if (toTarget.norm() > 0.5) uav.row(0) += (toTarget.normalized() * 5.0 * kDt).transpose();
  }
  EXPECT_LT(horizontalDistance(s.targets, 0, uav, 0), 1.0);
}

TEST(TargetMotion, CircleKeepsItsRadiusAndSpeed) {
  config::WorldConfig w = world("circle");
  w.target.circle_radius = 40.0;
  WorldState s = makeInitialState(w, 2, 0);
  const Points start = s.targets;
  std::vector<Vec3> centre;
  for (int k = 0; k < 5; ++k) {
    const Vec3 v = s.targetVelocities.row(k).transpose().normalized();
    centre.push_back(start.row(k).transpose() + 40.0 * Vec3(-v.y(), v.x(), 0.0));
  }
  for (int step = 0; step < 1000; ++step) {
    s.advanceTargets(kDt);
    for (int k = 0; k < 5; ++k) EXPECT_NEAR((s.targets.row(k).transpose() - centre[k]).norm(), 40.0, 1e-9);
  }
  EXPECT_NEAR(s.targetVelocities.row(0).norm(), 3.0, 1e-3);
  // One lap takes 2 pi r / v.
  WorldState lap = makeInitialState(w, 2, 0);
  const int steps = static_cast<int>(std::lround(2.0 * std::numbers::pi * 40.0 / 3.0 / kDt));
  for (int step = 0; step < steps; ++step) lap.advanceTargets(kDt);
  EXPECT_LT((lap.targets - start).cwiseAbs().maxCoeff(), 0.2);
}

TEST(TargetMotion, FromFileInterpolatesBetweenTimedWaypoints) {
  const auto path = std::filesystem::temp_directory_path() / "swarmtrack-motion-waypoints.csv";
  {
    std::ofstream out(path);
    out << "target,time,x,y,z\n0,0,0,0,30\n0,10,30,0,30\n0,20,30,40,30\n1,5,100,100,30\n";
  }
  config::WorldConfig w = world("from_file");
  w.targets = 2;
  w.target.file = path.string();
  WorldState s = makeInitialState(w, 1, 0);
  EXPECT_EQ(s.targets.row(0), Eigen::RowVector3d(0, 0, 30));
  EXPECT_EQ(s.targets.row(1), Eigen::RowVector3d(100, 100, 30));
  for (int k = 0; k < 50; ++k) s.advanceTargets(kDt);  // t = 5
  EXPECT_LT((s.targets.row(0) - Eigen::RowVector3d(15, 0, 30)).norm(), 1e-9);
  EXPECT_LT((s.targetVelocities.row(0) - Eigen::RowVector3d(3, 0, 0)).norm(), 1e-9);
  for (int k = 0; k < 100; ++k) s.advanceTargets(kDt);  // t = 15
  EXPECT_LT((s.targets.row(0) - Eigen::RowVector3d(30, 20, 30)).norm(), 1e-9);
  for (int k = 0; k < 100; ++k) s.advanceTargets(kDt);  // t = 25: stays at the last
  EXPECT_LT((s.targets.row(0) - Eigen::RowVector3d(30, 40, 30)).norm(), 1e-9);
  EXPECT_EQ(s.targetVelocities.row(0).norm(), 0.0);
  EXPECT_EQ(s.targets.row(1), Eigen::RowVector3d(100, 100, 30));
  std::filesystem::remove(path);
}

TEST(TargetMotion, FromFileRejectsABadFileWithItsLine) {
  const auto path = std::filesystem::temp_directory_path() / "swarmtrack-motion-bad.csv";
  {
    std::ofstream out(path);
    out << "target,time,x,y,z\n0,0,0,0,30\n0,-1,1,1,30\n";
  }
  config::WorldConfig w = world("from_file");
  w.targets = 1;
  w.target.file = path.string();
  try {
    (void)makeInitialState(w, 1, 0);
    FAIL() << "expected a ConfigError";
  } catch (const config::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find(":3: "), std::string::npos) << error.what();
  }
  std::filesystem::remove(path);
}

TEST(JammerMotion, StaticStaysFollowTargetKeepsItsOffset) {
  config::WorldConfig w = world("radial");
  w.jammer.motion = "static";
  WorldState s = makeInitialState(w, 4, 0);
  const Points start = s.jammers;
  for (int k = 0; k < 100; ++k) s.advanceTargets(kDt);
  EXPECT_EQ(s.jammers, start);
  w.jammer.motion = "follow_target";
  WorldState f = makeInitialState(w, 4, 0);
  for (int k = 0; k < 100; ++k) f.advanceTargets(kDt);
  EXPECT_EQ(f.jammers, f.targets + f.jammerOffsets);
}

TEST(JammerMotion, PursueFliesAtItsSpeedTowardItsTargetsSubswarm) {
  config::WorldConfig w = world("radial");
  w.targets = 2;
  w.jammer.motion = "pursue";
  w.jammer.speed = 4.0;
  WorldState s = makeInitialState(w, 1, 0);
  // UAVs 0, 1 track target 1 (centroid (10, 0, 40)); UAV 2 tracks target 0 at (-50, 50, 40).
  Points uavs(3, 3);
  uavs << 0, -5, 40, 20, 5, 40, -50, 50, 40;
  const std::vector<int> targetOf{1, 1, 0};
  const Points before = s.jammers;
  s.advanceTargets(kDt, MotionView{&uavs, &targetOf});
  const Vec3 centroids[2] = {Vec3(-50, 50, 40), Vec3(10, 0, 40)};
  for (int k = 0; k < 2; ++k) {
    const Vec3 moved = (s.jammers.row(k) - before.row(k)).transpose();
    const Vec3 wanted = centroids[k] - before.row(k).transpose();
    EXPECT_NEAR(moved.norm(), 4.0 * kDt, 1e-12);
    EXPECT_NEAR(moved.normalized().dot(wanted.normalized()), 1.0, 1e-12);
  }
  // It stops on the centroid rather than overshoot, and waits when nobody tracks its target.
  for (int k = 0; k < 5000; ++k) s.advanceTargets(kDt, MotionView{&uavs, &targetOf});
  EXPECT_LT((s.jammers.row(1).transpose() - centroids[1]).norm(), 1e-9);
  const std::vector<int> nobody{1, 1, 1};
  const Points waiting = s.jammers;
  s.advanceTargets(kDt, MotionView{&uavs, &nobody});
  EXPECT_EQ(s.jammers.row(0), waiting.row(0));
}
