// random_waypoint: each target flies from the ring to a waypoint uniform in
// world.target.random_waypoint's box at a speed uniform in [speed_min,
// speed_max], pauses there, and draws the next; every draw from the run's
// `targets` stream (the model's own copy, so a copied world draws the same).
#include "swarmtrack/world/motion.hpp"

#include <algorithm>

namespace swarmtrack::motion_variants {

namespace {

class RandomWaypoint final : public TargetMotion {
 public:
  RandomWaypoint(const config::RandomWaypointConfig& config, int targets, Rng rng)
      : config_(config),
        rng_(rng),
        waypoint_(targets, 3),
        speed_(static_cast<std::size_t>(targets)),
        pauseLeft_(static_cast<std::size_t>(targets), 0.0) {
    for (int k = 0; k < targets; ++k) draw(k);
  }
  [[nodiscard]] std::unique_ptr<TargetMotion> clone() const override { return std::make_unique<RandomWaypoint>(*this); }
  void step(Points& targets, Points& velocities, const MotionView& /*view*/, double dt) override {
    for (Eigen::Index k = 0; k < targets.rows(); ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (pauseLeft_[i] > 0.0) {
        pauseLeft_[i] -= dt;
        velocities.row(k).setZero();
        continue;
      }
      const Vec3 here = targets.row(k).transpose();
      const Vec3 toGo = waypoint_.row(k).transpose() - here;
      const double reach = speed_[i] * dt;
      if (toGo.norm() <= reach) {  // arrives this step: stop on the waypoint, pause, draw the next
        targets.row(k) = waypoint_.row(k);
        velocities.row(k) = (toGo / dt).transpose();
        pauseLeft_[i] = config_.pause;
        draw(static_cast<int>(k));
      } else {
        const Vec3 velocity = toGo.normalized() * speed_[i];
        velocities.row(k) = velocity.transpose();
        targets.row(k) = (here + velocity * dt).transpose();
      }
    }
  }

 private:
  void draw(int k) {
    for (int axis = 0; axis < 3; ++axis)
      waypoint_(k, axis) = rng_.uniform(config_.box_min[axis], config_.box_max[axis]);
    speed_[static_cast<std::size_t>(k)] = rng_.uniform(config_.speed_min, config_.speed_max);
  }

  config::RandomWaypointConfig config_;
  Rng rng_;
  Points waypoint_;
  std::vector<double> speed_;
  std::vector<double> pauseLeft_;
};

std::unique_ptr<TargetMotion> make(const config::WorldConfig& world, Points& targets, Points& velocities, Rng& rng) {
  auto model = std::make_unique<RandomWaypoint>(world.target.random_waypoint, static_cast<int>(targets.rows()), rng);
  velocities.setZero();  // the first leg's velocity is set by the first step
  return model;
}

}  // namespace

TargetMotionRegistry::Entry randomWaypointEntry() {
  return {"random_waypoint", "to uniform waypoints in a box at a uniform speed, pausing at each", make};
}

}  // namespace swarmtrack::motion_variants
