#pragma once
// What the sampling planners (rrt, rrt_connect) remember between steps: each
// UAV's path, searched once, and how far along it the UAV has flown. Only
// the sampling planner writes it; tests and experiments read it.

#include "swarmtrack/core/types.hpp"
#include "swarmtrack/planning/planner.hpp"

#include <memory>
#include <vector>

namespace swarmtrack::planning {

/// Outcome of a UAV's search (the numbers are fig13's `plan_status` column).
enum class PlanStatus {
  kNone = 0,         ///< not searched yet
  kExact = 1,        ///< the path ends within goal_tolerance of the goal
  kApproximate = 2,  ///< the path ends as near the goal as the search got
  kFailed = 3,       ///< no path (e.g. an invalid start): the UAV holds
};

class SamplingPlanner;

class SamplingState final : public PlannerState {
 public:
  /// No path yet for any of `uavCount` UAVs.
  explicit SamplingState(int uavCount);

  [[nodiscard]] std::unique_ptr<PlannerState> clone() const override;
  void assign(const PlannerState& other) override;

  [[nodiscard]] std::size_t uavCount() const { return paths_.size(); }
  /// Per UAV: the waypoints from where its search started (empty: none).
  [[nodiscard]] const std::vector<std::vector<Vec3>>& paths() const { return paths_; }
  /// Per UAV: index of the next waypoint to fly to.
  [[nodiscard]] const std::vector<int>& pathCursor() const { return pathCursor_; }
  [[nodiscard]] const std::vector<PlanStatus>& planStatus() const { return planStatus_; }

 private:
  friend class SamplingPlanner;

  std::vector<std::vector<Vec3>> paths_;
  std::vector<int> pathCursor_;
  std::vector<PlanStatus> planStatus_;
};

}  // namespace swarmtrack::planning
