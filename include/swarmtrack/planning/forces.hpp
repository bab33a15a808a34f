#pragma once
// The artificial potential field of §III-B (eqs. 6-12) and of Khatib's APF,
// shared by every APF variant (traditional, sct, jssct): they differ only by
// the flags of FieldParams.
//
// Notation: x the UAV, rho = |goal - x| = A^{1/2} (eq. 6), n_im = (goal - x)/rho,
// a repulsive source at distance d with `away` = unit vector from the source
// to the UAV (n_ji), B = (1/d - 1/d0)^2 inside d0 and 0 outside.
//   attraction      phi = 1/2 k_att rho^2               F = k_att rho n_im         (eqs. 6, 8)
//   goal-scaled     phi = 1/2 k B rho^q                  F = rep1 + rep2            (eqs. 7, 9-12)
//                   rep1 = k B^{1/2} rho^q / d^2 away,   rep2 = q/2 k B rho^{q-1} n_im
//   Khatib          phi = 1/2 k B                        F = k (1/d - 1/d0)/d^2 away
// Every force is the exact negative gradient of its potential (tests check it
// against central differences). Distances below `minDistance` are clamped
// (the field is singular at a source); inside a box the repulsion points out
// through the nearest face.

#include "swarmtrack/core/types.hpp"
#include "swarmtrack/world/box.hpp"
#include "swarmtrack/world/obstacle.hpp"

#include <cmath>
#include <span>
#include <vector>

namespace swarmtrack::planning {

enum class RepulsionLaw {
  kKhatib,      ///< traditional APF: no goal factor
  kGoalScaled,  ///< JSSCT/SCT: rep1 + rep2 with the goal-distance factor rho^q
};

/// Everything the field needs. Gains k_rep, k_jam are per slot (PlanningInput::gains).
struct FieldParams {
  RepulsionLaw law = RepulsionLaw::kGoalScaled;
  double kAtt = 5.0;          ///< attraction gain (eq. 8)
  double kRep = 10.0;         ///< UAV repulsion gain k_rep(lambda)
  double kObs = 10.0;         ///< obstacle repulsion gain
  double kJam = 10.0;         ///< jammer repulsion gain k_jam(lambda)
  double d0Uav = 5.0;         ///< UAV influence distance, m
  double d0Obstacle = 5.0;    ///< obstacle influence distance, m
  double d0Jammer = 5.0;      ///< jammer influence distance, m
  double q = 1.0;             ///< goal-distance exponent (kGoalScaled only)
  double minDistance = 1e-3;  ///< distances are clamped to at least this, m
  bool jammerTerms = true;    ///< false: jammers exert no force (traditional, sct)
};

/// B(d) = (1/d - 1/d0)^2 for d <= d0, else 0 (d already clamped).
inline double influence(double d, double d0) {
  if (d > d0) return 0.0;
  const double s = 1.0 / d - 1.0 / d0;
  return s * s;
}

/// Potential of one repulsive source (eq. 7 form; Khatib without rho^q).
inline double repulsionPotential(RepulsionLaw law, double k, double d, double d0, double rho, double q) {
  const double b = influence(d, d0);
  return law == RepulsionLaw::kKhatib ? 0.5 * k * b : 0.5 * k * b * std::pow(rho, q);
}

/// Force of one repulsive source: -grad of repulsionPotential (eqs. 10-12).
/// `away` is the unit vector from the source to the UAV, nGoal = n_im,
/// rhoQ = rho^q and rhoQm1 = rho^(q-1) (0 at the goal), computed once per UAV.
inline Vec3 repulsionForce(RepulsionLaw law, double k, double d, double d0, const Vec3& away, double rhoQ,
                           double rhoQm1, const Vec3& nGoal, double q) {
  if (d > d0) return Vec3::Zero();
  const double s = 1.0 / d - 1.0 / d0;  // B^{1/2}
  if (law == RepulsionLaw::kKhatib) return (k * s / (d * d)) * away;
  const double rep1 = k * s * rhoQ / (d * d);        // eq. (11)
  const double rep2 = 0.5 * q * k * s * s * rhoQm1;  // eq. (12): q/2 k B rho^{q-1}
  return rep1 * away + rep2 * nGoal;
}

/// Distance from a box to x and the unit vector pointing from the box to x.
/// Inside (distance 0): out through the face nearest to x (lowest axis and
/// the lower face on ties); for a point box at x itself: `fallback`.
struct BoxProximity {
  double distance = 0.0;
  Vec3 away = Vec3::Zero();
};
BoxProximity boxProximity(const Box& box, const Vec3& x, const Vec3& fallback);

/// A unit vector perpendicular to `v` (unit), chosen deterministically: the
/// horizontal left of v (z x v), or x x v when v is vertical. Used wherever a
/// direction is undefined by symmetry (escape side, half turn of a reversal).
Vec3 deterministicPerpendicular(const Vec3& v);

/// The field at one UAV, by kind, with the B sums of eq. (15).
struct Field {
  Vec3 attraction = Vec3::Zero();
  Vec3 uav = Vec3::Zero();
  Vec3 obstacle = Vec3::Zero();
  Vec3 jammer = Vec3::Zero();
  double sumBUav = 0.0;       ///< F_ext1: sum of B over UAVs within d0
  double sumBObstacle = 0.0;  ///< F_ext2: over obstacles
  double sumBJammer = 0.0;    ///< F_ext3: over jammers
  Vec3 nGoal = Vec3::Zero();  ///< n_im (0 at the goal)
  double goalDistance = 0.0;  ///< rho, m

