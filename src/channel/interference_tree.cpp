#include "swarmtrack/channel/interference_tree.hpp"

#include "swarmtrack/channel/gain.hpp"
#include "swarmtrack/core/bounds.hpp"
#include "swarmtrack/core/check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <omp.h>

namespace swarmtrack {

namespace {

constexpr int kLevels = 21;  // 21 bits per axis: a 63-bit Morton code
// From this many sources the per-source and per-node loops of the build run on the OpenMP threads.
constexpr auto kParallelLimit = static_cast<std::ptrdiff_t>(kThreadedLoopsFrom);
constexpr std::uint64_t kCells = std::uint64_t{1} << kLevels;

// Spreads the low 21 bits of v to every third bit.
std::uint64_t spread(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

std::uint64_t quantize(double value, double origin, double scale) {
  const double cell = std::floor((value - origin) * scale);
  if (!(cell > 0.0)) return 0;
  return std::min(static_cast<std::uint64_t>(cell), kCells - 1);
}

// Gap between intervals [a, a + sa] and [b, b + sb] (0 when they overlap).
double gap(double a, double sa, double b, double sb) { return std::max({0.0, b - (a + sa), a - (b + sb)}); }

// Stable LSD radix sort of the records by code, 11-bit digits (constant
// digits skipped); from kParallelLimit records each thread counts and moves
// one contiguous share. A stable sort's result is unique (equal codes keep
// their input order), so it does not depend on the number of threads.
void radixSort(std::vector<MortonRecord>& records, std::vector<MortonRecord>& scratch,
               std::vector<std::size_t>& counts) {
  constexpr int kDigitBits = 11;
  constexpr std::uint64_t kBuckets = std::uint64_t{1} << kDigitBits;
  const std::size_t n = records.size();
  scratch.resize(n);
  std::uint64_t varying = 0;
  for (std::size_t k = 1; k < n; ++k) varying |= records[0].code ^ records[k].code;
  const bool threaded = static_cast<std::ptrdiff_t>(n) >= kParallelLimit;
  counts.resize(kBuckets * static_cast<std::size_t>(std::max(1, omp_get_max_threads())));
  for (int shift = 0; shift < 64; shift += kDigitBits) {
    if (((varying >> shift) & (kBuckets - 1)) == 0) continue;
#pragma omp parallel if (threaded)
    {
      const auto team = static_cast<std::size_t>(omp_get_num_threads());
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      const std::size_t first = n * t / team;
      const std::size_t last = n * (t + 1) / team;
      std::size_t* count = counts.data() + t * kBuckets;
      std::fill(count, count + kBuckets, std::size_t{0});
      for (std::size_t k = first; k < last; ++k) ++count[(records[k].code >> shift) & (kBuckets - 1)];
#pragma omp barrier
#pragma omp single
      {  // bucket by bucket, each share's records after the earlier shares'
        std::size_t offset = 0;
        for (std::size_t d = 0; d < kBuckets; ++d) {
          for (std::size_t u = 0; u < team; ++u) {
            const std::size_t c = counts[u * kBuckets + d];
            counts[u * kBuckets + d] = offset;
            offset += c;
          }
        }
      }
      for (std::size_t k = first; k < last; ++k)
        scratch[count[(records[k].code >> shift) & (kBuckets - 1)]++] = records[k];
    }
    records.swap(scratch);
  }
}

}  // namespace

void SourceTree::sortByMorton(const double* x, const double* y, const double* z, const double* w, std::size_t count) {
  double lo[3];
  double hi[3];
  SWARMTRACK_CHECK(boundingBox(x, y, z, count, lo, hi), "SourceTree: a source is not at a finite position");
  const auto points = static_cast<std::ptrdiff_t>(count);
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  side_ = std::max(extent * (1.0 + 1e-9), 1e-9);
  originX_ = lo[0], originY_ = lo[1], originZ_ = lo[2];
  for (std::size_t level = 0; level < levelSide_.size(); ++level) {
    levelSide_[level] = side_ / static_cast<double>(std::uint64_t{1} << level);
  }
  const double scale = static_cast<double>(kCells) / side_;
  records_.resize(count);
  // Each point's code on its own: the same codes on any number of threads.
#pragma omp parallel for schedule(static) if (points >= kParallelLimit)
  for (std::ptrdiff_t k = 0; k < points; ++k) {
    const auto i = static_cast<std::size_t>(k);
    records_[i] = {spread(quantize(x[i], originX_, scale)) << 2 | spread(quantize(y[i], originY_, scale)) << 1 |
                       spread(quantize(z[i], originZ_, scale)),
                   static_cast<int>(i)};
  }
  radixSort(records_, recordScratch_, radixCounts_);
  code_.resize(count), order_.resize(count);
  x_.resize(count), y_.resize(count), z_.resize(count), w_.resize(count), positionOf_.resize(count);
#pragma omp parallel for schedule(static) if (points >= kParallelLimit)
  for (std::ptrdiff_t k = 0; k < points; ++k) {
    const auto p = static_cast<std::size_t>(k);
    const auto i = static_cast<std::size_t>(records_[p].source);
    x_[p] = x[i], y_[p] = y[i], z_[p] = z[i], w_[p] = w[i];
    code_[p] = records_[p].code;
    order_[p] = records_[p].source;
    positionOf_[i] = static_cast<int>(p);
  }
}

void SourceTree::build(const double* x, const double* y, const double* z, const double* w, std::size_t count,
                       int leafSize) {
  SWARMTRACK_CHECK(leafSize >= 1, "SourceTree: leaf size must be positive");
  SWARMTRACK_CHECK(count < static_cast<std::size_t>(std::numeric_limits<int>::max()), "SourceTree: too many sources");
  for (auto* v : {&begin_, &end_, &firstChild_, &childCount_, &level_}) v->clear();
  for (auto* v : {&lowX_, &lowY_, &lowZ_, &sumW_, &sumW2_, &cx_, &cy_, &cz_}) v->clear();
  leaves_.clear();
  if (count == 0) {
    x_.clear(), y_.clear(), z_.clear(), w_.clear();
    return;
  }
  sortByMorton(x, y, z, w, count);
  buildNodes(leafSize);
  aggregate();
}

// Breadth first: a node's children are appended together, in octant order.
void SourceTree::buildNodes(int leafSize) {
  const auto n = static_cast<int>(x_.size());
  begin_.push_back(0), end_.push_back(n), level_.push_back(0);
  lowX_.push_back(originX_), lowY_.push_back(originY_), lowZ_.push_back(originZ_);
  leafOf_.resize(x_.size());
  for (std::size_t q = 0; q < begin_.size(); ++q) {
    const int b = begin_[q];
    const int e = end_[q];
    const int level = level_[q];
    if (e - b <= leafSize || level == kLevels) {
      firstChild_.push_back(-1), childCount_.push_back(0);
      leaves_.push_back(static_cast<int>(q));
      for (int p = b; p < e; ++p) leafOf_[static_cast<std::size_t>(p)] = static_cast<int>(q);
      continue;
    }
    const int shift = 3 * (kLevels - 1 - level);
    const double half = side_ / static_cast<double>(std::uint64_t{2} << level);
    firstChild_.push_back(static_cast<int>(begin_.size()));
    int children = 0;
    for (int p = b; p < e;) {
      const auto digit = static_cast<int>((code_[static_cast<std::size_t>(p)] >> shift) & 7);
      int stop = p + 1;
      while (stop < e && static_cast<int>((code_[static_cast<std::size_t>(stop)] >> shift) & 7) == digit) ++stop;
      begin_.push_back(p), end_.push_back(stop), level_.push_back(level + 1);
      lowX_.push_back(lowX_[q] + ((digit >> 2) & 1) * half);
      lowY_.push_back(lowY_[q] + ((digit >> 1) & 1) * half);
      lowZ_.push_back(lowZ_[q] + (digit & 1) * half);
      ++children;
      p = stop;
    }
    childCount_.push_back(children);
  }
  levelStart_.assign(1, 0);  // breadth first: each level is one run of nodes
  for (std::size_t q = 1; q < level_.size(); ++q) {
    if (level_[q] != level_[q - 1]) levelStart_.push_back(q);
  }
  levelStart_.push_back(level_.size());
}

namespace {

// Calls f(q) for every node, the deepest level first; a level's nodes (a
// contiguous run in breadth-first order) are independent of each other and
// run on the threads. Each node's arithmetic is the same on any number of threads.
template <class F>
void deepestLevelFirst(const std::vector<std::size_t>& levelStart, bool threaded, const F& f) {
#pragma omp parallel if (threaded)
  for (std::size_t l = levelStart.size() - 1; l-- > 0;) {
    const auto first = static_cast<std::ptrdiff_t>(levelStart[l]);
    const auto last = static_cast<std::ptrdiff_t>(levelStart[l + 1]);
#pragma omp for schedule(static)
    for (std::ptrdiff_t q = first; q < last; ++q) f(static_cast<std::size_t>(q));
  }
}

}  // namespace

// Children before parents: leaves sum their sources, parents their children.
void SourceTree::aggregate() {
  const std::size_t nodes = begin_.size();
  sumW_.resize(nodes), sumW2_.resize(nodes), cx_.resize(nodes), cy_.resize(nodes), cz_.resize(nodes);
  const bool threaded = static_cast<std::ptrdiff_t>(x_.size()) >= kParallelLimit;
  deepestLevelFirst(levelStart_, threaded, [&](std::size_t q) {
    double s = 0.0, s2 = 0.0, sx = 0.0, sy = 0.0, sz = 0.0;
    if (firstChild_[q] < 0) {
      for (int p = begin_[q]; p < end_[q]; ++p) {
        const auto k = static_cast<std::size_t>(p);
        s += w_[k], s2 += w_[k] * w_[k], sx += w_[k] * x_[k], sy += w_[k] * y_[k], sz += w_[k] * z_[k];
      }
    } else {
      for (int c = firstChild_[q]; c < firstChild_[q] + childCount_[q]; ++c) {
        const auto k = static_cast<std::size_t>(c);
        s += sumW_[k], s2 += sumW2_[k], sx += cx_[k], sy += cy_[k], sz += cz_[k];  // children hold sums here
      }
    }
    sumW_[q] = s, sumW2_[q] = s2, cx_[q] = sx, cy_[q] = sy, cz_[q] = sz;
  });
  // Sums to centroids; a node without weight sits at its cube's centre (it adds nothing).
  const auto count = static_cast<std::ptrdiff_t>(nodes);
#pragma omp parallel for schedule(static) if (threaded)
  for (std::ptrdiff_t k = 0; k < count; ++k) {
    const auto q = static_cast<std::size_t>(k);
    const double half = 0.5 * levelSide_[static_cast<std::size_t>(level_[q])];
    const bool weighted = sumW_[q] > 0.0;
    cx_[q] = weighted ? cx_[q] / sumW_[q] : lowX_[q] + half;
    cy_[q] = weighted ? cy_[q] / sumW_[q] : lowY_[q] + half;
    cz_[q] = weighted ? cz_[q] / sumW_[q] : lowZ_[q] + half;
  }
  secondMoments();
}

// Leaves from their sources; parents from their children shifted to the
// parent's centroid (parallel axis), children first; each into the node's
// far-term record, with the centroid, the weights and the trace.
void SourceTree::secondMoments() {
  farTerms_.resize(kFarValues * begin_.size());
  auto add = [](double* m, double w, double dx, double dy, double dz) {
    m[0] += w * dx * dx, m[1] += w * dx * dy, m[2] += w * dx * dz;
    m[3] += w * dy * dy, m[4] += w * dy * dz, m[5] += w * dz * dz;
  };
  const bool threaded = static_cast<std::ptrdiff_t>(x_.size()) >= kParallelLimit;
  deepestLevelFirst(levelStart_, threaded, [&](std::size_t q) {
    double* f = &farTerms_[kFarValues * q];
    f[0] = cx_[q], f[1] = cy_[q], f[2] = cz_[q], f[3] = sumW_[q], f[4] = sumW2_[q];
    double* m = f + kMomentOffset;
    std::fill(m, m + 6, 0.0);
    if (firstChild_[q] < 0) {
      for (int p = begin_[q]; p < end_[q]; ++p) {
        const auto k = static_cast<std::size_t>(p);
        add(m, w_[k], x_[k] - cx_[q], y_[k] - cy_[q], z_[k] - cz_[q]);
      }
    } else {
      for (int c = firstChild_[q]; c < firstChild_[q] + childCount_[q]; ++c) {
        const auto k = static_cast<std::size_t>(c);
        const double* child = &farTerms_[kFarValues * k + kMomentOffset];
        for (int a = 0; a < 6; ++a) m[a] += child[a];
        add(m, sumW_[k], cx_[k] - cx_[q], cy_[k] - cy_[q], cz_[k] - cz_[q]);
      }
    }
    f[11] = m[0] + m[3] + m[5];
  });
}

namespace {

// The leaf's traversal from the nodes on out.stack (popped first to last):
// a node touching the leaf's near region is opened, a node passing the
// criterion is far, an opened leaf is near.
void traverse(const Cube& receivers, const SourceTree& sources, const TreeParams& params, Interactions& out) {
  const double reach = params.nearCells * receivers.side;
  const Cube nearRegion{receivers.x - reach, receivers.y - reach, receivers.z - reach, receivers.side + 2.0 * reach};
  while (!out.stack.empty()) {
    const int node = out.stack.back();
    out.stack.pop_back();
    const Cube c = sources.cube(node);
    const double gx = gap(nearRegion.x, nearRegion.side, c.x, c.side);
    const double gy = gap(nearRegion.y, nearRegion.side, c.y, c.side);
    const double gz = gap(nearRegion.z, nearRegion.side, c.z, c.side);
    bool open = gx == 0.0 && gy == 0.0 && gz == 0.0;  // touches the near region
    if (!open) {
      const double dx = gap(receivers.x, receivers.side, c.x, c.side);
      const double dy = gap(receivers.y, receivers.side, c.y, c.side);
      const double dz = gap(receivers.z, receivers.side, c.z, c.side);
      if (c.side * c.side < params.theta * params.theta * (dx * dx + dy * dy + dz * dz)) {
        out.far.push_back(node);
        continue;
      }
      open = true;
    }
    if (sources.isLeaf(node)) {
      const SourceRange r = sources.range(node);
      if (!out.near.empty() && out.near.back().end == r.begin) {
        out.near.back().end = r.end;  // adjacent in tree order: one run
      } else {
        out.near.push_back(r);
      }
      continue;
    }
    // Children pushed last-first, so they are visited in octant (tree) order.
    for (int k = sources.childCount(node); k-- > 0;) out.stack.push_back(sources.firstChild(node) + k);
  }
}

// Relative and absolute slack of the group's conservative tests: cube
// corners are sums of halvings, nested up to rounding.
constexpr double kSlack = 1e-9;

}  // namespace

void interactions(const Cube& receivers, const SourceTree& sources, const TreeParams& params, Interactions& out) {
  out.clear();
  if (sources.size() == 0) return;
  out.stack.assign(1, 0);
  traverse(receivers, sources, params, out);
}

void interactions(const Cube& receivers, const SourceTree& sources, const TreeParams& params,
                  const GroupInteractions& group, Interactions& out) {
  out.clear();
  if (sources.size() == 0) return;
  out.far.assign(group.far.begin(), group.far.end());
  out.stack.assign(group.deferred.rbegin(), group.deferred.rend());  // popped in tree order
  traverse(receivers, sources, params, out);
}

// A node every leaf L of the group accepts: outside the group grown by the
// largest leaf's near reach (so outside each L's near region) and
// side < theta gap(group, node) <= theta gap(L, node). A node no leaf
// accepts: side >= theta (gap(group, node) + group side) per axis, an upper
// bound of gap(L, node). Anything else is decided leaf by leaf.
void groupInteractions(const Cube& group, double leafSide, const SourceTree& sources, const TreeParams& params,
                       GroupInteractions& out) {
  out.far.clear();
  out.deferred.clear();
  if (sources.size() == 0) return;
  const double slack = kSlack * (group.side + 1.0);
  const double reach = params.nearCells * leafSide * (1.0 + kSlack) + slack;
  const Cube nearRegion{group.x - reach, group.y - reach, group.z - reach, group.side + 2.0 * reach};
  const double theta2 = params.theta * params.theta;
  out.stack.assign(1, 0);
  while (!out.stack.empty()) {
    const int node = out.stack.back();
    out.stack.pop_back();
    const Cube c = sources.cube(node);
    const bool outside = gap(nearRegion.x, nearRegion.side, c.x, c.side) > slack ||
                         gap(nearRegion.y, nearRegion.side, c.y, c.side) > slack ||
                         gap(nearRegion.z, nearRegion.side, c.z, c.side) > slack;
    const double dx = gap(group.x, group.side, c.x, c.side);
    const double dy = gap(group.y, group.side, c.y, c.side);
    const double dz = gap(group.z, group.side, c.z, c.side);
    const double near2 = std::pow(std::max(0.0, dx - slack), 2) + std::pow(std::max(0.0, dy - slack), 2) +
                         std::pow(std::max(0.0, dz - slack), 2);
    const double side2 = c.side * c.side * (1.0 + kSlack);
    if (outside && side2 < theta2 * near2) {
      out.far.push_back(node);
      continue;
    }
    const double grown = group.side + slack;
    const double far2 = (dx + grown) * (dx + grown) + (dy + grown) * (dy + grown) + (dz + grown) * (dz + grown);
    if (sources.isLeaf(node) || c.side * c.side * (1.0 - kSlack) < theta2 * far2) {
      out.deferred.push_back(node);
      continue;
    }
    for (int k = sources.childCount(node); k-- > 0;) out.stack.push_back(sources.firstChild(node) + k);
  }
}

void FarNodeBuffer::gather(const SourceTree& tree, std::span<const int> nodes, std::size_t keep) {
  const std::size_t total = std::min(keep, size()) + nodes.size();
  for (auto& column : columns_) column.resize(total);
  std::size_t k = total - nodes.size();
  for (const int node : nodes) {
    const double* f = tree.farValues(node);
    for (std::size_t a = 0; a < SourceTree::kFarValues; ++a) columns_[a][k] = f[a];
    ++k;
  }
}

void NearSourceBuffer::gather(const SourceTree& tree, const std::vector<SourceRange>& ranges) {
  x_.clear(), y_.clear(), z_.clear(), w_.clear();
  for (const SourceRange& r : ranges) {
    x_.insert(x_.end(), tree.x() + r.begin, tree.x() + r.end);
    y_.insert(y_.end(), tree.y() + r.begin, tree.y() + r.end);
    z_.insert(z_.end(), tree.z() + r.begin, tree.z() + r.end);
    w_.insert(w_.end(), tree.w() + r.begin, tree.w() + r.end);
  }
}

FarNodeColumns FarNodeBuffer::columns() const {
  FarNodeColumns c;
  c.x = columns_[0].data(), c.y = columns_[1].data(), c.z = columns_[2].data();
  c.w = columns_[3].data(), c.w2 = columns_[4].data();
  for (std::size_t a = 0; a < 6; ++a) c.moment[a] = columns_[5 + a].data();
  c.trace = columns_[11].data();
  c.count = size();
  return c;
}

double farErrorBound(const SourceTree& sources, std::span<const int> far, double x, double y, double z, double alpha,
                     double dRef) {
  double bound = 0.0;
  for (int node : far) {
    const Cube c = sources.cube(node);
    const double dx = gap(x, 0.0, c.x, c.side), dy = gap(y, 0.0, c.y, c.side), dz = gap(z, 0.0, c.z, c.side);
    const double fx = std::max(std::abs(x - c.x), std::abs(x - c.x - c.side));
    const double fy = std::max(std::abs(y - c.y), std::abs(y - c.y - c.side));
    const double fz = std::max(std::abs(z - c.z), std::abs(z - c.z - c.side));
    bound += sources.sumW(node) * (pathGainFromSquared(dx * dx + dy * dy + dz * dz, alpha, dRef) -
                                   pathGainFromSquared(fx * fx + fy * fy + fz * fz, alpha, dRef));
  }
  return bound;
}

}  // namespace swarmtrack
