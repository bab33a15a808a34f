#include "sampling_planner.hpp"

#include "swarmtrack/core/check.hpp"

#include <string>

namespace swarmtrack::planning {

namespace {

SamplingState& ownState(PlannerState& state) {
  auto* own = dynamic_cast<SamplingState*>(&state);
  SWARMTRACK_CHECK(own != nullptr, "a sampling planner was handed another variant's state");
  return *own;
}

}  // namespace

SamplingState::SamplingState(int uavCount)
    : paths_(static_cast<std::size_t>(uavCount)),
      pathCursor_(static_cast<std::size_t>(uavCount), 0),
      planStatus_(static_cast<std::size_t>(uavCount), PlanStatus::kNone) {}

std::unique_ptr<PlannerState> SamplingState::clone() const { return std::make_unique<SamplingState>(*this); }

void SamplingState::assign(const PlannerState& other) {
  const auto* source = dynamic_cast<const SamplingState*>(&other);
  SWARMTRACK_CHECK(source != nullptr, "SamplingState::assign from another variant's state");
  // Copy-assignment keeps each vector's storage when it is large enough.
  paths_ = source->paths_;
  pathCursor_ = source->pathCursor_;
  planStatus_ = source->planStatus_;
}

bool pointIsFree(const Vec3& p, const Obstacles& obstacles, const Points& jammers, double margin, double jammerRadius) {
  bool free = true;
  obstacles.forEachNear(p, margin, [&](const Obstacle& o) {
    // Strict: with margin 0 the closed solid itself is forbidden.
    if (free && o.squaredDistance(p) <= margin * margin) free = false;
  });
  if (!free) return false;
  for (Index m = 0; m < static_cast<Index>(jammers.rows()); ++m) {
    if ((jammers.row(m).transpose() - p).squaredNorm() <= jammerRadius * jammerRadius) return false;
  }
  return true;
}

SamplingPlanner::SamplingPlanner(std::string_view name, const config::PlanningConfig& config, SamplingSearch search)
    : name_(name), rrt_(config.rrt), search_(search) {}

std::unique_ptr<PlannerState> SamplingPlanner::initialState(int uavCount) const {
  return std::make_unique<SamplingState>(uavCount);
}

void SamplingPlanner::step(const PlanningInput& input, PlannerState& plannerState, Points& next, Rng& rng) const {
  SamplingState& state = ownState(plannerState);
  SWARMTRACK_CHECK(input.uavs != nullptr && input.goals != nullptr, "planner: uavs and goals required");
  const Points& uavs = *input.uavs;
  const Index n = static_cast<Index>(uavs.rows());
  SWARMTRACK_CHECK(input.goals->rows() == n, "planner: one goal per UAV required");
  SWARMTRACK_CHECK(
      state.uavCount() == static_cast<std::size_t>(n),
      "planner: state is for " + std::to_string(state.uavCount()) + " UAVs, input has " + std::to_string(n));
  static const Obstacles kNoObstacles;
  static const Points kNoJammers(0, 3);
  next.resize(n, 3);
  for (Index i = 0; i < n; ++i) {
    const auto slot = static_cast<std::size_t>(i);
    const Vec3 x = uavs.row(i).transpose();
    const Vec3 goal = input.goals->row(i).transpose();
    next.row(i) = x.transpose();
    if ((goal - x).norm() <= input.holdRadius) {
      next.row(i) = holdPosition(input, i, x, goal).transpose();
      continue;
    }
    if (state.planStatus_[slot] == PlanStatus::kNone) {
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
      state.planStatus_[slot] = result.status;
      state.paths_[slot] = std::move(result.path);
      state.pathCursor_[slot] = 1;  // waypoint 0 is the start
    }
    // Fly the polyline: arc length L per step (the chord is never longer).
    const auto& path = state.paths_[slot];
    auto cursor = static_cast<std::size_t>(state.pathCursor_[slot]);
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
    state.pathCursor_[slot] = static_cast<int>(cursor);
    next.row(i) = position.transpose();
  }
}

}  // namespace swarmtrack::planning
