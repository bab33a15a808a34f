// crossing: targets 2k and 2k+1 fly straight lines that meet at one point at
// world.target.crossing.time, their headings crossing.angle_deg apart. The
// point is on the ring, between the pair's ring positions; the first heading
// is the ring's (drawn from the `targets` stream). An odd last target keeps
// its ring motion.
#include "swarmtrack/world/motion.hpp"

#include <cmath>
#include <numbers>

namespace swarmtrack::motion_variants {

namespace {

class Crossing final : public TargetMotion {
 public:
  [[nodiscard]] std::unique_ptr<TargetMotion> clone() const override { return std::make_unique<Crossing>(*this); }
  void step(Points& targets, Points& velocities, const MotionView& /*view*/, double dt) override {
    targets += velocities * dt;
  }
};

std::unique_ptr<TargetMotion> make(const config::WorldConfig& world, Points& targets, Points& velocities,
                                   Rng& /*rng*/) {
  const config::TargetsConfig& target = world.target;
  const auto m = static_cast<int>(targets.rows());
  for (int k = 0; k + 1 < m; k += 2) {
    const double ring = 2.0 * std::numbers::pi * (k + 0.5) / m;
    const Vec3 meet(target.ring_radius * std::cos(ring), target.ring_radius * std::sin(ring), target.altitude);
    const double first = std::atan2(velocities(k, 1), velocities(k, 0));
    const double headings[2] = {first, first + target.crossing.angle_deg * std::numbers::pi / 180.0};
    for (int side = 0; side < 2; ++side) {
      const Vec3 velocity(target.speed * std::cos(headings[side]), target.speed * std::sin(headings[side]), 0.0);
      velocities.row(k + side) = velocity.transpose();
      targets.row(k + side) = (meet - target.crossing.time * velocity).transpose();
    }
  }
  return std::make_unique<Crossing>();
}

}  // namespace

TargetMotionRegistry::Entry crossingEntry() {
  return {"crossing", "pairs of straight paths that cross at a set angle and time", make};
}

}  // namespace swarmtrack::motion_variants
