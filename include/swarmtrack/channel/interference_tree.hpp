#pragma once
// The interference tree: eq. (1)'s sums over transmitters in O(N log N)
// (docs/model.md, "Interference tree").
//
// An octree over weighted sources (UAV transmitters or jammers) in Morton
// order. Each node keeps its cube, Sum w, the w-weighted centroid and Sum w^2.
// A receiver sums exactly, source by source, every leaf within `nearCells`
// leaf widths of its own leaf; beyond, a node is one term at its centroid
// when (cube side) / (distance between the receiver's leaf cube and the
// node's cube) < theta, else it is opened (an unopened leaf is summed
// exactly). The path gain is monotone in distance, so an accepted node's
// error is at most Sum w (g(d_min) - g(d_max)) over its cube: interactions()
// reports that bound.

#include "swarmtrack/channel/gain.hpp"
#include "swarmtrack/core/types.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace swarmtrack {

/// The tree's tunables (config: channel.near_cells, theta, leaf_size).
struct TreeParams {
  int nearCells = 2;
  double theta = 1.0;
  int leafSize = 16;
  /// Receivers are traversed in groups: the largest nodes of at most this
  /// many sources walk the source tree once for all their leaves.
  int groupSize = 128;
};

/// A contiguous run of sources in the tree's (Morton) order.
struct SourceRange {
  int begin = 0;
  int end = 0;
};

/// An axis-aligned cube.
struct Cube {
  double x = 0.0, y = 0.0, z = 0.0;  ///< lower corner, m
  double side = 0.0;                 ///< m
};

/// A source's Morton code and index, as the tree's build sorts them.
struct MortonRecord {
  std::uint64_t code = 0;
  int source = 0;
};

class SourceTree {
 public:
  /// Builds over count sources. Weights may be zero. Reuses its storage.
  void build(const double* x, const double* y, const double* z, const double* w, std::size_t count, int leafSize);

  [[nodiscard]] std::size_t size() const { return x_.size(); }
  [[nodiscard]] std::size_t nodeCount() const { return begin_.size(); }
  /// Source coordinates and weights in tree order (structure of arrays).
  [[nodiscard]] const double* x() const { return x_.data(); }
  [[nodiscard]] const double* y() const { return y_.data(); }
  [[nodiscard]] const double* z() const { return z_.data(); }
  [[nodiscard]] const double* w() const { return w_.data(); }
  /// Tree position -> source index, and back.
  [[nodiscard]] int sourceAt(int position) const { return order_[static_cast<std::size_t>(position)]; }
  [[nodiscard]] int positionOf(int source) const { return positionOf_[static_cast<std::size_t>(source)]; }
  /// The leaf holding tree position p.
  [[nodiscard]] int leafAt(int position) const { return leafOf_[static_cast<std::size_t>(position)]; }
  [[nodiscard]] std::span<const int> leaves() const { return leaves_; }

  [[nodiscard]] SourceRange range(int node) const {
    return {begin_[static_cast<std::size_t>(node)], end_[static_cast<std::size_t>(node)]};
  }
  [[nodiscard]] Cube cube(int node) const {
    const auto q = static_cast<std::size_t>(node);
    return {lowX_[q], lowY_[q], lowZ_[q], levelSide_[static_cast<std::size_t>(level_[q])]};
  }
  [[nodiscard]] bool isLeaf(int node) const { return firstChild_[static_cast<std::size_t>(node)] < 0; }
  [[nodiscard]] double sumW(int node) const { return sumW_[static_cast<std::size_t>(node)]; }
  [[nodiscard]] double sumW2(int node) const { return sumW2_[static_cast<std::size_t>(node)]; }
  [[nodiscard]] double centroidX(int node) const { return cx_[static_cast<std::size_t>(node)]; }
  [[nodiscard]] double centroidY(int node) const { return cy_[static_cast<std::size_t>(node)]; }
  [[nodiscard]] double centroidZ(int node) const { return cz_[static_cast<std::size_t>(node)]; }
  /// A far term's values, one record per node (gathered for the kernel in
  /// one read): centroid x, y, z, Sum w, Sum w^2, the six moments, their trace.
  static constexpr std::size_t kFarValues = 12;
  [[nodiscard]] const double* farValues(int node) const {
    return &farTerms_[kFarValues * static_cast<std::size_t>(node)];
  }
  /// Second moment Sum w (x - c)(x - c)^T about the centroid: xx, xy, xz, yy, yz, zz.
  [[nodiscard]] const double* moment(int node) const { return farValues(node) + kMomentOffset; }
  [[nodiscard]] int firstChild(int node) const { return firstChild_[static_cast<std::size_t>(node)]; }
  [[nodiscard]] int childCount(int node) const { return childCount_[static_cast<std::size_t>(node)]; }

 private:
  void sortByMorton(const double* x, const double* y, const double* z, const double* w, std::size_t count);
  void buildNodes(int leafSize);
  void aggregate();
  void secondMoments();

