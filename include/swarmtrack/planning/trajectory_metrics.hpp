#pragma once
// Per-UAV trajectory metrics (Fig. 13; reusable by the engine): recorded
// step by step from the positions before and after each step.
//   reached         within reachRadius of the goal at some step (latched)
//   steps           the first step at which it was reached; all recorded steps if never
//   pathLength      sum of step lengths, m
//   turnSum/Max     turning angles between successive non-zero moves, degrees
//   sharpTurns      turns of 90 degrees or more (a 180-degree reversal halved
//                   by the jitter rule is exactly 90 and counts)
//   balanceEvents   balance points detected by the planner (ApfState)
//   collisions      collisions the UAV was part of (collisions.hpp), summed over steps
//   minClearance    smallest distance from the flown polyline (segments, not
//                   only positions) to any obstacle box, m
//   obstacleCrossings  segments that touch or pass through a box (clearance <= 1e-9 m),
//                   which position-based collision counting misses for a point obstacle

#include "swarmtrack/core/types.hpp"
#include "swarmtrack/world/box.hpp"
#include "swarmtrack/world/obstacle.hpp"

#include <limits>
#include <vector>

namespace swarmtrack {

struct TrajectoryMetrics {
  bool reached = false;
  int steps = 0;
  double pathLength = 0.0;
  double turnSum = 0.0;
  double turnMax = 0.0;
  int sharpTurns = 0;
  int balanceEvents = 0;
  int collisions = 0;
  double minClearance = std::numeric_limits<double>::infinity();
  int obstacleCrossings = 0;
};

/// Distance from the segment [a, b] to a box (exact up to 1e-12 m: the
/// distance along a segment is convex, minimised by golden-section search).
double segmentBoxDistance(const Vec3& a, const Vec3& b, const Box& box);
/// The same for any obstacle: 0 when the segment meets it; otherwise that
/// search (exact for a box, a cylinder and a convex prism; for a concave
/// prism a local minimum, an upper bound).
double segmentObstacleDistance(const Vec3& a, const Vec3& b, const Obstacle& obstacle);

class TrajectoryRecorder {
 public:
  TrajectoryRecorder(int uavCount, double reachRadius, Obstacles obstacles = {});

  /// Checks the initial positions against the goals (a UAV may start reached).
  void start(const Points& positions, const Points& goals);
  /// One step from `before` to `after`; `goals` after the step; optional
  /// per-UAV collision counts at `after` (countCollisions' perUav).
  void record(const Points& before, const Points& after, const Points& goals,
              const std::vector<int>* collisionsPerUav = nullptr);
  /// Copies the balance events the planner counted.
  void setBalanceEvents(const std::vector<int>& events);

  [[nodiscard]] const std::vector<TrajectoryMetrics>& metrics() const { return metrics_; }

 private:
  double reachRadius_;
  Obstacles obstacles_;
  int recorded_ = 0;
  std::vector<TrajectoryMetrics> metrics_;
  Points lastDirection_;  ///< N x 3 unit direction of the last non-zero move (0: none)
};

}  // namespace swarmtrack
