#include "swarmtrack/planning/forces.hpp"

#include <cmath>
#include <limits>

namespace swarmtrack::planning {

BoxProximity boxProximity(const Box& box, const Vec3& x, const Vec3& fallback) {
  const Proximity near = Obstacle::box(box).proximity(x, fallback);
  return {near.distance, near.away};
}

Vec3 deterministicPerpendicular(const Vec3& v) {
  Vec3 p(-v.y(), v.x(), 0.0);                                 // z x v
  if (p.squaredNorm() < 1e-18) p = Vec3(0.0, -v.z(), v.y());  // x x v
  return p.normalized();
}

FieldAccumulator::FieldAccumulator(const FieldParams& params, const Vec3& x, const Vec3& goal)
    : params_(params), x_(x) {
  const Vec3 toGoal = goal - x;
  field_.goalDistance = toGoal.norm();
  if (field_.goalDistance > 0.0) field_.nGoal = toGoal / field_.goalDistance;
  rhoQ_ = params_.q == 1.0 ? field_.goalDistance : std::pow(field_.goalDistance, params_.q);
  rhoQm1_ = field_.goalDistance > 0.0 ? rhoQ_ / field_.goalDistance : 0.0;
  field_.attraction = params_.kAtt * toGoal;  // k_att rho n_im (eq. 8)
}

void FieldAccumulator::addPoint(const Vec3& delta, double d2, double k, double d0, Vec3& force, double& sumB) {
  const double d = std::sqrt(d2);
  // A source at x itself has no direction: push back along the approach (-n_im).
  Vec3 away;
  if (d > 0.0) {
    away = delta / d;
  } else {
    away = field_.goalDistance > 0.0 ? Vec3(-field_.nGoal) : Vec3(Vec3::UnitX());
  }
  addSource(d, away, k, d0, force, sumB);
}

void FieldAccumulator::addObstacle(const Obstacle& obstacle) {
  if (obstacle.squaredDistance(x_) > params_.d0Obstacle * params_.d0Obstacle) return;
  const Vec3 fallback = field_.goalDistance > 0.0 ? Vec3(-field_.nGoal) : Vec3(Vec3::UnitX());
  const Proximity near = obstacle.proximity(x_, fallback);
  addSource(near.distance, near.away, params_.kObs, params_.d0Obstacle, field_.obstacle, field_.sumBObstacle);
}

void FieldAccumulator::addSource(double d, const Vec3& away, double k, double d0, Vec3& force, double& sumB) {
  const double clamped = d < params_.minDistance ? params_.minDistance : d;
  if (clamped > d0) return;
  sumB += influence(clamped, d0);
  force += repulsionForce(params_.law, k, clamped, d0, away, rhoQ_, rhoQm1_, field_.nGoal, params_.q);
}

Field evaluateField(const FieldParams& params, const Vec3& x, const Vec3& goal, std::span<const Vec3> neighbours,
                    const Obstacles& obstacles, std::span<const Vec3> jammers) {
  FieldAccumulator accumulator(params, x, goal);
  for (const Vec3& other : neighbours) {
    const Vec3 delta = x - other;
    accumulator.addUavDelta(delta, delta.squaredNorm());
  }
  for (const Obstacle& o : obstacles) accumulator.addObstacle(o);
  for (const Vec3& jammer : jammers) accumulator.addJammer(jammer);
  return accumulator.field();
}

Potential evaluatePotential(const FieldParams& params, const Vec3& x, const Vec3& goal,
                            std::span<const Vec3> neighbours, const Obstacles& obstacles,
                            std::span<const Vec3> jammers) {
  Potential potential;
  const double rho = (goal - x).norm();
  potential.attraction = 0.5 * params.kAtt * rho * rho;  // eq. (6)
  const auto clamp = [&](double d) { return d < params.minDistance ? params.minDistance : d; };
  for (const Vec3& other : neighbours) {
    potential.uav +=
        repulsionPotential(params.law, params.kRep, clamp((x - other).norm()), params.d0Uav, rho, params.q);
  }
  for (const Obstacle& o : obstacles) {
    potential.obstacle +=
        repulsionPotential(params.law, params.kObs, clamp(o.distance(x)), params.d0Obstacle, rho, params.q);
  }
  if (params.jammerTerms) {
    for (const Vec3& jammer : jammers) {
      potential.jammer +=
          repulsionPotential(params.law, params.kJam, clamp((x - jammer).norm()), params.d0Jammer, rho, params.q);
    }
  }
  return potential;
}

}  // namespace swarmtrack::planning