  double originX_ = 0.0, originY_ = 0.0, originZ_ = 0.0, side_ = 0.0;
  std::array<double, 22> levelSide_{};  // side_ / 2^level, one per level
  std::vector<std::uint64_t> code_;     // Morton codes in tree order
  std::vector<MortonRecord> records_, recordScratch_;
  std::vector<std::size_t> radixCounts_;  // the sort's bucket counts, one row per thread
  std::vector<int> order_, positionOf_, leafOf_, leaves_;
  std::vector<double> x_, y_, z_, w_;
  // Nodes, structure of arrays; a node's children are contiguous.
  std::vector<int> begin_, end_, firstChild_, childCount_, level_;
  std::vector<double> lowX_, lowY_, lowZ_;
  std::vector<double> sumW_, sumW2_, cx_, cy_, cz_;
  static constexpr std::size_t kMomentOffset = 5;  // where a far-term record's moments start
  std::vector<double> farTerms_;                   // kFarValues per node
  std::vector<std::size_t> levelStart_;            // level l's nodes are [levelStart_[l], levelStart_[l + 1])
};

/// A far node's term w g at distance vector (dx, dy, dz) from the receiver,
/// with its quadrupole correction (1/2) Sum_ab H_ab M_ab, H the Hessian of
/// r^-alpha: the monopole's first-order error vanishes at the w-weighted
/// centroid, this removes the second.
inline double farTerm(double w, const double* m, double dx, double dy, double dz, double alpha, double dRef) {
  const double r2 = std::fmax(dx * dx + dy * dy + dz * dz, dRef * dRef);
  const double g = alpha == 4.0 ? 1.0 / (r2 * r2) : std::pow(r2, -0.5 * alpha);
  const double quad =
      m[0] * dx * dx + m[3] * dy * dy + m[5] * dz * dz + 2.0 * (m[1] * dx * dy + m[2] * dx * dz + m[4] * dy * dz);
  const double trace = m[0] + m[3] + m[5];
  return w * g + 0.5 * alpha * g / r2 * ((alpha + 2.0) * quad / r2 - trace);
}

/// What a receiver leaf interacts with in a source tree.
struct Interactions {
  std::vector<SourceRange> near;  ///< summed source by source
  std::vector<int> far;           ///< nodes taken at their centroid
  std::vector<int> stack;         ///< scratch of the traversal
  void clear() {
    near.clear();
    far.clear();
  }
};

/// The interaction lists of receivers inside `receivers` (a leaf cube of the
/// receivers' tree) with `sources`.
void interactions(const Cube& receivers, const SourceTree& sources, const TreeParams& params, Interactions& out);

/// One traversal for a group of receiver leaves (a node of the receivers'
/// tree): `far` holds the nodes every leaf of the group accepts, `deferred`
/// (in tree order) the nodes some leaf may decide otherwise; every ancestor
/// of both is opened by every leaf. Conservative tests, so a leaf's lists from
/// the group's (below) are the same sets as its traversal from the root.
struct GroupInteractions {
  std::vector<int> far;
  std::vector<int> deferred;
  std::vector<int> stack;
};

/// The group pass for receiver leaves inside `group` whose sides are at most `leafSide`.
void groupInteractions(const Cube& group, double leafSide, const SourceTree& sources, const TreeParams& params,
                       GroupInteractions& out);

/// A leaf's lists from its group's: the group's far nodes, then the leaf's
/// own traversal of the deferred nodes.
void interactions(const Cube& receivers, const SourceTree& sources, const TreeParams& params,
                  const GroupInteractions& group, Interactions& out);

/// Far nodes' centroids, weights and moments gathered in list order as the
/// columns sumFarTerms reads: a receiver leaf gathers its far list once for
/// all its receivers, and its group's part once for all the group's leaves.
class FarNodeBuffer {
 public:
  /// Keeps the first `keep` nodes gathered and appends `nodes`.
  void gather(const SourceTree& tree, std::span<const int> nodes, std::size_t keep);
  [[nodiscard]] std::size_t size() const { return columns_[0].size(); }
  [[nodiscard]] FarNodeColumns columns() const;

 private:
  // x, y, z, Sum w, Sum w^2, the six moments, their trace.
  std::array<std::vector<double>, SourceTree::kFarValues> columns_;
};

/// A receiver leaf's near sources copied range after range (the layout of
/// its fading draws): each receiver of the leaf sums them in one loop
/// instead of one short loop per range.
class NearSourceBuffer {
 public:
  void gather(const SourceTree& tree, const std::vector<SourceRange>& ranges);
  [[nodiscard]] std::size_t size() const { return x_.size(); }
  [[nodiscard]] const double* x() const { return x_.data(); }
  [[nodiscard]] const double* y() const { return y_.data(); }
  [[nodiscard]] const double* z() const { return z_.data(); }
  /// Weights; a receiver zeroes its own entry while it sums (and restores it).
  [[nodiscard]] double* w() { return w_.data(); }

 private:
  std::vector<double> x_, y_, z_, w_;
};

/// Bound on |far sum - exact far sum| at a receiver at (x, y, z) for unit
/// fading: Sum over far nodes of Sum w (g(d_min) - g(d_max)) over the node's cube.
double farErrorBound(const SourceTree& sources, std::span<const int> far, double x, double y, double z, double alpha,
                     double dRef);

}  // namespace swarmtrack
