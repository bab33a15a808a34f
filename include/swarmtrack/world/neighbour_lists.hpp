#pragma once
// Every point's neighbours within a fixed radius, built once per step and
// read by the planners. The lists are in index order whatever the method, so
// a force summed over them does not depend on how they were found: below
// `kScanLimit` points an all-pairs scan of the coordinate columns (cheaper
// than hashing at the paper's N = 100), above it the cell list.

#include "swarmtrack/core/types.hpp"
#include "swarmtrack/world/cell_list.hpp"

#include <cstdint>
#include <vector>

namespace swarmtrack {

class NeighbourLists {
 public:
  /// Below this many points the lists come from the all-pairs scan.
  static constexpr Index kScanLimit = 256;
  /// The cell list's queries run in fixed blocks of points, joined in block
  /// order (the same lists); from this many points the blocks run on the
  /// OpenMP threads.
  static constexpr Index kBlockLimit = 4096;

  /// Lists, for every point i of `points` (N x 3, finite), the points j != i
  /// with |p_i - p_j|^2 <= radius^2 (radius > 0, m), ascending in j. Storage
  /// is reused between builds. Throws InternalError as CellList does.
  void build(const Points& points, double radius);

  /// Forces the cell list (true) or the scan (false) whatever N; for tests
  /// and benchmarks that compare the two.
  void buildWith(const Points& points, double radius, bool useCells);

  /// The lists of `wider` (built with a radius >= `radius`) cut to `radius`:
  /// exactly the lists build(points, radius) gives (the same d2 values, the
  /// same <= test, the same order), from one pass over `wider`.
  void keepWithin(const NeighbourLists& wider, double radius);

  [[nodiscard]] Index size() const { return static_cast<Index>(start_.empty() ? 0 : start_.size() - 1); }
  /// The radius of the last build, m.
  [[nodiscard]] double radius() const { return radius_; }

  /// Calls f(j, dx, dy, dz, d2) for each neighbour j of point i, ascending in
  /// j, with (dx, dy, dz) = p_i - p_j and d2 its squared norm.
  template <class F>
  void forEachNeighbour(Index i, F&& f) const {
    const auto end = start_[static_cast<std::size_t>(i) + 1];
    for (auto k = start_[static_cast<std::size_t>(i)]; k < end; ++k) f(index_[k], dx_[k], dy_[k], dz_[k], d2_[k]);
  }

 private:
  void buildFromCellsInBlocks(std::size_t n, double radius);
  void buildByScan(const Points& points, double radius);

  double radius_ = 0.0;
  std::vector<std::uint32_t> start_;  ///< point i's neighbours are entries [start[i], start[i+1])
  std::vector<Index> index_;
  std::vector<double> dx_, dy_, dz_, d2_;
  std::vector<double> row_;                            ///< scan: squared distances of one row
  std::vector<std::uint32_t> pairFirst_, pairSecond_;  ///< scan: the pairs within the radius, i < j
  std::vector<std::uint32_t> cursor_;                  ///< counts, then fill cursors
  /// Cell list in blocks: the pairs each block's points own, as columns,
  /// and the block's scratch for sorting long lists.
  struct Block {
    std::vector<Index> owner, index;
    std::vector<double> dx, dy, dz, d2;
    void clear() { owner.clear(), index.clear(), dx.clear(), dy.clear(), dz.clear(), d2.clear(); }
    std::vector<std::uint64_t> permutation;  ///< long lists: (index, entry) pairs to sort
    std::vector<Index> sortedIndex;          ///< long lists: a sorted column before it is copied back
    std::vector<double> sortedValue;
  };
  void findOwnedPairs(std::size_t first, std::size_t last, double radius, Block& out);
  void scatterPairs(std::size_t n);
  /// Sorts entries [first, end) by index.
  void sortList(std::size_t first, std::size_t end, Block& scratch);
  std::vector<Block> blocks_;
  CellList cells_;
};

}  // namespace swarmtrack
