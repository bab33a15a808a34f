#pragma once
// Cell list (spatial hashing) for fixed-radius neighbour queries: O(N) build,
// O(1) expected query at fixed density, no all-pairs loop.
//
// Cells are cubes of side `cellSize`; each occupied cell maps into one of
// 2^k >= 2N buckets (spatial hashing, Teschner et al., "Optimized spatial
// hashing for collision detection of deformable objects", VMV 2003). The map
// keeps locality: the bucket is the Morton interleave of the low bits of the
// cell's coordinates (relative to the points' lowest cell), with bits given
// to each axis by the points' extent along it, so nearby cells sit in nearby
// buckets and the few cells of one query, and the queries of nearby points,
// read nearby memory (a multiplicative hash scattered them: at 10^6 points
// every cell visit was a cache miss). Points are counting-sorted by bucket
// into structure-of-arrays copies.
// A bucket may hold several cells; each stored point keeps its packed cell
// key, so a query only reports points of the cells it visits and never
// reports a point twice (for radii below 2^20 cells). Storage is reused:
// after the first build for N points, rebuilding for <= N allocates nothing.

#include "swarmtrack/core/types.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace swarmtrack {

class CellList {
 public:
  /// Sorts `points` (N x 3, finite) into cells of side `cellSize` (> 0, m).
  /// Throws InternalError on a non-positive cell size or a non-finite point.
  void build(const Points& points, double cellSize);

  [[nodiscard]] double cellSize() const { return cellSize_; }
  [[nodiscard]] Index size() const { return static_cast<Index>(order_.size()); }

  /// Calls f(j, dx, dy, dz, d2) for every point j with |p_j - p|^2 <= radius^2,
  /// where (dx, dy, dz) = p - p_j and d2 its squared norm. Any radius works;
  /// radius <= cellSize / 2 visits at most 8 cells, radius <= cellSize at
  /// most 27. Order: deterministic (by
  /// bucket, then by index).
  template <class F>
  void forEachNear(const Vec3& p, double radius, F&& f) const {
    if (order_.empty()) return;
    const double r2 = radius * radius;
    const std::int64_t x0 = cellCoordinate(p.x() - radius), x1 = cellCoordinate(p.x() + radius);
    const std::int64_t y0 = cellCoordinate(p.y() - radius), y1 = cellCoordinate(p.y() + radius);
    const std::int64_t z0 = cellCoordinate(p.z() - radius), z1 = cellCoordinate(p.z() + radius);
    const std::uint32_t* start = bucketStart_.data();
    const std::uint64_t* keys = cellKey_.data();
    for (std::int64_t cx = x0; cx <= x1; ++cx) {
      const std::uint64_t bx = spread(0, cx);
      for (std::int64_t cy = y0; cy <= y1; ++cy) {
        const std::uint64_t bxy = bx | spread(1, cy);
        for (std::int64_t cz = z0; cz <= z1; ++cz) {
          const std::uint64_t key = cellKey(cx, cy, cz);
          const std::uint64_t bucket = bxy | spread(2, cz);
          const std::uint32_t end = start[bucket + 1];
          for (std::uint32_t k = start[bucket]; k < end; ++k) {
            if (keys[k] != key) continue;
            const double dx = p.x() - x_[k];
            const double dy = p.y() - y_[k];
            const double dz = p.z() - z_[k];
            const double d2 = dx * dx + dy * dy + dz * dz;
            if (d2 <= r2) f(order_[k], dx, dy, dz, d2);
          }
        }
      }
    }
  }

  /// As forEachNear around point i of the last build, without i itself.
  template <class F>
  void forEachNeighbour(Index i, double radius, F&& f) const {
    const auto k = rank_[static_cast<std::size_t>(i)];
    forEachNear(Vec3(x_[k], y_[k], z_[k]), radius, [&](Index j, double dx, double dy, double dz, double d2) {
      if (j != i) f(j, dx, dy, dz, d2);
    });
  }

