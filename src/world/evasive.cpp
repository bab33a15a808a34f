// evasive: a target flies its ring velocity until a UAV comes within
// world.target.evade_radius (horizontally); then it flies straight away from
// the nearest UAV, horizontally, at its speed, and keeps that heading once clear.
#include "swarmtrack/world/motion.hpp"

#include <cmath>
#include <limits>

namespace swarmtrack::motion_variants {

namespace {

class Evasive final : public TargetMotion {
 public:
  Evasive(double radius, double speed) : radius_(radius), speed_(speed) {}
  [[nodiscard]] std::unique_ptr<TargetMotion> clone() const override { return std::make_unique<Evasive>(*this); }
  void step(Points& targets, Points& velocities, const MotionView& view, double dt) override {
    if (view.uavs != nullptr && view.uavs->rows() > 0) {
      for (Eigen::Index k = 0; k < targets.rows(); ++k) flee(targets, velocities, *view.uavs, k);
    }
    targets += velocities * dt;
  }

 private:
  void flee(const Points& targets, Points& velocities, const Points& uavs, Eigen::Index k) const {
    double nearest = std::numeric_limits<double>::infinity();
    Eigen::Index who = 0;
    for (Eigen::Index i = 0; i < uavs.rows(); ++i) {
      const double dx = targets(k, 0) - uavs(i, 0);
      const double dy = targets(k, 1) - uavs(i, 1);
      const double d2 = dx * dx + dy * dy;
      if (d2 < nearest) {
        nearest = d2;
        who = i;
      }
    }
    if (nearest > radius_ * radius_ || nearest < 1e-18) return;
    const double d = std::sqrt(nearest);
    velocities(k, 0) = speed_ * (targets(k, 0) - uavs(who, 0)) / d;
    velocities(k, 1) = speed_ * (targets(k, 1) - uavs(who, 1)) / d;
    velocities(k, 2) = 0.0;
  }

  double radius_;
  double speed_;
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
