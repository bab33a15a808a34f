// evasive: a target flies its ring velocity until a UAV comes within
// world.target.evade_radius (horizontally); then it flies straight away from
// the nearest UAV, horizontally, at its speed, and keeps that heading once clear.
#include "swarmtrack/world/motion.hpp"

#include "swarmtrack/world/cell_list.hpp"

#include <cmath>
#include <limits>

namespace swarmtrack::motion_variants {

namespace {

class Evasive final : public TargetMotion {
 public:
  Evasive(double radius, double speed) : radius_(radius), speed_(speed) {}
  [[nodiscard]] std::unique_ptr<TargetMotion> clone() const override { return std::make_unique<Evasive>(*this); }
  void step(Points& targets, Points& velocities, const MotionView& view, double dt) override {
    if (view.uavs != nullptr && view.uavs->rows() > 0 && radius_ > 0.0) {
      // Horizontal distance: the UAVs' cell list is built on the ground plane.
      flat_ = *view.uavs;
      flat_.col(2).setZero();
      cells_.build(flat_, radius_);
      for (Eigen::Index k = 0; k < targets.rows(); ++k) flee(targets, velocities, *view.uavs, k);
    }
    targets += velocities * dt;
  }

 private:
  void flee(const Points& targets, Points& velocities, const Points& uavs, Eigen::Index k) const {
    double nearest = std::numeric_limits<double>::infinity();
    Index who = 0;
    // Only UAVs within the radius can make it flee; the nearest, the lowest index on a tie.
    cells_.forEachNear(Vec3(targets(k, 0), targets(k, 1), 0.0), radius_,
                       [&](Index i, double, double, double, double d2) {
                         if (d2 < nearest || (d2 == nearest && i < who)) {
                           nearest = d2;
                           who = i;
                         }
                       });
    if (nearest > radius_ * radius_ || nearest < 1e-18) return;
    const double d = std::sqrt(nearest);
    velocities(k, 0) = speed_ * (targets(k, 0) - uavs(who, 0)) / d;
    velocities(k, 1) = speed_ * (targets(k, 1) - uavs(who, 1)) / d;
    velocities(k, 2) = 0.0;
  }

  double radius_;
  double speed_;
  Points flat_;     ///< the UAVs on the ground plane, reused every step
  CellList cells_;  ///< over flat_, cells of side radius_
};

std::unique_ptr<TargetMotion> make(const config::WorldConfig& world, Points& /*targets*/, Points& /*velocities*/,
                                   Rng& /*rng*/) {
  return std::make_unique<Evasive>(world.target.evade_radius, world.target.speed);
}

}  // namespace

TargetMotionRegistry::Entry evasiveEntry() {
  return {"evasive", "flees the nearest UAV within evade_radius at its speed, else flies on", make};
}

}  // namespace swarmtrack::motion_variants
