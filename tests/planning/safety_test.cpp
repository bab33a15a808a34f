// The safety layer (planning.safety: project): moves into a face, an edge and
// a corner of a box end outside it with the largest progress the box allows;
// jammers and other UAVs are kept r_collide away; a random swarm among
// buildings never ends a step unsafe.
#include "swarmtrack/planning/safety.hpp"
#include "swarmtrack/core/rng.hpp"
#include "swarmtrack/planning/trajectory_metrics.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

using namespace swarmtrack;
using namespace swarmtrack::planning;

namespace {

constexpr double kClearance = 0.01;
const Box kBlock{Vec3(0, 0, 0), Vec3(10, 10, 10)};

/// Distance from p to the outside of the box inflated by the clearance: how
/// far the nearest free point is (0 when p is already free).
double depthInInflated(const Vec3& p, const Box& box) {
  double depth = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    depth = std::min({depth, p[a] - (box.min[a] - kClearance), (box.max[a] + kClearance) - p[a]});
  }
  return std::max(depth, 0.0);
}

Vec3 slide(const Vec3& from, const Vec3& to) { return slideAlongBoxes(from, to, {kBlock}, kClearance); }

Points rows(std::initializer_list<Vec3> points) {
  Points m(static_cast<Index>(points.size()), 3);
  Index i = 0;
  for (const Vec3& p : points) m.row(i++) = p.transpose();
  return m;
}

}  // namespace

TEST(Safety, MoveIntoAFaceSlidesAlongIt) {
  const Vec3 from(-0.3, 5.0, 5.0);
  const Vec3 to(0.2, 5.3, 5.1);  // 0.2 m into the face x = 0
  const Vec3 end = slide(from, to);
  EXPECT_DOUBLE_EQ(end.x(), -kClearance);  // stopped at the clearance
  EXPECT_DOUBLE_EQ(end.y(), 5.3);          // all of the motion along the face kept
  EXPECT_DOUBLE_EQ(end.z(), 5.1);
  EXPECT_NEAR((end - to).norm(), depthInInflated(to, kBlock), 1e-12);  // the nearest free point
}

TEST(Safety, HeadOnMoveIsShortenedToTheClearance) {
  const Vec3 end = slide(Vec3(-0.3, 5, 5), Vec3(0.2, 5, 5));
  EXPECT_TRUE(end.isApprox(Vec3(-kClearance, 5, 5), 1e-15));
}

TEST(Safety, MovesIntoAnEdgeAndACornerEndAtTheNearestFreePoint) {
  // Into the vertical edge x = y = 0, and into the corner (0, 0, 0): the
  // nearest free points are on a face plane, as far along as the box allows.
  for (const auto& [from, to] :
       {std::pair{Vec3(-0.3, -0.3, 5.0), Vec3(0.2, 0.15, 5.2)}, std::pair{Vec3(-0.3, -0.3, -0.3), Vec3(0.2, 0.1, 0.15)},
        std::pair{Vec3(-0.2, -0.3, -0.25), Vec3(0.15, 0.2, 0.2)}}) {
    const Vec3 end = slide(from, to);
    EXPECT_GE(kBlock.distance(end), kClearance - 1e-12) << end.transpose();
    EXPECT_LE((end - from).norm(), (to - from).norm() + 1e-12);
    EXPECT_NEAR((end - to).norm(), depthInInflated(to, kBlock), 1e-12) << end.transpose();
    EXPECT_GT(segmentBoxDistance(from, end, kBlock), 0.0);
  }
}

TEST(Safety, InsideCornerOfTwoBoxesStopsTheMove) {
  const std::vector<Box> boxes{kBlock, Box{Vec3(-10, 10, 0), Vec3(0, 20, 10)}};  // an L: the corner at (0, 10)
  const Vec3 from(-0.3, 9.7, 5.0);
  const Vec3 end = slideAlongBoxes(from, Vec3(0.2, 10.2, 5.0), boxes, kClearance);
  EXPECT_TRUE(end.isApprox(Vec3(-kClearance, 10.0 - kClearance, 5.0), 1e-12)) << end.transpose();
}

TEST(Safety, MoveThatMissesEveryBoxIsUnchanged) {
  const Vec3 to(-0.5, 5.4, 5.0);
  EXPECT_EQ(slide(Vec3(-0.6, 5.0, 5.0), to), to);
}

TEST(Safety, KeepsJammersAndOtherUavsOutsideTheCollisionRadius) {
  const SafetySettings settings{0.5, kClearance, 0.5};
  const Points current = rows({Vec3(-0.55, 0, 0), Vec3(0.55, 0, 0), Vec3(0, 3, 0)});
  Points next = rows({Vec3(-0.05, 0, 0), Vec3(0.05, 0, 0), Vec3(0, 3.4, 0)});  // 0 and 1 meet; 2 flies at the jammer
  const Points jammers = rows({Vec3(0, 3.7, 0)});
  SafetyScratch scratch;
  const SafetyReport report = applySafety(current, next, {}, jammers, settings, scratch);
  EXPECT_EQ(report.unresolved, 0);
  EXPECT_EQ(report.changed, 2);  // UAV 0 keeps its move; 1 and 2 are changed
  EXPECT_EQ(next.row(0), rows({Vec3(-0.05, 0, 0)}));
  EXPECT_GE((next.row(0) - next.row(1)).norm(), 0.5);
  EXPECT_GE((next.row(2) - jammers.row(0)).norm(), 0.5);
  for (Index i = 0; i < 3; ++i) EXPECT_LE((next.row(i) - current.row(i)).norm(), 0.5 + 1e-12);
}

