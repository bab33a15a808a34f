#pragma once
// How targets and jammers move: two small families (world.target.motion,
// world.jammer.motion), one file per model in src/world/, one registry line
// each (src/world/motion.cpp). A model is made once per run from the world
// config; it may place the targets at the start (crossing, from_file) and
// draws its random numbers from the run's `targets` stream. Its state (a
// waypoint, a pause, its Rng) lives in the model, which WorldState owns and
// clones, so a copy of the world (the engine's prediction) moves exactly as
// the original would from the same inputs.

#include "swarmtrack/core/registry.hpp"
#include "swarmtrack/core/rng.hpp"
#include "swarmtrack/core/types.hpp"
#include "swarmtrack/world/config.hpp"

#include <memory>
#include <span>
#include <string_view>
#include <vector>

namespace swarmtrack {

/// What a model may look at besides the targets and jammers themselves.
struct MotionView {
  const Points* uavs = nullptr;                   ///< N x 3 UAV positions, m (null: no UAV to react to)
  const std::vector<int>* targetOfUav = nullptr;  ///< each UAV's target (null: nobody tracks anything)
};

/// One step of every target's motion.
class TargetMotion {
 public:
  virtual ~TargetMotion() = default;
  [[nodiscard]] virtual std::unique_ptr<TargetMotion> clone() const = 0;
  /// Moves `targets` (M x 3, m) one step of `dt` s and leaves in
  /// `velocities` (M x 3, m/s) the velocity of that step.
  virtual void step(Points& targets, Points& velocities, const MotionView& view, double dt) = 0;
};

/// One step of every jammer's motion.
class JammerMotion {
 public:
  virtual ~JammerMotion() = default;
  [[nodiscard]] virtual std::unique_ptr<JammerMotion> clone() const = 0;
  /// Moves `jammers` (M x 3, m) one step of `dt` s after the targets moved;
  /// `offsets` are the fixed offsets from each jammer's target.
  virtual void step(Points& jammers, const Points& targets, const Points& offsets, const MotionView& view,
                    double dt) = 0;
};

/// A target model's factory: the world config, the ring's start positions
/// and velocities (which it may replace) and the run's `targets` stream
/// after the ring's headings were drawn.
using TargetMotionRegistry = Registry<TargetMotion, const config::WorldConfig&, Points&, Points&, Rng&>;
const TargetMotionRegistry& targetMotionRegistry();
using JammerMotionRegistry = Registry<JammerMotion, const config::WorldConfig&>;
const JammerMotionRegistry& jammerMotionRegistry();

/// A copyable owner of a model: copying clones it.
template <class Model>
class MotionHandle {
 public:
  MotionHandle() = default;
  explicit MotionHandle(std::unique_ptr<Model> model) : model_(std::move(model)) {}
  MotionHandle(const MotionHandle& other) : model_(other.model_ ? other.model_->clone() : nullptr) {}
  MotionHandle& operator=(const MotionHandle& other) {
    if (this != &other) model_ = other.model_ ? other.model_->clone() : nullptr;
    return *this;
  }
  MotionHandle(MotionHandle&&) noexcept = default;
  MotionHandle& operator=(MotionHandle&&) noexcept = default;
  ~MotionHandle() = default;
  [[nodiscard]] Model* get() const { return model_.get(); }
  explicit operator bool() const { return model_ != nullptr; }

 private:
  std::unique_ptr<Model> model_;
};

/// One timed waypoint of a target (from_file).
struct TimedWaypoint {
  double time = 0.0;             ///< s
  Vec3 position = Vec3::Zero();  ///< m
};

/// The waypoints per target of a from_file CSV (header `target,time,x,y,z`,
/// rows sorted by time within a target, targets 0..M-1 each present).
/// config::ConfigError naming FILE:LINE otherwise.
std::vector<std::vector<TimedWaypoint>> readWaypointFile(const std::string& path, int targets);

/// The position at time `t` on the polyline `waypoints` (linear between
/// them; the first before the first, the last after the last), and in
/// `velocity` the slope of that segment (zero outside).
Vec3 interpolateWaypoints(std::span<const TimedWaypoint> waypoints, double t, Vec3& velocity);

}  // namespace swarmtrack
