// Each obstacle kind's nearest point, (signed) distance, inside test and
// segment test against oracles: a brute-force sampling of the surface, and
// for a rotated concave L-shaped prism also its two boxes (the L is their
// union). Points inside, outside and near the edges and corners.
#include "swarmtrack/world/obstacle.hpp"

#include "swarmtrack/core/rng.hpp"

#include "sanitizers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

namespace swarmtrack {
namespace {

constexpr double kH = 0.2;  // surface sampling step, m

/// The L: box A [0,20]x[0,6] and box B [0,6]x[0,16] (z in [2, 12]),
/// rotated by 30 degrees and moved by (5, -3).
struct RotatedL {
  double angle = std::numbers::pi / 6.0;
  Vec2 shift{5.0, -3.0};
  Box a{Vec3(0, 0, 2), Vec3(20, 6, 12)};
  Box b{Vec3(0, 0, 2), Vec3(6, 16, 12)};

  [[nodiscard]] Vec2 toWorld(const Vec2& local) const {
    const double c = std::cos(angle), s = std::sin(angle);
    return Vec2(c * local.x() - s * local.y(), s * local.x() + c * local.y()) + shift;
  }
  [[nodiscard]] Vec3 toLocal(const Vec3& p) const {
    const double c = std::cos(angle), s = std::sin(angle);
    const Vec2 q = p.head<2>() - shift;
    return Vec3(c * q.x() + s * q.y(), -s * q.x() + c * q.y(), p.z());
  }
  [[nodiscard]] Obstacle prism(bool clockwise) const {
    std::vector<Vec2> corners;
    for (const Vec2& v : {Vec2(0, 0), Vec2(20, 0), Vec2(20, 6), Vec2(6, 6), Vec2(6, 16), Vec2(0, 16)})
      corners.push_back(toWorld(v));
    if (clockwise) std::reverse(corners.begin(), corners.end());
    corners.push_back(corners.front());  // a closed ring, as GeoJSON writes it
    return Obstacle::prism(corners, 2.0, 12.0);
  }
  [[nodiscard]] bool contains(const Vec3& p) const { return a.contains(toLocal(p)) || b.contains(toLocal(p)); }
  [[nodiscard]] double outsideDistance(const Vec3& p) const {
    const Vec3 q = toLocal(p);
    return std::min(a.distance(q), b.distance(q));
  }
};

/// Points on the surface of the solid `inside` describes, footprint boundary
/// `boundary` (closed polyline), from base to top, every kH.
std::vector<Vec3> sampleSurface(const std::vector<Vec2>& boundary, const Box& bounds,
                                const std::function<bool(const Vec2&)>& insideFootprint) {
  std::vector<Vec3> samples;
  const double base = bounds.min.z(), top = bounds.max.z();
  const int levels = static_cast<int>(std::ceil((top - base) / kH));
  for (std::size_t k = 0; k + 1 < boundary.size(); ++k) {
    const Vec2 e = boundary[k + 1] - boundary[k];
    const int pieces = std::max(1, static_cast<int>(std::ceil(e.norm() / kH)));
    for (int i = 0; i < pieces; ++i) {
      const Vec2 q = boundary[k] + (static_cast<double>(i) / pieces) * e;
      for (int z = 0; z <= levels; ++z) samples.emplace_back(q.x(), q.y(), base + (top - base) * z / levels);
    }
  }
  for (double x = bounds.min.x(); x <= bounds.max.x(); x += kH) {
    for (double y = bounds.min.y(); y <= bounds.max.y(); y += kH) {
      if (!insideFootprint(Vec2(x, y))) continue;
      samples.emplace_back(x, y, base);
      samples.emplace_back(x, y, top);
    }
  }
  return samples;
}

double bruteDistance(const std::vector<Vec3>& surface, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& s : surface) best = std::min(best, (s - p).squaredNorm());
  return std::sqrt(best);
}

/// Random points: anywhere around the bounds, and within 1 m of each corner
/// of the footprint at the base, the top and mid-height.
std::vector<Vec3> probePoints(const Obstacle& o, const std::vector<Vec2>& corners, Rng& rng) {
  std::vector<Vec3> points;
  const Box& b = o.bounds();
  for (int k = 0; k < 120; ++k) {
    points.emplace_back(rng.uniform(b.min.x() - 5, b.max.x() + 5), rng.uniform(b.min.y() - 5, b.max.y() + 5),
                        rng.uniform(b.min.z() - 4, b.max.z() + 4));
  }
  for (const Vec2& c : corners) {
    for (const double z : {o.base(), o.top(), 0.5 * (o.base() + o.top())}) {
      for (int k = 0; k < 4; ++k) {
        points.emplace_back(c.x() + rng.uniform(-1, 1), c.y() + rng.uniform(-1, 1), z + rng.uniform(-1, 1));
      }
    }
  }
  return points;
}

/// Exact distance against the sampled surface: the samples lie on the
/// surface, so the exact distance is at most theirs and within kH of it.
void expectMatchesSurface(const Obstacle& o, const std::vector<Vec3>& surface, const Vec3& p, const char* what) {
  const double brute = bruteDistance(surface, p);
  const double sd = o.signedDistance(p);
  EXPECT_LE(std::abs(sd), brute + 1e-4) << what << " at " << p.transpose();  // 1e-4: a sampled ring is a polygon
  EXPECT_GE(std::abs(sd), brute - kH) << what << " at " << p.transpose();
  EXPECT_EQ(sd < 0.0, o.contains(p) && sd != 0.0) << what;
  const Vec3 n = o.nearestPoint(p);
  EXPECT_LE(o.distance(n), 1e-9) << what << ": the nearest point lies on the solid (to rounding)";
  EXPECT_NEAR((p - n).norm(), o.distance(p), 1e-9) << what;
  const Vec3 s = o.nearestSurfacePoint(p);
  EXPECT_NEAR((p - s).norm(), std::abs(sd), 1e-9) << what;
  EXPECT_LE(bruteDistance(surface, s), kH) << what << ": the nearest surface point lies on the surface";
}

TEST(Obstacle, ConcavePrismMatchesTheSampledSurfaceAndItsTwoBoxes) {
  const RotatedL l;
  for (const bool clockwise : {false, true}) {
    const Obstacle o = l.prism(clockwise);
    ASSERT_EQ(o.kind(), ObstacleKind::kPrism);
    ASSERT_EQ(o.footprint().size(), 6u) << "the closing corner is dropped";
    const auto surface = sampleSurface(
        [&] {
          auto ring = o.footprint();
          ring.push_back(ring.front());
          return ring;
        }(),
        o.bounds(), [&](const Vec2& q) { return l.contains(Vec3(q.x(), q.y(), 7.0)); });
    Rng rng(clockwise ? 2u : 1u);
    int inside = 0, outside = 0;
    for (const Vec3& p : probePoints(o, o.footprint(), rng)) {
      EXPECT_EQ(o.contains(p), l.contains(p)) << p.transpose();
      if (l.contains(p)) {
        ++inside;
        EXPECT_EQ(o.distance(p), 0.0);
      } else {
        ++outside;
        EXPECT_NEAR(o.distance(p), l.outsideDistance(p), 1e-9) << p.transpose();
      }
      expectMatchesSurface(o, surface, p, clockwise ? "L clockwise" : "L counter-clockwise");
    }
    EXPECT_GT(inside, 20);
    EXPECT_GT(outside, 60);
  }
}

TEST(Obstacle, CylinderMatchesTheSampledSurface) {
  const Obstacle o = Obstacle::cylinder(Vec2(-10, 8), 4.0, 0.0, 15.0);
  std::vector<Vec2> ring;
  for (int k = 0; k <= 800; ++k) {
    const double t = 2.0 * std::numbers::pi * k / 800;
    ring.emplace_back(-10 + 4 * std::cos(t), 8 + 4 * std::sin(t));
  }
  const auto surface = sampleSurface(ring, o.bounds(), [](const Vec2& q) { return (q - Vec2(-10, 8)).norm() <= 4.0; });
  Rng rng(3);
  std::vector<Vec2> marks{Vec2(-6, 8), Vec2(-10, 12), Vec2(-14, 8), Vec2(-10, 4), Vec2(-10, 8)};
  for (const Vec3& p : probePoints(o, marks, rng)) {
    const double radial = (p.head<2>() - Vec2(-10, 8)).norm();
    const bool in = radial <= 4.0 && p.z() >= 0.0 && p.z() <= 15.0;
    EXPECT_EQ(o.contains(p), in);
    const double dr = std::max(0.0, radial - 4.0);
    const double dz = std::max({0.0, -p.z(), p.z() - 15.0});
    EXPECT_NEAR(o.distance(p), std::hypot(dr, dz), 1e-9);
    expectMatchesSurface(o, surface, p, "cylinder");
  }
}

TEST(Obstacle, BoxKindIsBoxArithmeticExactly) {
  const Box box{Vec3(-3, 1, 0), Vec3(4, 9, 20)};
  const Obstacle o = Obstacle::box(box);
  const std::vector<Vec2> ring{Vec2(-3, 1), Vec2(4, 1), Vec2(4, 9), Vec2(-3, 9), Vec2(-3, 1)};
  const auto surface =
      sampleSurface(ring, box, [&](const Vec2& q) { return q.x() >= -3 && q.x() <= 4 && q.y() >= 1 && q.y() <= 9; });
  Rng rng(4);
  for (const Vec3& p : probePoints(o, {ring.begin(), ring.end() - 1}, rng)) {
    EXPECT_EQ(o.nearestPoint(p), box.nearestPoint(p));  // bit for bit
    EXPECT_EQ(o.squaredDistance(p), box.squaredDistance(p));
    EXPECT_EQ(o.contains(p), box.contains(p));
    expectMatchesSurface(o, surface, p, "box");
  }
}

TEST(Obstacle, SegmentTestAgreesWithDenseSampling) {
  const RotatedL l;
  const std::vector<Obstacle> shapes{l.prism(false), Obstacle::cylinder(Vec2(-10, 8), 4.0, 0.0, 15.0),
                                     Obstacle::box(Box{Vec3(-3, 1, 0), Vec3(4, 9, 20)})};
  Rng rng(5);
  int hits = 0, misses = 0;
  // Each trial samples its segment 1001 times: a fifth of them without optimisation.
  const int trials = swarmtrack::testing::kSanitized ? 60 : 300;
  for (const Obstacle& o : shapes) {
    const Box& b = o.bounds();
    for (int trial = 0; trial < trials; ++trial) {
      const auto point = [&] {
        return Vec3(rng.uniform(b.min.x() - 6, b.max.x() + 6), rng.uniform(b.min.y() - 6, b.max.y() + 6),
                    rng.uniform(b.min.z() - 3, b.max.z() + 3));
      };
      const Vec3 a = point();
      const Vec3 c = a + rng.uniform(0.5, 8.0) * (point() - a).normalized();
      bool sampled = false;
      double closest = std::numeric_limits<double>::infinity();
      constexpr int kSamples = 1000;
      for (int k = 0; k <= kSamples; ++k) {
        const Vec3 p = a + (static_cast<double>(k) / kSamples) * (c - a);
        sampled = sampled || o.contains(p);
        closest = std::min(closest, o.distance(p));
      }
      const bool exact = o.intersectsSegment(a, c);
      if (sampled) {
        EXPECT_TRUE(exact) << "a sample inside, no intersection reported";
      }
      if (exact) {
        EXPECT_LE(closest, (c - a).norm() / kSamples + 1e-9) << "reported, but no sample near";
      }
      (exact ? hits : misses) += 1;
    }
  }
  EXPECT_GT(hits, trials / 3);  // of 3 * trials segments
  EXPECT_GT(misses, trials / 3);
}

TEST(Obstacle, InsidePointsLeaveThroughTheNearestSurface) {
  const Obstacle l = RotatedL{}.prism(false);
  Rng rng(6);
  int tested = 0;
  for (int trial = 0; trial < 500; ++trial) {
    // One draw per statement: the order of a call's arguments is the
    // compiler's (GCC takes them right to left, clang left to right).
    const double z = rng.uniform(2, 12);
    const double y = rng.uniform(-5, 30);
    const double x = rng.uniform(-20, 30);
    const Vec3 p(x, y, z);
    if (!l.contains(p)) continue;
    const Proximity near = l.proximity(p, Vec3::UnitX());
    EXPECT_EQ(near.distance, 0.0);
    EXPECT_NEAR(near.away.norm(), 1.0, 1e-12);
    const double depth = -l.signedDistance(p);
    // Moving out along `away` by the depth plus a little leaves the solid.
    EXPECT_FALSE(l.contains(p + (depth + 1e-6) * near.away)) << p.transpose();
    ++tested;
  }
  EXPECT_GT(tested, 50);
}

TEST(Obstacles, GridQueriesFindEveryNearObstacleInIndexOrder) {
  Rng rng(7);
  std::vector<Obstacle> items;
  for (int k = 0; k < 400; ++k) {
    const Vec2 c(rng.uniform(-500, 500), rng.uniform(-500, 500));
    if (k % 3 == 0) {
      items.push_back(Obstacle::cylinder(c, rng.uniform(1, 8), 0.0, rng.uniform(5, 40)));
    } else if (k % 3 == 1) {
      items.push_back(
          Obstacle::prism({c, c + Vec2(rng.uniform(2, 30), 0), c + Vec2(0, rng.uniform(2, 30))}, 0.0, 20.0));
    } else {
      const Vec3 lo(c.x(), c.y(), 0.0);
      items.push_back(Obstacle::box(Box{lo, lo + Vec3(rng.uniform(0, 40), rng.uniform(0, 40), 30)}));
    }
  }
  const Obstacles set(items);
  EXPECT_FALSE(set.boxesOnly());
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 p(rng.uniform(-600, 600), rng.uniform(-600, 600), rng.uniform(-5, 45));
    const double radius = rng.uniform(0.0, 25.0);
    std::vector<const Obstacle*> seen;
    set.forEachNear(p, radius, [&](const Obstacle& o) { seen.push_back(&o); });
    for (std::size_t k = 1; k < seen.size(); ++k) ASSERT_LT(seen[k - 1], seen[k]) << "increasing index order";
    for (const Obstacle& o : set) {
      if (o.distance(p) <= radius) {
        EXPECT_NE(std::find(seen.begin(), seen.end(), &o), seen.end()) << "an obstacle within the radius is missed";
      }
    }
    EXPECT_LT(seen.size(), 200u) << "the grid keeps a query local";
  }
}

}  // namespace
}  // namespace swarmtrack
