// circle: each target flies a circle of world.target.circle_radius, counter-
// clockwise at its speed, centred left of its ring heading (so it starts on
// the circle, along that heading).
#include "swarmtrack/world/motion.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace swarmtrack::motion_variants {

namespace {

class Circle final : public TargetMotion {
 public:
  Circle(const Points& targets, const Points& velocities, double radius, double speed)
      : centre_(targets.rows(), 3),
        phase_(static_cast<std::size_t>(targets.rows())),
        radius_(radius),
        rate_(speed / radius) {
    for (Eigen::Index k = 0; k < targets.rows(); ++k) {
      double heading = std::atan2(velocities(k, 1), velocities(k, 0));
      // left of the heading; the target sits at phase heading - pi/2 on it
      centre_.row(k) << targets(k, 0) - radius * std::sin(heading), targets(k, 1) + radius * std::cos(heading),
          targets(k, 2);
      phase_[static_cast<std::size_t>(k)] = heading - 0.5 * std::numbers::pi;
    }
  }
  [[nodiscard]] std::unique_ptr<TargetMotion> clone() const override { return std::make_unique<Circle>(*this); }
  void step(Points& targets, Points& velocities, const MotionView& /*view*/, double dt) override {
    for (Eigen::Index k = 0; k < targets.rows(); ++k) {
      double& phase = phase_[static_cast<std::size_t>(k)];
      phase += rate_ * dt;
      const Vec3 next(centre_(k, 0) + radius_ * std::cos(phase), centre_(k, 1) + radius_ * std::sin(phase),
                      centre_(k, 2));
      velocities.row(k) = ((next - targets.row(k).transpose()) / dt).transpose();
      targets.row(k) = next.transpose();
    }
  }

 private:
  Points centre_;
  std::vector<double> phase_;
  double radius_;
  double rate_;  ///< rad/s
};

std::unique_ptr<TargetMotion> make(const config::WorldConfig& world, Points& targets, Points& velocities,
                                   Rng& /*rng*/) {
  return std::make_unique<Circle>(targets, velocities, world.target.circle_radius, world.target.speed);
}

}  // namespace

TargetMotionRegistry::Entry circleEntry() {
  return {"circle", "a circle of circle_radius at its speed, centred left of its ring heading", make};
}

}  // namespace swarmtrack::motion_variants