  [[nodiscard]] Vec3 repulsion() const { return uav + obstacle + jammer; }
  [[nodiscard]] Vec3 total() const { return attraction + repulsion(); }
};

/// Potentials by kind (for tests and plots).
struct Potential {
  double attraction = 0.0;
  double uav = 0.0;
  double obstacle = 0.0;
  double jammer = 0.0;
  [[nodiscard]] double total() const { return attraction + uav + obstacle + jammer; }
};

/// Accumulates the field at x source by source: the planners feed it from
/// their cell list, evaluateField from explicit lists. One code path for both.
class FieldAccumulator {
 public:
  FieldAccumulator(const FieldParams& params, const Vec3& x, const Vec3& goal);

  /// A UAV neighbour, given as delta = x - neighbour and |delta|^2.
  void addUavDelta(const Vec3& delta, double d2) {
    if (d2 > params_.d0Uav * params_.d0Uav) return;
    addPoint(delta, d2, params_.kRep, params_.d0Uav, field_.uav, field_.sumBUav);
  }
  void addObstacle(const Obstacle& obstacle);
  void addJammer(const Vec3& jammer) {
    if (!params_.jammerTerms) return;
    const Vec3 delta = x_ - jammer;
    const double d2 = delta.squaredNorm();
    if (d2 > params_.d0Jammer * params_.d0Jammer) return;
    addPoint(delta, d2, params_.kJam, params_.d0Jammer, field_.jammer, field_.sumBJammer);
  }
  [[nodiscard]] const Field& field() const { return field_; }

 private:
  void addPoint(const Vec3& delta, double d2, double k, double d0, Vec3& force, double& sumB);
  void addSource(double d, const Vec3& away, double k, double d0, Vec3& force, double& sumB);

  FieldParams params_;
  Vec3 x_;
  double rhoQ_ = 0.0;    ///< rho^q
  double rhoQm1_ = 0.0;  ///< rho^(q-1), 0 at the goal
  Field field_;
};

/// The field at x from `neighbours` (other UAVs), obstacles and jammers.
Field evaluateField(const FieldParams& params, const Vec3& x, const Vec3& goal, std::span<const Vec3> neighbours,
                    const Obstacles& obstacles, std::span<const Vec3> jammers);

/// The potentials whose negative gradients evaluateField returns (valid where
/// no distance is clamped).
Potential evaluatePotential(const FieldParams& params, const Vec3& x, const Vec3& goal,
                            std::span<const Vec3> neighbours, const Obstacles& obstacles,
                            std::span<const Vec3> jammers);

}  // namespace swarmtrack::planning
