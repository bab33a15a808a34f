// The jammer motion models: follow_target (the paper's: a fixed offset from
// its target), static (stays where it starts) and pursue (flies at
// world.jammer.speed toward the centroid of the UAVs tracking its target).
#include "swarmtrack/world/motion.hpp"

#include <algorithm>

namespace swarmtrack::motion_variants {

namespace {

class FollowTarget final : public JammerMotion {
 public:
  [[nodiscard]] std::unique_ptr<JammerMotion> clone() const override { return std::make_unique<FollowTarget>(*this); }
  void step(Points& jammers, const Points& targets, const Points& offsets, const MotionView& /*view*/,
            double /*dt*/) override {
    jammers = targets + offsets;
  }
};

class Static final : public JammerMotion {
 public:
  [[nodiscard]] std::unique_ptr<JammerMotion> clone() const override { return std::make_unique<Static>(*this); }
  void step(Points& /*jammers*/, const Points& /*targets*/, const Points& /*offsets*/, const MotionView& /*view*/,
            double /*dt*/) override {}
};

class Pursue final : public JammerMotion {
 public:
  explicit Pursue(double speed) : speed_(speed) {}
  [[nodiscard]] std::unique_ptr<JammerMotion> clone() const override { return std::make_unique<Pursue>(*this); }
  void step(Points& jammers, const Points& /*targets*/, const Points& /*offsets*/, const MotionView& view,
            double dt) override {
    if (view.uavs == nullptr || view.targetOfUav == nullptr) return;
    const Eigen::Index m = jammers.rows();
    Points sum = Points::Zero(m, 3);
    std::vector<int> count(static_cast<std::size_t>(m), 0);
    for (std::size_t i = 0; i < view.targetOfUav->size(); ++i) {
      const int k = (*view.targetOfUav)[i];
      if (k < 0 || k >= m) continue;
      sum.row(k) += view.uavs->row(static_cast<Eigen::Index>(i));
      ++count[static_cast<std::size_t>(k)];
    }
    for (Eigen::Index k = 0; k < m; ++k) {
      const int members = count[static_cast<std::size_t>(k)];
      if (members == 0) continue;  // nobody tracks its target: it waits
      const Vec3 toCentroid = (sum.row(k) / static_cast<double>(members) - jammers.row(k)).transpose();
      const double distance = toCentroid.norm();
      const double reach = speed_ * dt;
      if (distance <= reach) {
        jammers.row(k) += toCentroid.transpose();
      } else {
        jammers.row(k) += (toCentroid * (reach / distance)).transpose();
      }
    }
  }

 private:
  double speed_;
};

std::unique_ptr<JammerMotion> makeFollow(const config::WorldConfig& /*world*/) {
  return std::make_unique<FollowTarget>();
}
std::unique_ptr<JammerMotion> makeStatic(const config::WorldConfig& /*world*/) { return std::make_unique<Static>(); }
std::unique_ptr<JammerMotion> makePursue(const config::WorldConfig& world) {
  return std::make_unique<Pursue>(world.jammer.speed);
}

}  // namespace

JammerMotionRegistry::Entry followTargetEntry() {
  return {"follow_target", "a fixed offset from its target (the paper's jammers)", makeFollow};
}
JammerMotionRegistry::Entry staticJammerEntry() { return {"static", "stays where it starts", makeStatic}; }
JammerMotionRegistry::Entry pursueEntry() {
  return {"pursue", "flies at jammer.speed toward the centroid of the UAVs tracking its target", makePursue};
}

}  // namespace swarmtrack::motion_variants
