#pragma once
// The world: the state that changes (WorldState) and how it starts. The
// description that does not change is the world config and its obstacles.

#include "swarmtrack/core/rng.hpp"
#include "swarmtrack/core/types.hpp"
#include "swarmtrack/world/box.hpp"
#include "swarmtrack/world/config.hpp"
#include "swarmtrack/world/motion.hpp"
#include "swarmtrack/world/obstacle.hpp"

#include <vector>

namespace swarmtrack {

/// The obstacles of the world config, as boxes (the box kind only).
std::vector<Box> obstacleBoxes(const config::WorldConfig& world);

/// Every obstacle of the world config: world.obstacles of each kind, in
/// order, then the prisms of world.buildings.geojson (when set). Throws
/// config::ConfigError for a GeoJSON file that cannot be read or is invalid.
Obstacles worldObstacles(const config::WorldConfig& world);

/// The world with `scale` applied (config::ScaleConfig): groups = targets =
/// max(1, round(N / per_group)), launch square and ring times
/// sqrt(groups / base_groups). Unchanged when per_group = 0.
config::WorldConfig scaledWorld(config::WorldConfig world);

/// Everything that moves. Targets and jammers move by their motion models
/// (world/motion.hpp); without one (a hand-made state), targets fly at
/// constant velocity and jammer m sits at target m plus its fixed offset.
struct WorldState {
  int step = 0;                             ///< steps taken since the start
  Points uavs;                              ///< N x 3 UAV positions, m
  Points targets;                           ///< M x 3 target positions, m
  Points targetVelocities;                  ///< M x 3, m/s
  Points jammerOffsets;                     ///< M x 3, jammer minus target, m (fixed)
  Points jammers;                           ///< M x 3 jammer positions, m
  MotionHandle<TargetMotion> targetMotion;  ///< world.target.motion (empty: constant velocity)
  MotionHandle<JammerMotion> jammerMotion;  ///< world.jammer.motion (empty: follow_target)

  /// Moves targets and jammers one step of dt seconds, with no UAV to react to.
  void advanceTargets(double dt);
  /// The same, the models seeing the UAVs and who tracks which target.
  void advanceTargets(double dt, const MotionView& view);
  /// Target and jammer positions `steps` steps ahead: bitwise what `steps`
  /// calls of advanceTargets give.
  void predictTargets(int steps, double dt, Points& targetsOut, Points& jammersOut) const;
};

/// Initial UAV positions for the configured deployment (seeded).
Points deployUavs(const config::WorldConfig& world, Rng& rng);

/// Initial world: UAVs deployed, targets on their ring (or explicit), jammers
/// at their offsets. Streams: "deployment" and "targets" of (seed, run).
WorldState makeInitialState(const config::WorldConfig& world, std::uint64_t seed, std::uint64_t run);

/// Jammer offset for a target moving along `velocity` (left/up/forward frame).
Vec3 jammerOffset(const config::JammerConfig& jammer, const Vec3& velocity);

}  // namespace swarmtrack
