#pragma once
// Buildings of any shape behind one interface: an axis-aligned box (the
// original kind, computed exactly as Box does so box-only runs are
// unchanged), a prism (a simple polygon footprint, convex or not, extruded
// from base to top) and a vertical cylinder. Each kind answers the nearest
// point, the (signed) distance, the inside test, a segment test and the
// direction out (docs/buildings.md). Obstacles is the world's set of them
// with a 2-D grid over their footprints, so that a query near one point
// visits only the buildings near it, in index order.

#include "swarmtrack/core/types.hpp"
#include "swarmtrack/world/box.hpp"

#include <Eigen/Core>

#include <initializer_list>
#include <vector>

namespace swarmtrack {

using Vec2 = Eigen::Vector2d;

enum class ObstacleKind { kBox, kPrism, kCylinder };

/// Distance from an obstacle to x and the unit vector pointing from the
/// obstacle out towards x. Inside or on the surface (distance 0): out through
/// the nearest part of the surface; `fallback` when that has no direction.
struct Proximity {
  double distance = 0.0;
  Vec3 away = Vec3::Zero();
};

class Obstacle {
 public:
  Obstacle() = default;
  /// The box itself (every query is Box's own arithmetic).
  static Obstacle box(const Box& box);
  /// A prism over a simple polygon (either winding; a repeated closing vertex
  /// is dropped), from height `base` to `top`, m. Kept counter-clockwise.
  static Obstacle prism(std::vector<Vec2> footprint, double base, double top);
  /// A vertical cylinder of `radius` around `centre`, from `base` to `top`, m.
  static Obstacle cylinder(const Vec2& centre, double radius, double base, double top);

  [[nodiscard]] ObstacleKind kind() const { return kind_; }
  /// The axis-aligned bounding box (for a box: the box).
  [[nodiscard]] const Box& bounds() const { return bounds_; }
  [[nodiscard]] const std::vector<Vec2>& footprint() const { return footprint_; }  ///< prism, counter-clockwise
  [[nodiscard]] const Vec2& centre() const { return centre_; }                     ///< cylinder
  [[nodiscard]] double radius() const { return radius_; }                          ///< cylinder, m
  [[nodiscard]] double base() const { return bounds_.min.z(); }                    ///< m
  [[nodiscard]] double top() const { return bounds_.max.z(); }                     ///< m

  /// The point of the solid nearest to p (p itself when inside).
  [[nodiscard]] Vec3 nearestPoint(const Vec3& p) const;
  /// Euclidean distance from p to the solid; 0 on the surface and inside.
  [[nodiscard]] double distance(const Vec3& p) const;
  [[nodiscard]] double squaredDistance(const Vec3& p) const;
  /// Distance outside, minus the depth to the nearest surface point inside.
  [[nodiscard]] double signedDistance(const Vec3& p) const;
  /// True when p is in the closed solid.
  [[nodiscard]] bool contains(const Vec3& p) const;
  /// True when the segment [a, b] meets the closed solid.
  [[nodiscard]] bool intersectsSegment(const Vec3& a, const Vec3& b) const;
  /// The nearest point of the surface (for a point outside: nearestPoint).
  [[nodiscard]] Vec3 nearestSurfacePoint(const Vec3& p) const;
  /// Distance and the direction out (for a box: planning::boxProximity's rule).
  [[nodiscard]] Proximity proximity(const Vec3& p, const Vec3& fallback) const;

 private:
  /// Footprint (2-D) queries: inside, nearest boundary point and its outward normal.
  [[nodiscard]] bool insideFootprint(const Vec2& q) const;
  [[nodiscard]] Vec2 nearestBoundary(const Vec2& q, Vec2& normal) const;
  [[nodiscard]] bool footprintMeetsSegment(const Vec2& a, const Vec2& b) const;

  ObstacleKind kind_ = ObstacleKind::kBox;
  Box bounds_;
  std::vector<Vec2> footprint_;
  Vec2 centre_ = Vec2::Zero();
  double radius_ = 0.0;
};

/// The world's obstacles and a 2-D grid over their bounding boxes.
class Obstacles {
 public:
  Obstacles() = default;
  Obstacles(std::vector<Obstacle> items);  // NOLINT(google-explicit-constructor): a list of obstacles is one
  /// Boxes only (the original world): each box as Obstacle::box.
  Obstacles(const std::vector<Box>& boxes);  // NOLINT(google-explicit-constructor)
  Obstacles(std::initializer_list<Box> boxes) : Obstacles(std::vector<Box>(boxes)) {}

  [[nodiscard]] const std::vector<Obstacle>& items() const { return items_; }
  [[nodiscard]] std::size_t size() const { return items_.size(); }
  [[nodiscard]] bool empty() const { return items_.empty(); }
  [[nodiscard]] const Obstacle& operator[](std::size_t k) const { return items_[k]; }
  [[nodiscard]] auto begin() const { return items_.begin(); }
  [[nodiscard]] auto end() const { return items_.end(); }
  /// True when every obstacle is a box.
  [[nodiscard]] bool boxesOnly() const { return boxesOnly_; }

  /// Calls f(obstacle) for every obstacle whose bounding box may come within
  /// `radius` of the axis-aligned region [lo, hi] (horizontally; a superset),
  /// in increasing index order. With few obstacles: all of them.
  template <class F>
  void forEachNear(const Vec3& lo, const Vec3& hi, double radius, F&& f) const {
    if (grid_.empty()) {
      for (const Obstacle& o : items_) f(o);
      return;
    }
    std::vector<int>& found = acquire();  // one buffer per nesting level of this thread
    candidates(lo, hi, radius, found);
    for (const int k : found) f(items_[static_cast<std::size_t>(k)]);
    release();
  }
  template <class F>
  void forEachNear(const Vec3& p, double radius, F&& f) const {
    forEachNear(p, p, radius, f);
  }

 private:
  /// Sorted, distinct indices from the grid cells the region meets.
  void candidates(const Vec3& lo, const Vec3& hi, double radius, std::vector<int>& found) const;
  static std::vector<int>& acquire();
  static void release();

  std::vector<Obstacle> items_;
  bool boxesOnly_ = true;
  Vec2 origin_ = Vec2::Zero();  ///< grid corner, m
  double cell_ = 1.0;           ///< grid cell side, m
  int nx_ = 0;
  int ny_ = 0;
  std::vector<std::vector<int>> grid_;  ///< obstacle indices per cell (empty: no grid)
};

}  // namespace swarmtrack
