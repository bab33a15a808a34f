// The target and jammer motion registries. Each model's file defines its
// entry as `<Family>Registry::Entry <model>Entry()`; the lists below declare
// and register them, so a new model is one new file plus one X(...) here.
#include "swarmtrack/world/motion.hpp"

#include "swarmtrack/core/config/archive.hpp"

#include <fstream>
#include <sstream>

#define SWARMTRACK_TARGET_MOTIONS(X) X(radial) X(crossing) X(randomWaypoint) X(evasive) X(circle) X(fromFile)
#define SWARMTRACK_JAMMER_MOTIONS(X) X(followTarget) X(staticJammer) X(pursue)

namespace swarmtrack {

namespace motion_variants {
#define SWARMTRACK_DECLARE_TARGET_MOTION(model) TargetMotionRegistry::Entry model##Entry();
SWARMTRACK_TARGET_MOTIONS(SWARMTRACK_DECLARE_TARGET_MOTION)
#undef SWARMTRACK_DECLARE_TARGET_MOTION
#define SWARMTRACK_DECLARE_JAMMER_MOTION(model) JammerMotionRegistry::Entry model##Entry();
SWARMTRACK_JAMMER_MOTIONS(SWARMTRACK_DECLARE_JAMMER_MOTION)
#undef SWARMTRACK_DECLARE_JAMMER_MOTION
}  // namespace motion_variants

const TargetMotionRegistry& targetMotionRegistry() {
#define SWARMTRACK_LIST_MOTION(model) motion_variants::model##Entry(),
  static const TargetMotionRegistry registry{SWARMTRACK_TARGET_MOTIONS(SWARMTRACK_LIST_MOTION)};
  return registry;
}

const JammerMotionRegistry& jammerMotionRegistry() {
  static const JammerMotionRegistry registry{SWARMTRACK_JAMMER_MOTIONS(SWARMTRACK_LIST_MOTION)};
#undef SWARMTRACK_LIST_MOTION
  return registry;
}

std::span<const std::string_view> targetMotionNames() { return targetMotionRegistry().names(); }
std::span<const std::string_view> jammerMotionNames() { return jammerMotionRegistry().names(); }

namespace {

[[noreturn]] void fileError(const std::string& path, int line, const std::string& reason) {
  throw config::ConfigError(path + ":" + std::to_string(line) + ": world.target.file: " + reason);
}

}  // namespace

std::vector<std::vector<TimedWaypoint>> readWaypointFile(const std::string& path, int targets) {
  if (path.empty()) throw config::ConfigError("world.target.file: motion from_file needs a CSV file");
  std::ifstream in(path);
  if (!in) throw config::ConfigError(path + ": world.target.file: cannot be read");
  std::vector<std::vector<TimedWaypoint>> waypoints(static_cast<std::size_t>(targets));
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (text.empty() || (line == 1 && text.rfind("target", 0) == 0)) continue;
    std::istringstream row(text);
    int target = -1;
    TimedWaypoint point;
    char c1 = 0, c2 = 0, c3 = 0, c4 = 0;
    row >> target >> c1 >> point.time >> c2 >> point.position.x() >> c3 >> point.position.y() >> c4 >>
        point.position.z();
    if (!row || c1 != ',' || c2 != ',' || c3 != ',' || c4 != ',') fileError(path, line, "expected target,time,x,y,z");
    if (target < 0 || target >= targets) fileError(path, line, "target " + std::to_string(target) + " not in 0..M-1");
    auto& list = waypoints[static_cast<std::size_t>(target)];
    if (!list.empty() && point.time <= list.back().time) fileError(path, line, "times must increase per target");
    list.push_back(point);
  }
  for (int k = 0; k < targets; ++k) {
    if (waypoints[static_cast<std::size_t>(k)].empty()) {
      fileError(path, line, "no waypoint for target " + std::to_string(k));
    }
  }
  return waypoints;
}

Vec3 interpolateWaypoints(std::span<const TimedWaypoint> waypoints, double t, Vec3& velocity) {
  velocity = Vec3::Zero();
  if (t <= waypoints.front().time) return waypoints.front().position;
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    const TimedWaypoint& a = waypoints[k - 1];
    const TimedWaypoint& b = waypoints[k];
    if (t <= b.time) {
      velocity = (b.position - a.position) / (b.time - a.time);
      return a.position + (t - a.time) * velocity;
    }
  }
  return waypoints.back().position;
}

}  // namespace swarmtrack
