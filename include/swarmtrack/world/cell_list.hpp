#pragma once
// Cell list (spatial hashing) for fixed-radius neighbour queries: O(N) build,
// O(1) expected query at fixed density, no all-pairs loop.
//
// Cells are cubes of side `cellSize`; each occupied cell hashes into one of
// 2^k >= 2N buckets (Teschner et al., "Optimized spatial hashing for collision
// detection of deformable objects", VMV 2003). Points are counting-sorted by
// bucket into structure-of-arrays copies, so a query reads contiguous memory.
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
    for (std::int64_t cx = x0; cx <= x1; ++cx) {
      for (std::int64_t cy = y0; cy <= y1; ++cy) {
        for (std::int64_t cz = z0; cz <= z1; ++cz) {
          const std::uint64_t key = cellKey(cx, cy, cz);
          const std::uint64_t bucket = bucketOfKey(key);
          const std::uint32_t end = bucketStart_[bucket + 1];
          for (std::uint32_t k = bucketStart_[bucket]; k < end; ++k) {
            if (cellKey_[k] != key) continue;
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
  template <class F>
  void forEachPair(double radius, F&& f) const {
    for (Index i = 0; i < size(); ++i) {
      forEachNeighbour(i, radius, [&](Index j, double, double, double, double d2) {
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
  [[nodiscard]] std::uint64_t bucketOfKey(std::uint64_t key) const {
    return (key * 0x9e3779b97f4a7c15ULL) >> shift_;  // Fibonacci hashing: the high bits are well mixed
  }

  static constexpr double kCellLimit = 1e15;

  double cellSize_ = 1.0;
  double inverseCellSize_ = 1.0;
  int shift_ = 63;                            ///< 64 - log2(bucket count)
  std::vector<std::uint32_t> bucketStart_;    ///< bucket b holds sorted slots [start[b], start[b+1])
  std::vector<Index> order_;                  ///< slot -> point index
  std::vector<std::uint32_t> rank_;           ///< point index -> slot
  std::vector<double> x_, y_, z_;             ///< coordinates by slot (SoA)
  std::vector<std::uint64_t> cellKey_;        ///< packed cell coordinates by slot
  std::vector<std::uint64_t> bucketOfPoint_;  ///< scratch of the build, by point index
};

}  // namespace swarmtrack
