// Near a prism (a rotated, concave L footprint) and a cylinder, the obstacle
// force of eqs. (10)-(12) is the negative gradient of its potential (central
// differences), for both repulsion laws.
#include "swarmtrack/planning/forces.hpp"

#include "swarmtrack/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace swarmtrack::planning {
namespace {

Obstacles lShape() {
  std::vector<Vec2> corners;
  const double c = std::cos(0.4), s = std::sin(0.4);
  for (const Vec2& v : {Vec2(0, 0), Vec2(20, 0), Vec2(20, 6), Vec2(6, 6), Vec2(6, 16), Vec2(0, 16)})
    corners.emplace_back(c * v.x() - s * v.y(), s * v.x() + c * v.y());
  return Obstacles(std::vector<Obstacle>{Obstacle::prism(corners, 0.0, 25.0)});
}

Obstacles silo() { return Obstacles(std::vector<Obstacle>{Obstacle::cylinder(Vec2(3, -2), 5.0, 0.0, 30.0)}); }

void checkShape(const Obstacles& shape, RepulsionLaw law, double q, const std::string& what) {
  FieldParams params;
  params.law = law;
  params.q = q;
  params.kObs = 11.0;
  Rng rng(static_cast<std::uint64_t>(11 + static_cast<int>(law) * 7 + static_cast<int>(q)));
  const Box& b = shape[0].bounds();
  int tested = 0;
  for (int trial = 0; trial < 4000 && tested < 200; ++trial) {
    const Vec3 x(rng.uniform(b.min.x() - 5, b.max.x() + 5), rng.uniform(b.min.y() - 5, b.max.y() + 5),
                 rng.uniform(b.min.z() - 5, b.max.z() + 5));
    const double d = shape[0].distance(x);
    if (d < 0.3 || d > 4.8) continue;  // inside d0 = 5, away from the clamp
    const Vec3 goal = x + rng.uniform(1.0, 30.0) * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Field field = evaluateField(params, x, goal, {}, shape, {});
    ASSERT_GT(field.obstacle.norm(), 0.0) << what;
    Vec3 numeric;
    const double h = 1e-6;
    for (int a = 0; a < 3; ++a) {
      Vec3 plus = x, minus = x;
      plus[a] += h;
      minus[a] -= h;
      numeric[a] = -(evaluatePotential(params, plus, goal, {}, shape, {}).obstacle -
                     evaluatePotential(params, minus, goal, {}, shape, {}).obstacle) /
                   (2 * h);
    }
    EXPECT_LT((field.obstacle - numeric).norm() / std::max(1.0, numeric.norm()), 1e-5)
        << what << " at " << x.transpose();
    ++tested;
  }
  EXPECT_EQ(tested, 200) << what;
}

TEST(ShapeForces, PrismRepulsionIsMinusGradient) {
  checkShape(lShape(), RepulsionLaw::kGoalScaled, 1.0, "prism goal-scaled q=1");
  checkShape(lShape(), RepulsionLaw::kGoalScaled, 2.0, "prism goal-scaled q=2");
  checkShape(lShape(), RepulsionLaw::kKhatib, 1.0, "prism khatib");
}

TEST(ShapeForces, CylinderRepulsionIsMinusGradient) {
  checkShape(silo(), RepulsionLaw::kGoalScaled, 1.0, "cylinder goal-scaled q=1");
  checkShape(silo(), RepulsionLaw::kGoalScaled, 2.0, "cylinder goal-scaled q=2");
  checkShape(silo(), RepulsionLaw::kKhatib, 1.0, "cylinder khatib");
}

}  // namespace
}  // namespace swarmtrack::planning
