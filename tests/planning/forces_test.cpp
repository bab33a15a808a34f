// Every force is the negative gradient of its potential (central differences),
// for attraction and for UAV, obstacle and jammer repulsion, in both laws.
#include "swarmtrack/planning/forces.hpp"
#include "swarmtrack/core/rng.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

namespace swarmtrack::planning {
namespace {

enum class Kind { Attraction, Uav, Obstacle, Jammer };

Vec3 randomVec(Rng& rng, double half) {
  return Vec3(rng.uniform(-half, half), rng.uniform(-half, half), rng.uniform(-half, half));
}

struct Scene {
  std::vector<Vec3> neighbours;
  std::vector<Box> obstacles;
  std::vector<Vec3> jammers;
};

Vec3 forceOf(Kind kind, const Field& f) {
  switch (kind) {
    case Kind::Attraction:
      return f.attraction;
    case Kind::Uav:
      return f.uav;
    case Kind::Obstacle:
      return f.obstacle;
    case Kind::Jammer:
      return f.jammer;
  }
  return Vec3::Zero();
}

double potentialOf(Kind kind, const Potential& p) {
  switch (kind) {
    case Kind::Attraction:
      return p.attraction;
    case Kind::Uav:
      return p.uav;
    case Kind::Obstacle:
      return p.obstacle;
    case Kind::Jammer:
      return p.jammer;
  }
  return 0.0;
}

/// Compares the force with -grad of the potential at x; returns the relative error.
double gradientError(const FieldParams& params, Kind kind, const Vec3& x, const Vec3& goal, const Scene& scene) {
  const Field field = evaluateField(params, x, goal, scene.neighbours, scene.obstacles, scene.jammers);
  const Vec3 force = forceOf(kind, field);
  Vec3 numeric;
  const double h = 1e-6;
  for (int a = 0; a < 3; ++a) {
    Vec3 plus = x, minus = x;
    plus[a] += h;
    minus[a] -= h;
    const double up =
        potentialOf(kind, evaluatePotential(params, plus, goal, scene.neighbours, scene.obstacles, scene.jammers));
    const double down =
        potentialOf(kind, evaluatePotential(params, minus, goal, scene.neighbours, scene.obstacles, scene.jammers));
    numeric[a] = -(up - down) / (2 * h);
  }
  return (force - numeric).norm() / std::max(1.0, numeric.norm());
}

/// A random source at a distance in [0.3, 4.8] m from x (inside d0 = 5, away from the clamp).
Vec3 pointNear(Rng& rng, const Vec3& x) {
  const Vec3 direction = randomVec(rng, 1.0).normalized();
  return x + rng.uniform(0.3, 4.8) * direction;
}

Box boxNear(Rng& rng, const Vec3& x) {
  // A box with a random size whose nearest point is 0.3-4.8 m from x: build it
  // around a corner/edge/face point and push it away from x.
  const Vec3 size(rng.uniform(0.0, 6.0), rng.uniform(0.0, 6.0), rng.uniform(0.0, 6.0));
  const Vec3 near = pointNear(rng, x);
  Vec3 min = near, max = near;
  for (int a = 0; a < 3; ++a) {
    if (near[a] >= x[a])
      max[a] = near[a] + size[a];
    else
      min[a] = near[a] - size[a];
  }
  return Box{min, max};
}

void checkKind(Kind kind, RepulsionLaw law, double q, const std::string& what) {
  Rng rng(static_cast<std::uint64_t>(100 + static_cast<int>(kind) * 10 + static_cast<int>(law)));
  FieldParams params;
  params.law = law;
  params.q = q;
  params.kRep = 7.0;  // distinct gains, so a swapped gain is caught
  params.kObs = 11.0;
  params.kJam = 13.0;
  int tested = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 x = randomVec(rng, 20.0);
    const Vec3 goal = x + rng.uniform(1.0, 30.0) * randomVec(rng, 1.0).normalized();
    Scene scene;
    const int sources = 1 + static_cast<int>(rng.uniformIndex(3));
    for (int s = 0; s < sources; ++s) {
      if (kind == Kind::Uav) scene.neighbours.push_back(pointNear(rng, x));
      if (kind == Kind::Obstacle) scene.obstacles.push_back(boxNear(rng, x));
      if (kind == Kind::Jammer) scene.jammers.push_back(pointNear(rng, x));
    }
    if (kind == Kind::Obstacle) scene.obstacles.push_back(Box::point(pointNear(rng, x)));
    const Field field = evaluateField(params, x, goal, scene.neighbours, scene.obstacles, scene.jammers);
    ASSERT_GT(forceOf(kind, field).norm(), 0.0) << what << ": the source must act";
    EXPECT_LT(gradientError(params, kind, x, goal, scene), 1e-5) << what << " trial " << trial;
    ++tested;
  }
  EXPECT_EQ(tested, 200);
}

TEST(Forces, AttractionIsMinusGradient) { checkKind(Kind::Attraction, RepulsionLaw::kGoalScaled, 1.0, "attraction"); }
TEST(Forces, UavRepulsionIsMinusGradient) {
  checkKind(Kind::Uav, RepulsionLaw::kGoalScaled, 1.0, "uav goal-scaled q=1");
  checkKind(Kind::Uav, RepulsionLaw::kGoalScaled, 2.0, "uav goal-scaled q=2");
  checkKind(Kind::Uav, RepulsionLaw::kKhatib, 1.0, "uav khatib");
}
TEST(Forces, ObstacleRepulsionIsMinusGradient) {
  checkKind(Kind::Obstacle, RepulsionLaw::kGoalScaled, 1.0, "obstacle goal-scaled q=1");
  checkKind(Kind::Obstacle, RepulsionLaw::kGoalScaled, 2.0, "obstacle goal-scaled q=2");
  checkKind(Kind::Obstacle, RepulsionLaw::kKhatib, 1.0, "obstacle khatib");
}
TEST(Forces, JammerRepulsionIsMinusGradient) {
  checkKind(Kind::Jammer, RepulsionLaw::kGoalScaled, 1.0, "jammer goal-scaled q=1");
  checkKind(Kind::Jammer, RepulsionLaw::kGoalScaled, 2.0, "jammer goal-scaled q=2");
  checkKind(Kind::Jammer, RepulsionLaw::kKhatib, 1.0, "jammer khatib");
}

TEST(Forces, MatchesThePaperTermsOnAConstructedCase) {
  // UAV at the origin, goal 10 m along +x, one UAV neighbour 2 m along +y.
  FieldParams params;  // k_att 5, k_rep 10, d0 5, q 1
  const Vec3 x = Vec3::Zero();
  const Vec3 goal(10, 0, 0);
  const std::vector<Vec3> neighbour{Vec3(0, 2, 0)};
  const Field f = evaluateField(params, x, goal, neighbour, {}, {});
  EXPECT_TRUE(f.attraction.isApprox(Vec3(50, 0, 0)));        // k_att rho n_im
  const double s = 1.0 / 2.0 - 1.0 / 5.0;                    // B^{1/2}
  const Vec3 rep1 = 10.0 * s * 10.0 / 4.0 * Vec3(0, -1, 0);  // eq. (11): away from the neighbour
  const Vec3 rep2 = 0.5 * 10.0 * s * s * Vec3(1, 0, 0);      // eq. (12): along n_im
  EXPECT_TRUE(f.uav.isApprox(rep1 + rep2)) << f.uav.transpose();
  EXPECT_DOUBLE_EQ(f.sumBUav, s * s);
  // Khatib: k (1/d - 1/d0) / d^2, no goal factor.
  params.law = RepulsionLaw::kKhatib;
  const Field k = evaluateField(params, x, goal, neighbour, {}, {});
  EXPECT_TRUE(k.uav.isApprox(10.0 * s / 4.0 * Vec3(0, -1, 0)));
}

TEST(Forces, CutoffAndJammerSwitch) {
  FieldParams params;
  const std::vector<Vec3> far{Vec3(5.01, 0, 0)};
  const Field f = evaluateField(params, Vec3::Zero(), Vec3(0, 10, 0), far, {Box::point(Vec3(0, -5.01, 0))}, far);
  EXPECT_EQ(f.uav, Vec3::Zero());
  EXPECT_EQ(f.obstacle, Vec3::Zero());
  EXPECT_EQ(f.jammer, Vec3::Zero());
  params.jammerTerms = false;
  const std::vector<Vec3> near{Vec3(1, 0, 0)};
  EXPECT_EQ(evaluateField(params, Vec3::Zero(), Vec3(0, 10, 0), {}, {}, near).jammer, Vec3::Zero());
}

TEST(Forces, InsideABoxPushesOutThroughTheNearestFace) {
  const Box box{Vec3(0, 0, 0), Vec3(10, 4, 20)};
  const BoxProximity p = boxProximity(box, Vec3(5, 3.5, 10), Vec3::UnitX());
  EXPECT_EQ(p.distance, 0.0);
  EXPECT_EQ(p.away, Vec3(0, 1, 0));
  FieldParams params;
  const Field f = evaluateField(params, Vec3(5, 3.5, 10), Vec3(5, 30, 10), {}, {box}, {});
  EXPECT_GT(f.obstacle.y(), 0.0);
  EXPECT_TRUE(f.obstacle.allFinite());
  // A point obstacle at the UAV itself: pushed back against n_im.
  const Field g = evaluateField(params, Vec3(1, 1, 0), Vec3(1, 11, 0), {}, {Box::point(Vec3(1, 1, 0))}, {});
  EXPECT_LT(g.obstacle.y(), 0.0);
  EXPECT_TRUE(g.obstacle.allFinite());
}

TEST(Forces, DeterministicPerpendicularIsUnitAndPerpendicular) {
  Rng rng(5);
  for (int k = 0; k < 100; ++k) {
    const Vec3 v = randomVec(rng, 1.0).normalized();
    const Vec3 p = deterministicPerpendicular(v);
    EXPECT_NEAR(p.norm(), 1.0, 1e-12);
    EXPECT_NEAR(p.dot(v), 0.0, 1e-12);
  }
  EXPECT_NEAR(deterministicPerpendicular(Vec3::UnitZ()).dot(Vec3::UnitZ()), 0.0, 1e-15);
  // Horizontal input: the horizontal left.
  EXPECT_TRUE(deterministicPerpendicular(Vec3::UnitX()).isApprox(Vec3::UnitY()));
}

}  // namespace
}  // namespace swarmtrack::planning
