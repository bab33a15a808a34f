#include "swarmtrack/world/world.hpp"

#include "swarmtrack/core/streams.hpp"
#include "swarmtrack/world/geojson.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>

namespace swarmtrack {

std::vector<Box> obstacleBoxes(const config::WorldConfig& world) {
  std::vector<Box> boxes;
  boxes.reserve(world.obstacles.size());
  for (const auto& box : world.obstacles) {
    if (box.kind == config::ObstacleKindName::kBox) boxes.push_back(Box{box.min, box.max});
  }
  return boxes;
}

Obstacles worldObstacles(const config::WorldConfig& world) {
  std::vector<Obstacle> items;
  items.reserve(world.obstacles.size());
  for (const auto& o : world.obstacles) {
    switch (o.kind) {
      case config::ObstacleKindName::kBox:
        items.push_back(Obstacle::box(Box{o.min, o.max}));
        break;
      case config::ObstacleKindName::kPrism: {
        std::vector<Vec2> footprint;
        for (const auto& corner : o.footprint) footprint.emplace_back(corner[0], corner[1]);
        items.push_back(Obstacle::prism(std::move(footprint), o.base, o.top));
        break;
      }
      case config::ObstacleKindName::kCylinder:
        items.push_back(Obstacle::cylinder(Vec2(o.centre[0], o.centre[1]), o.radius, o.base, o.top));
        break;
    }
  }
  if (!world.buildings.geojson.empty()) {
    std::vector<Obstacle> prisms = loadGeoJsonBuildings(world.buildings);
    items.insert(items.end(), std::make_move_iterator(prisms.begin()), std::make_move_iterator(prisms.end()));
  }
  return Obstacles(std::move(items));
}

config::WorldConfig scaledWorld(config::WorldConfig world) {
  if (world.scale.per_group <= 0) return world;
  const int groups =
      std::max(1, static_cast<int>(std::lround(static_cast<double>(world.uavs) / world.scale.per_group)));
  const double factor = std::sqrt(static_cast<double>(groups) / world.scale.base_groups);
  world.deployment.groups = groups;
  world.targets = groups;
  world.deployment.launch_square *= factor;
  world.target.ring_radius *= factor;
  world.scale.per_group = 0;  // applied
  return world;
}

void WorldState::advanceTargets(double dt) { advanceTargets(dt, MotionView{}); }

void WorldState::advanceTargets(double dt, const MotionView& view) {
  if (targetMotion) {
    targetMotion.get()->step(targets, targetVelocities, view, dt);
  } else {
    targets += targetVelocities * dt;
  }
  if (jammerMotion) {
    jammerMotion.get()->step(jammers, targets, jammerOffsets, view, dt);
  } else {
    jammers = targets + jammerOffsets;
  }
  ++step;
}

void WorldState::predictTargets(int steps, double dt, Points& targetsOut, Points& jammersOut) const {
  // Step by step on a copy (models and their random streams cloned), as
  // advanceTargets moves them, so that a prediction is bitwise what the
  // execution will see.
  WorldState ahead = *this;
  for (int k = 0; k < steps; ++k) ahead.advanceTargets(dt);
  targetsOut = ahead.targets;
  jammersOut = ahead.jammers;
}

Points deployUavs(const config::WorldConfig& world, Rng& rng) {
  const auto& deployment = world.deployment;
  const int n = world.uavs;
  Points uavs(n, 3);
  if (deployment.kind == config::DeploymentKind::kUniform) {
    for (int i = 0; i < n; ++i) {
      for (int axis = 0; axis < 3; ++axis) {
        uavs(i, axis) = rng.uniform(deployment.box_min[axis], deployment.box_max[axis]);
      }
    }
    return uavs;
  }
  // clustered: launch points uniform in the square, then N(0, sigma^2 I) per UAV.
  // Groups get floor(N/G) UAVs each; the first N mod G groups one more.
  const int groups = deployment.groups;
  const double half = 0.5 * deployment.launch_square;
  std::vector<Vec3> launch(static_cast<std::size_t>(groups));
  if (!deployment.centers.empty()) {
    launch = deployment.centers;
  } else {
    for (auto& point : launch) {
      point = Vec3(deployment.launch_center.x() + rng.uniform(-half, half),
                   deployment.launch_center.y() + rng.uniform(-half, half), deployment.launch_center.z());
    }
  }
  int row = 0;
  for (int g = 0; g < groups; ++g) {
    const int members = n / groups + (g < n % groups ? 1 : 0);
    for (int k = 0; k < members; ++k, ++row) {
      for (int axis = 0; axis < 3; ++axis) {
        uavs(row, axis) = launch[static_cast<std::size_t>(g)][axis] + deployment.sigma * rng.normal();
      }
    }
  }
  return uavs;
}

Vec3 jammerOffset(const config::JammerConfig& jammer, const Vec3& velocity) {
  Vec3 forward(velocity.x(), velocity.y(), 0.0);
  if (forward.norm() < 1e-12) {
    forward = Vec3::UnitX();  // a target at rest: "heading" is +x by convention
  } else {
    forward.normalize();
  }
  const Vec3 left(-forward.y(), forward.x(), 0.0);
  return jammer.offset_left * left + jammer.offset_up * Vec3::UnitZ() + jammer.offset_forward * forward;
}

WorldState makeInitialState(const config::WorldConfig& world, std::uint64_t seed, std::uint64_t run) {
  WorldState state;
  Rng deploymentRng = Rng::stream(seed, run, streams::kDeployment);
  state.uavs = deployUavs(world, deploymentRng);

  const int m = world.targets;
  state.targets.resize(m, 3);
  state.targetVelocities.resize(m, 3);
  state.jammerOffsets.resize(m, 3);
  Rng targetsRng = Rng::stream(seed, run, streams::kTargets);
  if (!world.target.list.empty()) {
    for (int k = 0; k < m; ++k) {
      state.targets.row(k) = world.target.list[static_cast<std::size_t>(k)].position.transpose();
      state.targetVelocities.row(k) = world.target.list[static_cast<std::size_t>(k)].velocity.transpose();
    }
  } else {
    for (int k = 0; k < m; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / m;
      state.targets.row(k) << world.target.ring_radius * std::cos(angle), world.target.ring_radius * std::sin(angle),
          world.target.altitude;
      const double heading = world.target.heading == config::TargetHeading::kRandom
                                 ? targetsRng.uniform(0.0, 2.0 * std::numbers::pi)
                                 : angle;
      state.targetVelocities.row(k) << world.target.speed * std::cos(heading), world.target.speed * std::sin(heading),
          0.0;
    }
  }
  // The model may place the targets anew (crossing, from_file); it draws from
  // the same stream after the ring's headings.
  state.targetMotion = MotionHandle<TargetMotion>(
      targetMotionRegistry().make(world.target.motion, world, state.targets, state.targetVelocities, targetsRng));
  state.jammerMotion = MotionHandle<JammerMotion>(jammerMotionRegistry().make(world.jammer.motion, world));
  for (int k = 0; k < m; ++k) {
    state.jammerOffsets.row(k) = jammerOffset(world.jammer, state.targetVelocities.row(k).transpose()).transpose();
  }
  state.jammers = state.targets + state.jammerOffsets;
  return state;
}

}  // namespace swarmtrack
