// Collision counting on constructed cases (SPEC §1).
#include "swarmtrack/world/collisions.hpp"
#include "swarmtrack/core/rng.hpp"

#include "sanitizers.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <vector>

namespace swarmtrack {
namespace {

TEST(Collisions, CountsEachKindOnAConstructedCase) {
  Points uavs(6, 3);
  uavs << 0.0, 0.0, 10.0,  // 0: 0.4 m from UAV 1 -> one UAV pair
      0.4, 0.0, 10.0,      // 1
      20.0, 0.0, 10.0,     // 2: exactly 0.5 m from UAV 3 -> not "closer than"
      20.5, 0.0, 10.0,     // 3
      50.0, 50.0, 5.0,     // 4: inside the box
      80.0, 0.0, 30.0;     // 5: 0.3 m from a jammer
  const std::vector<Box> boxes{Box{Vec3(45, 45, 0), Vec3(55, 55, 60)}};
  Points jammers(2, 3);
  jammers << 80.3, 0.0, 30.0, -100.0, -100.0, 0.0;
  CellList scratch;
  std::vector<int> perUav;
  const CollisionCounts counts = countCollisions(uavs, boxes, jammers, 0.5, scratch, &perUav);
  EXPECT_EQ(counts.uavUav, 1);
  EXPECT_EQ(counts.uavObstacle, 1);
  EXPECT_EQ(counts.uavJammer, 1);
  EXPECT_EQ(counts.total(), 3);
  EXPECT_EQ(perUav, (std::vector<int>{1, 1, 0, 0, 1, 1}));
}

TEST(Collisions, BoxSurfaceAndPointObstacle) {
  Points uavs(3, 3);
  uavs << 45.0, 50.0, 5.0,  // on the face: distance 0, counts
      44.99, 40.0, 5.0,     // just outside
      7.0, 7.0, 0.0;        // exactly at a point obstacle
  const std::vector<Box> boxes{Box{Vec3(45, 45, 0), Vec3(55, 55, 60)}, Box::point(Vec3(7, 7, 0))};
  CellList scratch;
  const CollisionCounts counts = countCollisions(uavs, boxes, Points(0, 3), 0.5, scratch);
  EXPECT_EQ(counts.uavObstacle, 2);
  EXPECT_EQ(counts.uavUav, 0);
}

TEST(Collisions, ThreeUavsInContactMakeThreePairs) {
  Points uavs(3, 3);
  uavs << 0.0, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0, 0.1, 0.0;
  CellList scratch;
  std::vector<int> perUav;
  EXPECT_EQ(countCollisions(uavs, {}, Points(0, 3), 0.5, scratch, &perUav).uavUav, 3);
  EXPECT_EQ(perUav, (std::vector<int>{2, 2, 2}));
}

TEST(Collisions, UavPairsEqualBruteForceOnARandomSwarm) {
  // 400 UAVs take the all-pairs scan, 1500 the cell list; both must count
  // every pair (and each UAV's share) as a naive double loop does.
  for (const int n : {400, 1500}) {
    Rng rng(21);
    const double side = 12.0 * std::cbrt(n / 400.0);  // the same density
    Points uavs(n, 3);
    for (int i = 0; i < n; ++i) {
      for (int a = 0; a < 3; ++a) uavs(i, a) = rng.uniform(0.0, side);
    }
    int expected = 0;
    std::vector<int> expectedPerUav(static_cast<std::size_t>(n), 0);
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        if ((uavs.row(i) - uavs.row(j)).norm() < 0.5) {
          ++expected;
          ++expectedPerUav[static_cast<std::size_t>(i)];
          ++expectedPerUav[static_cast<std::size_t>(j)];
        }
      }
    }
    ASSERT_GT(expected, 10);
    CellList scratch;
    std::vector<int> perUav;
    EXPECT_EQ(countCollisions(uavs, {}, Points(0, 3), 0.5, scratch, &perUav).uavUav, expected) << "n " << n;
    EXPECT_EQ(perUav, expectedPerUav) << "n " << n;
  }
}

// From 4096 UAVs the counts without per-UAV shares run on the OpenMP
// threads: 1 and 2 threads, with and without perUav, give the brute-force
// counts, with many jammers (queried against the UAVs' cells) and a box.
TEST(Collisions, CellCountsEqualBruteForceOnOneAndTwoThreads) {
  SKIP_UNDER_SANITIZERS("6000 UAVs against brute force");
  const int n = 6000;
  Rng rng(22);
  const double side = 12.0 * std::cbrt(n / 400.0);
  Points uavs(n, 3);
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) uavs(i, a) = rng.uniform(0.0, side);
  }
  Points jammers(100, 3);
  for (int m = 0; m < 100; ++m) {
    for (int a = 0; a < 3; ++a) jammers(m, a) = uavs(m * 7, a) + rng.uniform(-0.4, 0.4);
  }
  const Obstacles boxes(std::vector<Box>{Box{Vec3(2, 2, 2), Vec3(10, 10, 10)}});
  const double r2 = 0.25;
  CollisionCounts expected;
  std::vector<int> expectedPerUav(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    for (int j = i + 1; j < n; ++j) {
      if ((uavs.row(i) - uavs.row(j)).squaredNorm() < r2) {
        ++expected.uavUav, ++expectedPerUav[ui], ++expectedPerUav[static_cast<std::size_t>(j)];
      }
    }
    for (int m = 0; m < 100; ++m) {
      if ((uavs.row(i) - jammers.row(m)).squaredNorm() < r2) ++expected.uavJammer, ++expectedPerUav[ui];
    }
    if (boxes[0].contains(uavs.row(i).transpose())) ++expected.uavObstacle, ++expectedPerUav[ui];
  }
  ASSERT_GT(expected.uavUav, 100);
  ASSERT_GT(expected.uavJammer, 10);
  ASSERT_GT(expected.uavObstacle, 10);
  const int before = omp_get_max_threads();
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    CellList scratch;
    EXPECT_EQ(countCollisions(uavs, boxes, jammers, 0.5, scratch), expected) << "threads " << threads;
    std::vector<int> perUav;
    EXPECT_EQ(countCollisions(uavs, boxes, jammers, 0.5, scratch, &perUav), expected) << "threads " << threads;
    EXPECT_EQ(perUav, expectedPerUav) << "threads " << threads;
  }
  omp_set_num_threads(before);
}

}  // namespace
}  // namespace swarmtrack
