// radial: every target keeps the constant velocity it starts with (the
// paper's targets leaving the ring; also the explicit target list).
#include "swarmtrack/world/motion.hpp"

namespace swarmtrack::motion_variants {

namespace {

class Radial final : public TargetMotion {
 public:
  [[nodiscard]] std::unique_ptr<TargetMotion> clone() const override { return std::make_unique<Radial>(*this); }
  void step(Points& targets, Points& velocities, const MotionView& /*view*/, double dt) override {
    targets += velocities * dt;
  }
};

std::unique_ptr<TargetMotion> make(const config::WorldConfig& /*world*/, Points& /*targets*/, Points& /*velocities*/,
                                   Rng& /*rng*/) {
  return std::make_unique<Radial>();
}

}  // namespace

TargetMotionRegistry::Entry radialEntry() {
  return {"radial", "constant velocity from the ring (the paper's targets)", make};
}

}  // namespace swarmtrack::motion_variants
