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

#include <algorithm>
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
    const Index* order = order_.data();
    forEachSlotNear(p, radius,
                    [&](std::uint32_t k, double dx, double dy, double dz, double d2) { f(order[k], dx, dy, dz, d2); });
  }

  /// As forEachNear, with the slot k of each point found (pointAt(k) is its index).
  template <class F>
  void forEachSlotNear(const Vec3& p, double radius, F&& f) const {
    if (order_.empty()) return;
    const double r2 = radius * radius;
    const std::int64_t x0 = cellCoordinate(p.x() - radius), x1 = cellCoordinate(p.x() + radius);
    const std::int64_t y0 = cellCoordinate(p.y() - radius), y1 = cellCoordinate(p.y() + radius);
    const std::int64_t z0 = cellCoordinate(p.z() - radius), z1 = cellCoordinate(p.z() + radius);
    const View v = view();
    for (std::int64_t cx = x0; cx <= x1; ++cx) {
      const std::uint64_t bx = v.spreadOf(0, cx);
      for (std::int64_t cy = y0; cy <= y1; ++cy) {
        const std::uint64_t bxy = bx | v.spreadOf(1, cy);
        for (std::int64_t cz = z0; cz <= z1; ++cz) {
          scanCell(v, bxy | v.spreadOf(2, cz), cellKey(cx, cy, cz), 0, p, r2, f);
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

  /// Calls f(j, dx, dy, dz, d2) (as forEachNear) for the points j within radius of the point stored at
  /// `slot` whose pair with it this slot owns: j's cell comes after the
  /// point's own cell in (x, y, z) order, or is that cell and j is stored
  /// after it. Each of two points within radius lies in the other's query
  /// box, and of two opposite cell offsets exactly one comes after, so every
  /// pair is owned by exactly one of its points: a pass over all slots, in
  /// any order or split, sees each pair once at about half the cost of
  /// querying every point.
  template <class F>
  void forEachOwnedPair(std::size_t slot, double radius, F&& f) const {
    const Vec3 p(x_[slot], y_[slot], z_[slot]);
    const double r2 = radius * radius;
    const std::int64_t ox = cellCoordinate(p.x()), oy = cellCoordinate(p.y()), oz = cellCoordinate(p.z());
    const std::int64_t x1 = cellCoordinate(p.x() + radius);
    const std::int64_t y0 = cellCoordinate(p.y() - radius), y1 = cellCoordinate(p.y() + radius);
    const std::int64_t z0 = cellCoordinate(p.z() - radius), z1 = cellCoordinate(p.z() + radius);
    const Index* order = order_.data();
    const auto found = [&](std::uint32_t k, double dx, double dy, double dz, double d2) {
      f(order[k], dx, dy, dz, d2);
    };
    const View v = view();
    // The own cell first (the points stored after this one), then the later
    // cells of its column, row and plane.
    scanCell(v, v.spreadOf(0, ox) | v.spreadOf(1, oy) | v.spreadOf(2, oz), cellKey(ox, oy, oz),
             static_cast<std::uint32_t>(slot + 1), p, r2, found);
    for (std::int64_t cx = ox; cx <= x1; ++cx) {
      const std::uint64_t bx = v.spreadOf(0, cx);
      for (std::int64_t cy = cx == ox ? oy : y0; cy <= y1; ++cy) {
        const std::uint64_t bxy = bx | v.spreadOf(1, cy);
        for (std::int64_t cz = cx == ox && cy == oy ? oz + 1 : z0; cz <= z1; ++cz) {
          scanCell(v, bxy | v.spreadOf(2, cz), cellKey(cx, cy, cz), 0, p, r2, found);
        }
      }
    }
  }

  /// The point stored at `slot` (0..size-1): storage order keeps nearby points together.
  [[nodiscard]] Index pointAt(std::size_t slot) const { return order_[slot]; }
  /// The position of the point stored at `slot`.
  [[nodiscard]] Vec3 positionAt(std::size_t slot) const { return Vec3(x_[slot], y_[slot], z_[slot]); }

  /// Calls f(i, p) for every point i at p, in storage order (nearby points one after another).
  template <class F>
  void forEachPoint(F&& f) const {
    for (std::size_t k = 0; k < order_.size(); ++k) f(order_[k], Vec3(x_[k], y_[k], z_[k]));
  }

  /// Every unordered pair {i, j} with distance <= radius, once, as f(i, j, d2) with i < j.
  template <class F>
  void forEachPair(double radius, F&& f) const {
    for (std::size_t k = 0; k < order_.size(); ++k) {
      const Index i = order_[k];
      forEachOwnedPair(k, radius,
                       [&](Index j, double, double, double, double d2) { i < j ? f(i, j, d2) : f(j, i, d2); });
    }
  }

  /// The neighbours of point i within radius, ascending (a convenience; the
  /// hot loops use forEachNeighbour).
  void neighbours(Index i, double radius, std::vector<Index>& out) const;

 private:
  [[nodiscard]] std::int64_t cellCoordinate(double v) const {
    // Clamped so that absurd coordinates cannot overflow the conversion; the
    // bounds are integers, so clamping before the floor gives what clamping
    // after it does. Truncation and a correction are exact below 2^53 and
    // cost a third of the libm-free floor GCC emits without SSE4.1.
    double c = v * inverseCellSize_;
    c = c < -kCellLimit ? -kCellLimit : (c > kCellLimit ? kCellLimit : c);
    const auto t = static_cast<std::int64_t>(c);
    return t - (c < static_cast<double>(t) ? 1 : 0);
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
  /// The arrays a query reads, as raw pointers copied at its start: a
  /// callback's stores (a push_back) then cannot make the compiler reload
  /// every member for every cell visited.
  struct View {
    const std::uint64_t* spread[3];
    std::uint64_t mask[3];
    std::int64_t low[3];
    const std::uint32_t* start;
    const std::uint64_t* keys;
    const double* x;
    const double* y;
    const double* z;
    /// As CellList::spread.
    [[nodiscard]] std::uint64_t spreadOf(int a, std::int64_t c) const {
      const auto k = static_cast<std::size_t>(a);
      return spread[k][static_cast<std::uint64_t>(c - low[k]) & mask[k]];
    }
  };
  [[nodiscard]] View view() const {
    return View{{spread_[0].data(), spread_[1].data(), spread_[2].data()},
                {spreadMask_[0], spreadMask_[1], spreadMask_[2]},
                {low_[0], low_[1], low_[2]},
                bucketStart_.data(),
                cellKey_.data(),
                x_.data(),
                y_.data(),
                z_.data()};
  }

  /// Calls f(k, dx, dy, dz, d2) for the slots k >= `from` of `bucket` whose
  /// point is in the cell `key` and within sqrt(r2) of p.
  template <class F>
  static void scanCell(const View& v, std::uint64_t bucket, std::uint64_t key, std::uint32_t from, const Vec3& p,
                       double r2, F&& f) {
    const std::uint32_t end = v.start[bucket + 1];
    for (std::uint32_t k = std::max(from, v.start[bucket]); k < end; ++k) {
      if (v.keys[k] != key) continue;
      const double dx = p.x() - v.x[k];
      const double dy = p.y() - v.y[k];
      const double dz = p.z() - v.z[k];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 <= r2) f(k, dx, dy, dz, d2);
    }
  }

  /// Sorts the points (columns p, n of them) into the buckets.
  void placePoints(const double* const p[3], std::size_t n, std::uint64_t buckets);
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
  std::vector<std::uint64_t> keyOfPoint_;     ///< scratch of the build, by point index
};

}  // namespace swarmtrack
