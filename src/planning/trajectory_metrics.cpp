#include "swarmtrack/planning/trajectory_metrics.hpp"

#include "swarmtrack/core/check.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarmtrack {

namespace {

template <class Distance>
double segmentDistance(const Vec3& a, const Vec3& b, const Distance& distance) {
  const auto at = [&](double t) { return distance(a + t * (b - a)); };
  double lo = 0.0;
  double hi = 1.0;
  constexpr double kInvPhi = 0.6180339887498949;
  double x1 = hi - kInvPhi * (hi - lo);
  double x2 = lo + kInvPhi * (hi - lo);
  double f1 = at(x1);
  double f2 = at(x2);
  const double length = (b - a).norm();
  // (hi - lo) shrinks by 0.618 per iteration; stop at 1e-12 m along the segment.
  while ((hi - lo) * length > 1e-12 && hi - lo > 1e-15) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = at(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = at(x2);
    }
  }
  return std::min({at(0.0), at(1.0), at(0.5 * (lo + hi))});
}

}  // namespace

double segmentBoxDistance(const Vec3& a, const Vec3& b, const Box& box) {
  return segmentDistance(a, b, [&](const Vec3& p) { return box.distance(p); });
}

double segmentObstacleDistance(const Vec3& a, const Vec3& b, const Obstacle& obstacle) {
  if (obstacle.kind() == ObstacleKind::kBox) return segmentBoxDistance(a, b, obstacle.bounds());
  if (obstacle.intersectsSegment(a, b)) return 0.0;
  return segmentDistance(a, b, [&](const Vec3& p) { return obstacle.distance(p); });
}

TrajectoryRecorder::TrajectoryRecorder(int uavCount, double reachRadius, Obstacles obstacles)
    : reachRadius_(reachRadius),
      obstacles_(std::move(obstacles)),
      metrics_(static_cast<std::size_t>(uavCount)),
      lastDirection_(Points::Zero(uavCount, 3)) {}

void TrajectoryRecorder::start(const Points& positions, const Points& goals) {
  for (Index i = 0; i < static_cast<Index>(metrics_.size()); ++i) {
    auto& m = metrics_[static_cast<std::size_t>(i)];
    if ((positions.row(i) - goals.row(i)).norm() <= reachRadius_) m.reached = true;
    for (const Obstacle& o : obstacles_)
      m.minClearance = std::min(m.minClearance, o.distance(positions.row(i).transpose()));
  }
}

void TrajectoryRecorder::record(const Points& before, const Points& after, const Points& goals,
                                const std::vector<int>* collisionsPerUav) {
  const auto n = static_cast<Index>(metrics_.size());
  SWARMTRACK_CHECK(before.rows() == n && after.rows() == n && goals.rows() == n,
                   "TrajectoryRecorder: wrong number of UAVs");
  ++recorded_;
  for (Index i = 0; i < n; ++i) {
    auto& m = metrics_[static_cast<std::size_t>(i)];
    const Vec3 a = before.row(i).transpose();
    const Vec3 b = after.row(i).transpose();
    const Vec3 move = b - a;
    const double length = move.norm();
    m.pathLength += length;
    if (length > 0.0) {
      const Vec3 direction = move / length;
      const Vec3 last = lastDirection_.row(i).transpose();
      if (last.squaredNorm() > 0.0) {
        const double turn = std::acos(std::clamp(last.dot(direction), -1.0, 1.0)) * 180.0 / std::numbers::pi;
        m.turnSum += turn;
        m.turnMax = std::max(m.turnMax, turn);
        if (turn >= 90.0 - 1e-9) ++m.sharpTurns;
      }
      lastDirection_.row(i) = direction.transpose();
      for (const Obstacle& o : obstacles_) {
        const double clearance = segmentObstacleDistance(a, b, o);
        m.minClearance = std::min(m.minClearance, clearance);
        if (clearance <= 1e-9) ++m.obstacleCrossings;
      }
    }
    if (collisionsPerUav != nullptr) m.collisions += (*collisionsPerUav)[static_cast<std::size_t>(i)];
    if (!m.reached) {
      m.steps = recorded_;
      if ((b - goals.row(i).transpose()).norm() <= reachRadius_) m.reached = true;
    }
  }
}

void TrajectoryRecorder::setBalanceEvents(const std::vector<int>& events) {
  for (std::size_t i = 0; i < metrics_.size() && i < events.size(); ++i) metrics_[i].balanceEvents = events[i];
}

}  // namespace swarmtrack
