#include "swarmtrack/world/cell_list.hpp"

#include "swarmtrack/core/bounds.hpp"
#include "swarmtrack/core/check.hpp"

#include <algorithm>
#include <bit>
#include <string>

namespace swarmtrack {

void CellList::build(const Points& points, double cellSize) {
  SWARMTRACK_CHECK(cellSize > 0.0 && std::isfinite(cellSize),
                   "CellList: cell size must be positive and finite, got " + std::to_string(cellSize));
  const auto n = static_cast<std::size_t>(points.rows());
  SWARMTRACK_CHECK(n <= std::size_t{0xffffffffU} / 4, "CellList: too many points");
  cellSize_ = cellSize;
  inverseCellSize_ = 1.0 / cellSize;
  // 2^k >= 2N buckets (at least 64): few cells share a bucket.
  const std::uint64_t buckets = std::max<std::uint64_t>(64, std::bit_ceil(static_cast<std::uint64_t>(2 * n)));

  bucketStart_.assign(buckets + 1, 0);
  order_.resize(n);
  rank_.resize(n);
  x_.resize(n);
  y_.resize(n);
  z_.resize(n);
  cellKey_.resize(n);
  bucketOfPoint_.resize(n);
  keyOfPoint_.resize(n);

  const double* p[3] = {points.col(0).data(), points.col(1).data(), points.col(2).data()};
  // The lowest and highest cells are those of the lowest and highest
  // coordinates (the cell of a coordinate never decreases with it).
  double low[3] = {0.0, 0.0, 0.0};
  double high[3] = {0.0, 0.0, 0.0};
  if (n > 0 && !boundingBox(p[0], p[1], p[2], n, low, high)) {
    for (std::size_t i = 0; i < n; ++i) {
      SWARMTRACK_CHECK(std::isfinite(p[0][i]) && std::isfinite(p[1][i]) && std::isfinite(p[2][i]),
                       "CellList: point " + std::to_string(i) + " is not finite");
    }
  }
  const std::int64_t lowCell[3] = {cellCoordinate(low[0]), cellCoordinate(low[1]), cellCoordinate(low[2])};
  const std::int64_t highCell[3] = {cellCoordinate(high[0]), cellCoordinate(high[1]), cellCoordinate(high[2])};
  chooseBucketBits(lowCell, highCell, std::countr_zero(buckets));
  placePoints(p, n, buckets);
}

// Each point's bucket and cell key (on the OpenMP threads for many points:
// each point's own values), then a counting sort, stable by index: counts,
// their running sums (bucket b's end), and the points from the last to the
// first, each at the slot before its bucket's end, which leaves each
// bucketStart_[b] at the bucket's start with no pass to shift them back.
void CellList::placePoints(const double* const p[3], std::size_t n, std::uint64_t buckets) {
  constexpr std::size_t kThreadedFrom = 1U << 15;
  const auto points = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (n >= kThreadedFrom)
  for (std::ptrdiff_t k = 0; k < points; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const std::int64_t cx = cellCoordinate(p[0][i]), cy = cellCoordinate(p[1][i]), cz = cellCoordinate(p[2][i]);
    bucketOfPoint_[i] = bucketOf(cx, cy, cz);
    keyOfPoint_[i] = cellKey(cx, cy, cz);
  }
  std::uint32_t* start = bucketStart_.data();
  for (std::size_t i = 0; i < n; ++i) ++start[bucketOfPoint_[i]];
  for (std::uint64_t b = 1; b < buckets; ++b) start[b] += start[b - 1];
  start[buckets] = static_cast<std::uint32_t>(n);
  for (std::size_t i = n; i-- > 0;) {
    const std::uint32_t slot = --start[bucketOfPoint_[i]];
    order_[slot] = static_cast<Index>(i);
    rank_[i] = slot;
    x_[slot] = p[0][i];
    y_[slot] = p[1][i];
    z_[slot] = p[2][i];
    cellKey_[slot] = keyOfPoint_[i];
  }
}

// Bits go to the axes round-robin from the lowest bucket bit up, each axis
// taking no more than its extent needs (so a flat swarm gives its few
// vertical cells few bits) and at most kSpreadBits.
void CellList::chooseBucketBits(const std::int64_t low[3], const std::int64_t high[3], int bits) {
  int need[3];
  for (int a = 0; a < 3; ++a) {
    low_[a] = low[a];
    const auto extent = static_cast<std::uint64_t>(high[a] - low[a]) + 1;
    need[a] = std::min<int>(static_cast<int>(kSpreadBits), static_cast<int>(std::bit_width(extent - 1)));
  }
  int given[3] = {0, 0, 0};
  std::uint64_t position[3][kSpreadBits] = {};
  for (int bit = 0, a = 0, idle = 0; bit < bits && idle < 3; a = (a + 1) % 3) {
    if (given[a] >= need[a]) {
      ++idle;
      continue;
    }
    idle = 0;
    position[a][given[a]++] = static_cast<std::uint64_t>(bit++);
  }
  // An axis wider than its bits wraps around: its far cells share buckets.
  for (int a = 0; a < 3; ++a) {
    std::vector<std::uint64_t>& table = spread_[a];
    spreadMask_[a] = (std::uint64_t{1} << given[a]) - 1;
    table.resize(std::size_t{1} << given[a]);
    for (std::uint64_t v = 0; v <= spreadMask_[a]; ++v) {
      std::uint64_t spread = 0;
      for (int k = 0; k < given[a]; ++k) spread |= ((v >> k) & 1U) << position[a][k];
      table[v] = spread;
    }
  }
}

void CellList::neighbours(Index i, double radius, std::vector<Index>& out) const {
  out.clear();
  forEachNeighbour(i, radius, [&](Index j, double, double, double, double) { out.push_back(j); });
  std::sort(out.begin(), out.end());
}

}  // namespace swarmtrack
