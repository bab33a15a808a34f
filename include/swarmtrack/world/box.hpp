#pragma once
// Axis-aligned box obstacles (buildings); a point obstacle is a zero-size box.

#include "swarmtrack/core/types.hpp"

#include <algorithm>
#include <utility>

namespace swarmtrack {

struct Box {
  Vec3 min = Vec3::Zero();  ///< lower corner, m
  Vec3 max = Vec3::Zero();  ///< upper corner, m

  static Box point(const Vec3& p) { return Box{p, p}; }

  /// The point of the box nearest to p (p itself when inside).
  [[nodiscard]] Vec3 nearestPoint(const Vec3& p) const { return p.cwiseMax(min).cwiseMin(max); }
  /// Euclidean distance from p to the box; 0 on the surface and inside.
  [[nodiscard]] double distance(const Vec3& p) const { return (p - nearestPoint(p)).norm(); }
  /// Squared distance (no square root).
  [[nodiscard]] double squaredDistance(const Vec3& p) const { return (p - nearestPoint(p)).squaredNorm(); }
  /// True when p is in the closed box (a zero-size box contains only its point).
  [[nodiscard]] bool contains(const Vec3& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  /// True when p is strictly inside (not on the surface).
  [[nodiscard]] bool containsStrictly(const Vec3& p) const {
    return (p.array() > min.array()).all() && (p.array() < max.array()).all();
  }
  /// True when the segment [a, b] meets the closed box (slab test).
  [[nodiscard]] bool intersectsSegment(const Vec3& a, const Vec3& b) const {
    const Vec3 d = b - a;
    double t0 = 0.0;
    double t1 = 1.0;
    for (int k = 0; k < 3; ++k) {
      if (d[k] == 0.0) {
        if (a[k] < min[k] || a[k] > max[k]) return false;
        continue;
      }
      double ta = (min[k] - a[k]) / d[k];
      double tb = (max[k] - a[k]) / d[k];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (t0 > t1) return false;
    }
    return true;
  }
  [[nodiscard]] Vec3 center() const { return 0.5 * (min + max); }
  [[nodiscard]] Vec3 size() const { return max - min; }
};

}  // namespace swarmtrack
