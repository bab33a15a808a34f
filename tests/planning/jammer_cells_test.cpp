// Above 64 jammers the APF planners find the jammers near a UAV from a cell
// list (large swarms: M = N / 20). The flight must be bit for bit the one of
// the full scan: jammers beyond d0_jammer exert no force, so a flight among
// many far jammers equals the flight among the near ones alone (<= 64: the
// full scan), as long as no near jammer is missed and the sums keep index order.
#include "planning_helpers.hpp"

#include <gtest/gtest.h>

namespace swarmtrack {
namespace {

using testing::fly;
using testing::plannerConfig;
using testing::SceneSpec;

TEST(ApfJammerCells, ManyFarJammersFlyTheFlightOfTheNearOnes) {
  constexpr int kUavs = 12;
  constexpr int kNear = 40;
  constexpr int kFar = 400;
  SceneSpec near;
  near.start.resize(kUavs, 3);
  near.goals.resize(kUavs, 3);
  for (int i = 0; i < kUavs; ++i) {
    near.start.row(i) = Vec3(0.0, 20.0 * i, 0.0).transpose();
    near.goals.row(i) = Vec3(30.0, 20.0 * i + 1.0, 0.0).transpose();
  }
  Rng rng(11);
  Points nearJammers(kNear, 3);
  for (int k = 0; k < kNear; ++k) {  // along the UAVs' ways, within d0 of them
    const int lane = k % kUavs;
    nearJammers.row(k) =
        Vec3(rng.uniform(3.0, 27.0), 20.0 * lane + rng.uniform(-3.0, 3.0), rng.uniform(-2.0, 2.0)).transpose();
  }
  SceneSpec all = near;
  all.jammers.resize(kNear + kFar, 3);
  near.jammers = nearJammers;
  // The near jammers keep their relative order among the far ones.
  int placed = 0;
  for (int k = 0; k < kNear + kFar; ++k) {
    const bool putNear = placed < kNear && (k % 11 == 3 || kNear + kFar - k == kNear - placed);
    if (putNear) {
      all.jammers.row(k) = nearJammers.row(placed++);
    } else {
      all.jammers.row(k) = Vec3(rng.uniform(500.0, 900.0), rng.uniform(-400.0, 400.0), 0.0).transpose();
    }
  }
  ASSERT_EQ(placed, kNear);
  for (const char* name : {"jssct", "sct", "traditional"}) {
    const auto planner = makePlanner(plannerConfig(name));
    const auto a = fly(*planner, near, 80);
    const auto b = fly(*planner, all, 80);
    ASSERT_EQ(a.frames.size(), b.frames.size()) << name;
    int differing = 0;
    for (std::size_t s = 0; s < a.frames.size(); ++s) differing += a.frames[s] == b.frames[s] ? 0 : 1;
    EXPECT_EQ(differing, 0) << name;
    // The jammers did push: the flight differs from one without them.
    SceneSpec none = near;
    none.jammers = Points(0, 3);
    if (std::string(name) == "jssct") {
      EXPECT_FALSE(fly(*planner, none, 80).frames.back() == a.frames.back());
    }
  }
}

}  // namespace
}  // namespace swarmtrack
