#include "swarmtrack/world/cell_list.hpp"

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
  shift_ = 64 - std::countr_zero(buckets);

  bucketStart_.assign(buckets + 1, 0);
  order_.resize(n);
  rank_.resize(n);
  x_.resize(n);
  y_.resize(n);
  z_.resize(n);
  cellKey_.resize(n);
  bucketOfPoint_.resize(n);

  const double* px = points.col(0).data();
  const double* py = points.col(1).data();
  const double* pz = points.col(2).data();
  for (std::size_t i = 0; i < n; ++i) {
    SWARMTRACK_CHECK(std::isfinite(px[i]) && std::isfinite(py[i]) && std::isfinite(pz[i]),
                     "CellList: point " + std::to_string(i) + " is not finite");
    const std::uint64_t b = bucketOfKey(cellKey(cellCoordinate(px[i]), cellCoordinate(py[i]), cellCoordinate(pz[i])));
    bucketOfPoint_[i] = b;
    ++bucketStart_[b + 1];
  }
  for (std::uint64_t b = 0; b < buckets; ++b) bucketStart_[b + 1] += bucketStart_[b];
  // Counting sort, stable by index. bucketStart_[b] is used as the fill
  // cursor of bucket b and ends at the start of bucket b + 1; shift back after.
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t slot = bucketStart_[bucketOfPoint_[i]]++;
    order_[slot] = static_cast<Index>(i);
    rank_[i] = slot;
    x_[slot] = px[i];
    y_[slot] = py[i];
    z_[slot] = pz[i];
    cellKey_[slot] = cellKey(cellCoordinate(px[i]), cellCoordinate(py[i]), cellCoordinate(pz[i]));
  }
  for (std::uint64_t b = buckets; b > 0; --b) bucketStart_[b] = bucketStart_[b - 1];
  bucketStart_[0] = 0;
}

void CellList::neighbours(Index i, double radius, std::vector<Index>& out) const {
  out.clear();
  forEachNeighbour(i, radius, [&](Index j, double, double, double, double) { out.push_back(j); });
  std::sort(out.begin(), out.end());
}

}  // namespace swarmtrack