TEST(Safety, ThreadedEndsAreTheInOrderEnds) {
  // A crowded swarm with many moves changed: the speculative ends (computed
  // in parallel, recomputed in order where a lower neighbour was moved) on
  // 1 and 2 threads, against the plain in-order pass, bit for bit.
  constexpr Index kUavs = 6000;
  Rng rng(31);
  Points current(kUavs, 3);
  Points proposed(kUavs, 3);
  for (Index i = 0; i < kUavs; ++i) {
    current.row(i) << 40.0 * rng.uniform01(), 40.0 * rng.uniform01(), 4.0 * rng.uniform01();
    const Vec3 step(rng.uniform01() - 0.5, rng.uniform01() - 0.5, rng.uniform01() - 0.5);
    proposed.row(i) = current.row(i) + 0.5 * step.normalized().transpose();
  }
  const Points jammers = rows({Vec3(20, 20, 2)});
  auto run = [&](int threadedFrom, int threads, SafetyReport& report) {
    SafetySettings settings{0.5, kClearance, 0.5};
    settings.threadedFrom = threadedFrom;
    omp_set_num_threads(threads);
    Points next = proposed;
    SafetyScratch scratch;
    report = applySafety(current, next, {}, jammers, settings, scratch);
    omp_set_num_threads(omp_get_num_procs());
    return next;
  };
  SafetyReport inOrder, one, two;
  const Points reference = run(std::numeric_limits<int>::max(), 1, inOrder);
  EXPECT_GT(inOrder.changed, 100);  // many recomputations
  for (const auto& [ends, report] : {std::pair{run(0, 1, one), &one}, std::pair{run(0, 2, two), &two}}) {
    EXPECT_EQ(report->changed, inOrder.changed);
    EXPECT_EQ(report->unresolved, inOrder.unresolved);
    EXPECT_EQ(std::memcmp(ends.data(), reference.data(), sizeof(double) * 3 * kUavs), 0);
  }
}

TEST(Safety, UavThatAJammerMovedIntoBacksOut) {
  const SafetySettings settings{0.5, kClearance, 0.5};
  const Points current = rows({Vec3(0, 0, 0)});
  Points next = current;  // holding
  const Points jammers = rows({Vec3(0.3, 0, 0)});
  SafetyScratch scratch;
  EXPECT_EQ(applySafety(current, next, {}, jammers, settings, scratch).unresolved, 0);
  EXPECT_GE((next.row(0) - jammers.row(0)).norm(), 0.5);
}

TEST(Safety, RandomSwarmAmongBuildingsNeverEndsAStepUnsafe) {
  const std::vector<Box> boxes{Box{Vec3(0, 0, 0), Vec3(8, 8, 20)}, Box{Vec3(12, 0, 0), Vec3(14, 20, 20)},
                               Box{Vec3(0, 12, 0), Vec3(8, 14, 20)}};
  const SafetySettings settings{0.5, kClearance, 0.5};
  Rng rng(11);
  const auto safeStart = [&](const Points& placed, Index count, const Vec3& p) {
    for (const Box& box : boxes) {
      if (box.distance(p) < kClearance) return false;
    }
    for (Index j = 0; j < count; ++j) {
      if ((placed.row(j).transpose() - p).norm() < 0.5 + kClearance) return false;
    }
    return true;
  };
  const Index n = 300;
  Points current(n, 3);
  for (Index i = 0; i < n;) {
    const Vec3 p(rng.uniform(-2.0, 16.0), rng.uniform(-2.0, 16.0), rng.uniform(8.0, 12.0));
    if (safeStart(current, i, p)) current.row(i++) = p.transpose();
  }
  Points jammers(4, 3);
  for (Index m = 0; m < 4; ++m) jammers.row(m) = current.row(m * 50) + Vec3(0.9, 0, 0).transpose();
  SafetyScratch scratch;
  int changed = 0;
  for (int step = 0; step < 60; ++step) {
    Points next(n, 3);
    for (Index i = 0; i < n; ++i) {
      const Vec3 u = Vec3(rng.normal(), rng.normal(), 0.2 * rng.normal()).normalized();
      next.row(i) = current.row(i) + 0.5 * u.transpose();
    }
    const SafetyReport report = applySafety(current, next, boxes, jammers, settings, scratch);
    changed += report.changed;
    for (Index i = 0; i < n; ++i) {
      const Vec3 a = current.row(i).transpose();
      const Vec3 b = next.row(i).transpose();
      ASSERT_LE((b - a).norm(), 0.5 + 1e-9);
      for (const Box& box : boxes) ASSERT_GT(segmentBoxDistance(a, b, box), 0.0) << "UAV " << i << " step " << step;
      for (Index m = 0; m < jammers.rows(); ++m) ASSERT_GE((b - jammers.row(m).transpose()).norm(), 0.5);
      for (Index j = 0; j < i; ++j) ASSERT_GE((b - next.row(j).transpose()).norm(), 0.5) << i << " " << j;
    }
    ASSERT_EQ(report.unresolved, 0);
    current = next;
  }
  EXPECT_GT(changed, 100);  // the layer was exercised
}
