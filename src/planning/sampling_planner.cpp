#include "sampling_planner.hpp"

#include <stdexcept>
#include <string>

namespace swarmtrack::planning {

bool pointIsFree(const Vec3& p, const std::vector<Box>& obstacles, const Points& jammers, double margin,
                 double jammerRadius) {
  for (const Box& box : obstacles) {
    // Strict: with margin 0 the closed box itself is forbidden.
    if (box.squaredDistance(p) <= margin * margin) return false;
  }
  for (Index m = 0; m < static_cast<Index>(jammers.rows()); ++m) {
    if ((jammers.row(m).transpose() - p).squaredNorm() <= jammerRadius * jammerRadius) return false;
  }
  return true;
}

SamplingPlanner::SamplingPlanner(std::string_view name, const config::PlanningConfig& config, SamplingSearch search)
    : name_(name), rrt_(config.rrt), search_(search) {}

PlannerMemory SamplingPlanner::initialMemory(int uavCount) const {
  PlannerMemory memory = PlannerMemory::sized(uavCount);
  memory.planStatus.assign(static_cast<std::size_t>(uavCount), kPlanNone);
  return memory;
}

void SamplingPlanner::step(const PlanningInput& input, PlannerMemory& memory, Points& next, Rng& rng) const {
  if (input.uavs == nullptr || input.goals == nullptr) throw std::invalid_argument("planner: uavs and goals required");
  const Points& uavs = *input.uavs;
  const Index n = static_cast<Index>(uavs.rows());
  if (input.goals->rows() != n) throw std::invalid_argument("planner: one goal per UAV required");
  if (memory.paths.size() != static_cast<std::size_t>(n) || memory.planStatus.size() != static_cast<std::size_t>(n) ||
      memory.previousDirection.rows() != n) {
    throw std::invalid_argument("planner: memory is for " + std::to_string(memory.paths.size()) + " UAVs, input has " +
                                std::to_string(n));
  }
  static const std::vector<Box> kNoObstacles;
  static const Points kNoJammers(0, 3);
  next.resize(n, 3);
  for (Index i = 0; i < n; ++i) {
    const auto slot = static_cast<std::size_t>(i);
    const Vec3 x = uavs.row(i).transpose();
    const Vec3 goal = input.goals->row(i).transpose();
    next.row(i) = x.transpose();
    if ((goal - x).norm() <= input.holdRadius) continue;
    if (memory.planStatus[slot] == kPlanNone) {
      // One stream per (variant, UAV), derived without advancing `rng`: a
      // UAV's path does not depend on the order or number of the others, and
      // rrt and rrt_connect do not share their samples.
      Rng uavRng = rng.derive(fnv1a64(name_) + static_cast<std::uint64_t>(i));
      const SamplingProblem problem{x,
                                    goal,
                                    input.obstacles != nullptr ? input.obstacles : &kNoObstacles,
                                    input.jammers != nullptr ? input.jammers : &kNoJammers,
                                    &rrt_,
                                    uavRng()};
      SamplingResult result = search_(problem);
      memory.planStatus[slot] = result.status;
      memory.paths[slot] = std::move(result.path);
      memory.pathCursor[slot] = 1;  // waypoint 0 is the start
    }
    // Fly the polyline: arc length L per step (the chord is never longer).
    const auto& path = memory.paths[slot];
    auto cursor = static_cast<std::size_t>(memory.pathCursor[slot]);
    double remaining = input.stepLength;
    Vec3 position = x;
    while (remaining > 0.0 && cursor < path.size()) {
      const Vec3 segment = path[cursor] - position;
      const double length = segment.norm();
      if (length <= remaining) {
        position = path[cursor];
        remaining -= length;
        ++cursor;
      } else {
        position += segment * (remaining / length);
        remaining = 0.0;
      }
    }
    memory.pathCursor[slot] = static_cast<int>(cursor);
    const Vec3 moved = position - x;
    if (moved.norm() > 0.0) memory.previousDirection.row(i) = moved.normalized().transpose();
    next.row(i) = position.transpose();
  }
}

}  // namespace swarmtrack::planning
