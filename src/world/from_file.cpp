// from_file: each target follows the timed waypoints of world.target.file
// (CSV target,time,x,y,z), linearly interpolated; before its first time it
// waits at the first point, after its last it stays at the last.
#include "swarmtrack/world/motion.hpp"

namespace swarmtrack::motion_variants {

namespace {

class FromFile final : public TargetMotion {
 public:
  explicit FromFile(std::vector<std::vector<TimedWaypoint>> waypoints) : waypoints_(std::move(waypoints)) {}
  [[nodiscard]] std::unique_ptr<TargetMotion> clone() const override { return std::make_unique<FromFile>(*this); }
  void step(Points& targets, Points& velocities, const MotionView& /*view*/, double dt) override {
    ++steps_;
    place(targets, velocities, static_cast<double>(steps_) * dt);
  }
  void place(Points& targets, Points& velocities, double t) const {
    for (Eigen::Index k = 0; k < targets.rows(); ++k) {
      Vec3 velocity;
      targets.row(k) = interpolateWaypoints(waypoints_[static_cast<std::size_t>(k)], t, velocity).transpose();
      velocities.row(k) = velocity.transpose();
    }
  }

 private:
  std::vector<std::vector<TimedWaypoint>> waypoints_;
  long steps_ = 0;  ///< time = steps * dt, without accumulated rounding
};

std::unique_ptr<TargetMotion> make(const config::WorldConfig& world, Points& targets, Points& velocities,
                                   Rng& /*rng*/) {
  auto model = std::make_unique<FromFile>(readWaypointFile(world.target.file, static_cast<int>(targets.rows())));
  model->place(targets, velocities, 0.0);
  return model;
}

}  // namespace

TargetMotionRegistry::Entry fromFileEntry() {
  return {"from_file", "timed waypoints per target from a CSV, linearly interpolated", make};
}

}  // namespace swarmtrack::motion_variants
