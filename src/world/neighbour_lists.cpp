#include "swarmtrack/world/neighbour_lists.hpp"

#include "swarmtrack/core/check.hpp"
#include "swarmtrack/core/cpu_clones.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>

namespace swarmtrack {

namespace {

// Squared distances from (xi, yi, zi) to the `count` points (x, y, z), into
// `row`, and how many are <= r2 (vectorised; the clones only widen it: the
// same IEEE operations, no contraction, so the same values as the cell list
// computes).
SWARMTRACK_CPU_CLONES std::size_t squaredDistances(double xi, double yi, double zi, const double* x, const double* y,
                                                   const double* z, std::size_t count, double r2, double* row) {
  std::size_t within = 0;
  for (std::size_t j = 0; j < count; ++j) {
    const double dx = xi - x[j];
    const double dy = yi - y[j];
    const double dz = zi - z[j];
    row[j] = dx * dx + dy * dy + dz * dz;
    within += row[j] <= r2 ? 1 : 0;
  }
  return within;
}

}  // namespace

// Each pair within the radius is found once, by the point that owns it
// (CellList::forEachOwnedPair: about half the cells and candidates of a
// query per point), in blocks of the cell list's storage order (nearby
// points one after another: the cells a query reads are mostly in cache), a
// fixed number whatever the threads. Both entries of every pair then go to
// their lists, which are sorted by index: the lists a query per point gives.
void NeighbourLists::buildFromCellsInBlocks(std::size_t n, double radius) {
  constexpr std::size_t kBlocks = 16;
  blocks_.resize(kBlocks);
  const bool threaded = n >= kBlockLimit;
#pragma omp parallel for schedule(dynamic, 1) if (threaded)
  for (std::ptrdiff_t b = 0; b < static_cast<std::ptrdiff_t>(kBlocks); ++b) {
    const auto block = static_cast<std::size_t>(b);
    findOwnedPairs(n * block / kBlocks, n * (block + 1) / kBlocks, radius, blocks_[block]);
  }
  scatterPairs(n);
#pragma omp parallel for schedule(static) if (threaded)
  for (std::ptrdiff_t b = 0; b < static_cast<std::ptrdiff_t>(kBlocks); ++b) {
    const auto block = static_cast<std::size_t>(b);
    for (std::size_t i = n * block / kBlocks; i < n * (block + 1) / kBlocks; ++i) {
      if (start_[i + 1] - start_[i] > 1) sortList(start_[i], start_[i + 1], blocks_[block]);
    }
  }
}

// The pairs the slots [first, last) own, as (owner, j, p_owner - p_j, d2).
void NeighbourLists::findOwnedPairs(std::size_t first, std::size_t last, double radius, Block& out) {
  out.clear();
  for (std::size_t slot = first; slot < last; ++slot) {
    const Index i = cells_.pointAt(slot);
    cells_.forEachOwnedPair(slot, radius, [&](Index j, double dx, double dy, double dz, double d2) {
      out.owner.push_back(i), out.index.push_back(j);
      out.dx.push_back(dx), out.dy.push_back(dy), out.dz.push_back(dz), out.d2.push_back(d2);
    });
  }
}

// Counts per point, start_, then both entries of each pair at the lists'
// cursors. The reverse entry's deltas are 0 - d: exactly p_j - p_i (also
// +0 for equal coordinates, where -d would give -0), the same squares.
void NeighbourLists::scatterPairs(std::size_t n) {
  std::fill(start_.begin(), start_.end(), 0U);
  for (const Block& block : blocks_) {
    for (std::size_t p = 0; p < block.owner.size(); ++p) {
      ++start_[static_cast<std::size_t>(block.owner[p]) + 1];
      ++start_[static_cast<std::size_t>(block.index[p]) + 1];
    }
  }
  for (std::size_t i = 0; i < n; ++i) start_[i + 1] += start_[i];
  const std::size_t entries = start_[n];
  index_.resize(entries), dx_.resize(entries), dy_.resize(entries), dz_.resize(entries), d2_.resize(entries);
  cursor_.assign(start_.begin(), start_.end() - 1);
  const auto put = [&](Index from, Index to, double dx, double dy, double dz, double d2) {
    const std::uint32_t e = cursor_[static_cast<std::size_t>(from)]++;
    index_[e] = to, dx_[e] = dx, dy_[e] = dy, dz_[e] = dz, d2_[e] = d2;
  };
  for (const Block& block : blocks_) {
    for (std::size_t p = 0; p < block.owner.size(); ++p) {
      const double dx = block.dx[p], dy = block.dy[p], dz = block.dz[p], d2 = block.d2[p];
      put(block.owner[p], block.index[p], dx, dy, dz, d2);
      put(block.index[p], block.owner[p], 0.0 - dx, 0.0 - dy, 0.0 - dz, d2);
    }
  }
}

// Entries [first, end) by index: an insertion sort for the short lists of a
// step (about one neighbour each at the paper's density: a call to std::sort
// cost more than the sort), a permutation for long ones.
void NeighbourLists::sortList(std::size_t first, std::size_t end, Block& scratch) {
  constexpr std::size_t kInsertionLimit = 16;
  if (end - first <= kInsertionLimit) {
    for (std::size_t a = first + 1; a < end; ++a) {
      const Index j = index_[a];
      const double x = dx_[a], y = dy_[a], z = dz_[a], w = d2_[a];
      std::size_t b = a;
      for (; b > first && index_[b - 1] > j; --b) {
        index_[b] = index_[b - 1], dx_[b] = dx_[b - 1], dy_[b] = dy_[b - 1], dz_[b] = dz_[b - 1];
        d2_[b] = d2_[b - 1];
      }
      index_[b] = j, dx_[b] = x, dy_[b] = y, dz_[b] = z, d2_[b] = w;
    }
    return;
  }
  std::vector<std::uint64_t>& permutation = scratch.permutation;
  permutation.clear();
  for (std::size_t e = first; e < end; ++e) {
    permutation.push_back(static_cast<std::uint64_t>(index_[e]) << 32 | (e - first));
  }
  std::sort(permutation.begin(), permutation.end());  // the indices are distinct: by index alone
  const auto permute = [&](auto& column, auto& sorted) {
    sorted.resize(permutation.size());
    for (std::size_t e = 0; e < permutation.size(); ++e) sorted[e] = column[first + (permutation[e] & 0xffffffffU)];
    std::copy(sorted.begin(), sorted.end(), column.begin() + static_cast<std::ptrdiff_t>(first));
  };
  permute(index_, scratch.sortedIndex);
  for (std::vector<double>* column : {&dx_, &dy_, &dz_, &d2_}) permute(*column, scratch.sortedValue);
}

// Each list's kept entries counted, their running sums, then each list
// copied (both passes on the threads from kBlockLimit points: each list its own).
void NeighbourLists::keepWithin(const NeighbourLists& wider, double radius) {
  SWARMTRACK_CHECK(radius > 0.0 && radius <= wider.radius_, "NeighbourLists: cutting to " + std::to_string(radius) +
                                                                " from lists of " + std::to_string(wider.radius_));
  const double r2 = radius * radius;
  const std::size_t n = wider.start_.empty() ? 0 : wider.start_.size() - 1;
  const auto points = static_cast<std::ptrdiff_t>(n);
  const bool threaded = n >= kBlockLimit;
  radius_ = radius;
  start_.resize(n + 1);
  start_[0] = 0;
#pragma omp parallel for schedule(static) if (threaded)
  for (std::ptrdiff_t p = 0; p < points; ++p) {
    const auto i = static_cast<std::size_t>(p);
    std::uint32_t kept = 0;
    for (std::uint32_t k = wider.start_[i]; k < wider.start_[i + 1]; ++k) kept += wider.d2_[k] <= r2 ? 1 : 0;
    start_[i + 1] = kept;
  }
  for (std::size_t i = 0; i < n; ++i) start_[i + 1] += start_[i];
  const std::size_t entries = start_[n];
  index_.resize(entries), dx_.resize(entries), dy_.resize(entries), dz_.resize(entries), d2_.resize(entries);
#pragma omp parallel for schedule(static) if (threaded)
  for (std::ptrdiff_t p = 0; p < points; ++p) {
    const auto i = static_cast<std::size_t>(p);
    std::uint32_t e = start_[i];
    for (std::uint32_t k = wider.start_[i]; k < wider.start_[i + 1]; ++k) {
      if (!(wider.d2_[k] <= r2)) continue;
      index_[e] = wider.index_[k], dx_[e] = wider.dx_[k], dy_[e] = wider.dy_[k], dz_[e] = wider.dz_[k];
      d2_[e] = wider.d2_[k];
      ++e;
    }
  }
}

void NeighbourLists::build(const Points& points, double radius) {
  buildWith(points, radius, points.rows() >= kScanLimit);
}

void NeighbourLists::buildWith(const Points& points, double radius, bool useCells) {
  SWARMTRACK_CHECK(radius > 0.0 && std::isfinite(radius),
                   "NeighbourLists: radius must be positive and finite, got " + std::to_string(radius));
  const auto n = static_cast<std::size_t>(points.rows());
  radius_ = radius;
  start_.resize(n + 1);
  start_[0] = 0;
  index_.clear();
  dx_.clear();
  dy_.clear();
  dz_.clear();
  d2_.clear();
  if (useCells) {
    // Cells of 4 r: a query spans 3.4 of them on average (of 2 r, 8, and the
    // search took 1.5 times as long at 10^5 UAVs). The lists do not depend on
    // the cells: sorted by index, and a pair's two entries are exact negations.
    cells_.build(points, 4.0 * radius);  // validates the points
    buildFromCellsInBlocks(n, radius);
    return;
  }
  buildByScan(points, radius);
}

// Each pair once (j > i), then both entries (below kScanLimit points).
void NeighbourLists::buildByScan(const Points& points, double radius) {
  const auto n = static_cast<std::size_t>(points.rows());
  const double r2 = radius * radius;
  const double* x = points.col(0).data();
  const double* y = points.col(1).data();
  const double* z = points.col(2).data();
  for (std::size_t i = 0; i < n; ++i) {
    SWARMTRACK_CHECK(std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(z[i]),
                     "NeighbourLists: point " + std::to_string(i) + " is not finite");
  }
  // Each pair once (j > i), then both entries: x_j - x_i is exactly
  // -(x_i - x_j) and the squares are equal, so the lists are what a full
  // scan per point gives. Pairs come ordered by (i, j), so filling the lists
  // in pair order leaves every list ascending: first the k < i, then the j > i.
  row_.resize(n);
  pairFirst_.clear();
  pairSecond_.clear();
  std::vector<std::uint32_t>& count = cursor_;
  count.assign(n + 1, 0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const std::size_t rest = n - i - 1;
    std::size_t within = squaredDistances(x[i], y[i], z[i], x + i + 1, y + i + 1, z + i + 1, rest, r2, row_.data());
    for (std::size_t k = 0; within > 0; ++k) {  // most rows have no or few pairs
      if (row_[k] <= r2) {
        pairFirst_.push_back(static_cast<std::uint32_t>(i));
        pairSecond_.push_back(static_cast<std::uint32_t>(i + 1 + k));
        ++count[i + 1];
        ++count[i + 2 + k];
        --within;
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) start_[i + 1] = start_[i] + count[i + 1];
  const std::size_t entries = start_[n];
  index_.resize(entries);
  dx_.resize(entries);
  dy_.resize(entries);
  dz_.resize(entries);
  d2_.resize(entries);
  count.assign(start_.begin(), start_.end() - 1);  // now the fill cursor of each list
  auto put = [&](std::size_t from, std::size_t to) {
    const std::uint32_t slot = count[from]++;
    index_[slot] = static_cast<Index>(to);
    dx_[slot] = x[from] - x[to];
    dy_[slot] = y[from] - y[to];
    dz_[slot] = z[from] - z[to];
    d2_[slot] = dx_[slot] * dx_[slot] + dy_[slot] * dy_[slot] + dz_[slot] * dz_[slot];
  };
  for (std::size_t p = 0; p < pairFirst_.size(); ++p) {
    put(pairFirst_[p], pairSecond_[p]);
    put(pairSecond_[p], pairFirst_[p]);
  }
}

}  // namespace swarmtrack