  /// Every unordered pair {i, j} with distance <= radius, once, as f(i, j, d2) with i < j.
  /// The point stored at `slot` (0..size-1): storage order keeps nearby points together.
  [[nodiscard]] Index pointAt(std::size_t slot) const { return order_[slot]; }

  /// Calls f(i, p) for every point i at p, in storage order (nearby points one after another).
  template <class F>
  void forEachPoint(F&& f) const {
    for (std::size_t k = 0; k < order_.size(); ++k) f(order_[k], Vec3(x_[k], y_[k], z_[k]));
  }

  /// Queries run in storage order (nearby cells after one another: few cache misses).
  template <class F>
  void forEachPair(double radius, F&& f) const {
    for (std::size_t k = 0; k < order_.size(); ++k) {
      const Index i = order_[k];
      forEachNear(Vec3(x_[k], y_[k], z_[k]), radius, [&](Index j, double, double, double, double d2) {
        if (i < j) f(i, j, d2);
      });
    }
  }

  /// The neighbours of point i within radius, ascending (a convenience; the
  /// hot loops use forEachNeighbour).
  void neighbours(Index i, double radius, std::vector<Index>& out) const;

 private:
  [[nodiscard]] std::int64_t cellCoordinate(double v) const {
    // Clamped so that absurd coordinates cannot overflow the conversion.
    const double c = std::floor(v * inverseCellSize_);
    return static_cast<std::int64_t>(c < -kCellLimit ? -kCellLimit : (c > kCellLimit ? kCellLimit : c));
  }
  /// The cell's three coordinates packed into 21 bits each (cells are
  /// distinct up to 2^21 cells per axis; beyond that two cells may share a
  /// key, which only adds candidates the distance test then rejects).
  static std::uint64_t cellKey(std::int64_t cx, std::int64_t cy, std::int64_t cz) {
    constexpr std::uint64_t kMask = (std::uint64_t{1} << 21) - 1;
    return (static_cast<std::uint64_t>(cx) & kMask) | (static_cast<std::uint64_t>(cy) & kMask) << 21 |
           (static_cast<std::uint64_t>(cz) & kMask) << 42;
  }
  /// Axis a's part of a cell's bucket: the Morton bits of its coordinate c (wrapped).
  [[nodiscard]] std::uint64_t spread(int a, std::int64_t c) const {
    const auto k = static_cast<std::size_t>(a);
    return spread_[k][static_cast<std::uint64_t>(c - low_[k]) & spreadMask_[k]];
  }
  /// The bucket of cell (cx, cy, cz): its Morton position, wrapped per axis.
  [[nodiscard]] std::uint64_t bucketOf(std::int64_t cx, std::int64_t cy, std::int64_t cz) const {
    return spread(0, cx) | spread(1, cy) | spread(2, cz);
  }
  /// Chooses the bits per axis from the points' cell extent and fills the spread tables.
  void chooseBucketBits(const std::int64_t low[3], const std::int64_t high[3], int bits);

  static constexpr double kCellLimit = 1e15;
  static constexpr int kSpreadBits = 16;  ///< per axis at most

  double cellSize_ = 1.0;
  double inverseCellSize_ = 1.0;
  std::int64_t low_[3] = {0, 0, 0};  ///< the points' lowest cell per axis
  /// Per axis: the low bits of a relative cell coordinate (those under
  /// spreadMask_) at their bucket-bit positions.
  std::vector<std::uint64_t> spread_[3];
  std::uint64_t spreadMask_[3] = {0, 0, 0};
  std::vector<std::uint32_t> bucketStart_;    ///< bucket b holds sorted slots [start[b], start[b+1])
  std::vector<Index> order_;                  ///< slot -> point index
  std::vector<std::uint32_t> rank_;           ///< point index -> slot
  std::vector<double> x_, y_, z_;             ///< coordinates by slot (SoA)
  std::vector<std::uint64_t> cellKey_;        ///< packed cell coordinates by slot
  std::vector<std::uint64_t> bucketOfPoint_;  ///< scratch of the build, by point index
};

}  // namespace swarmtrack
