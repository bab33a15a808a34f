// Sub-swarm -> target matching for many targets (M above kDenseMatchLimit):
// the Hungarian method's M x M costs and O(M^3) time do not scale to
// M = N / 20 = 5e4. Candidates are each centroid's kCandidates nearest
// targets (KD-tree); they are matched greedily by increasing distance, the
// rest take the nearest free target, and pair swaps that lower the total
// are applied until none is left. The result is locally optimal (no
// improving swap among candidates), not always the optimum; docs/model.md.
#include "swarmtrack/association/sparse_matching.hpp"

#include "points_tree.hpp"

#include "swarmtrack/core/check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace swarmtrack {

namespace {

constexpr std::size_t kCandidates = 8;

using association_detail::PointsCloud;
using TargetTree = association_detail::PointsTree;

double distance(const Points& centroids, Eigen::Index m, const Points& targets, Eigen::Index t) {
  if (!centroids.row(m).allFinite()) return 0.0;  // an empty sub-swarm costs nothing anywhere
  return (centroids.row(m) - targets.row(t)).norm();
}

// Each sub-swarm's nearest targets, nearest first (ties: lower index).
std::vector<std::vector<int>> candidates(const Points& centroids, const Points& targets) {
  PointsCloud cloud{&targets};
  TargetTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  const std::size_t k = std::min<std::size_t>(kCandidates, static_cast<std::size_t>(targets.rows()));
  std::vector<std::vector<int>> out(static_cast<std::size_t>(centroids.rows()));
  std::vector<std::size_t> found(k);
  std::vector<double> d2(k);
  for (Eigen::Index m = 0; m < centroids.rows(); ++m) {
    if (!centroids.row(m).allFinite()) continue;
    const double query[3] = {centroids(m, 0), centroids(m, 1), centroids(m, 2)};
    const std::size_t hits = tree.knnSearch(query, k, found.data(), d2.data());
    std::vector<std::pair<double, int>> sorted;
    for (std::size_t h = 0; h < hits; ++h) sorted.emplace_back(d2[h], static_cast<int>(found[h]));
    std::sort(sorted.begin(), sorted.end());
    for (const auto& [unused, t] : sorted) out[static_cast<std::size_t>(m)].push_back(t);
  }
  return out;
}

// Swaps targets between m and the holder of one of m's candidates when that lowers the sum.
bool improveBySwaps(const Points& centroids, const Points& targets, const std::vector<std::vector<int>>& cand,
                    std::vector<int>& targetOf, std::vector<int>& holder) {
  bool any = false;
  for (Eigen::Index m = 0; m < centroids.rows(); ++m) {
    for (int t : cand[static_cast<std::size_t>(m)]) {
      const int other = holder[static_cast<std::size_t>(t)];
      const int mine = targetOf[static_cast<std::size_t>(m)];
      if (other == m || other < 0) continue;
      const double before = distance(centroids, m, targets, mine) + distance(centroids, other, targets, t);
      const double after = distance(centroids, m, targets, t) + distance(centroids, other, targets, mine);
      if (after < before - 1e-9 * std::max(1.0, before)) {
        std::swap(targetOf[static_cast<std::size_t>(m)], targetOf[static_cast<std::size_t>(other)]);
        holder[static_cast<std::size_t>(t)] = static_cast<int>(m);
        holder[static_cast<std::size_t>(mine)] = other;
        any = true;
      }
    }
  }
  return any;
}

}  // namespace

std::vector<int> sparseMatching(const Points& centroids, const Points& targets) {
  const auto groups = static_cast<std::size_t>(centroids.rows());
  SWARMTRACK_CHECK(static_cast<Eigen::Index>(groups) <= targets.rows(), "sparseMatching: more sub-swarms than targets");
  const std::vector<std::vector<int>> cand = candidates(centroids, targets);
  std::vector<std::tuple<double, int, int>> edges;
  for (std::size_t m = 0; m < groups; ++m) {
    for (int t : cand[m]) edges.emplace_back(distance(centroids, static_cast<Eigen::Index>(m), targets, t), m, t);
  }
  std::sort(edges.begin(), edges.end());
  std::vector<int> targetOf(groups, -1);
  std::vector<int> holder(static_cast<std::size_t>(targets.rows()), -1);
  for (const auto& [d, m, t] : edges) {
    if (targetOf[static_cast<std::size_t>(m)] >= 0 || holder[static_cast<std::size_t>(t)] >= 0) continue;
    targetOf[static_cast<std::size_t>(m)] = t;
    holder[static_cast<std::size_t>(t)] = m;
  }
  int nextFree = 0;  // the rest (and empty sub-swarms) take free targets in index order
  for (std::size_t m = 0; m < groups; ++m) {
    if (targetOf[m] >= 0) continue;
    while (holder[static_cast<std::size_t>(nextFree)] >= 0) ++nextFree;
    targetOf[m] = nextFree;
    holder[static_cast<std::size_t>(nextFree)] = static_cast<int>(m);
  }
  for (int pass = 0; pass < 100 && improveBySwaps(centroids, targets, cand, targetOf, holder); ++pass) {
  }
  return targetOf;
}

std::vector<int> nearestRows(const Points& points, const Points& centres) {
  PointsCloud cloud{&centres};
  TargetTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  const std::size_t k = std::min<std::size_t>(4, static_cast<std::size_t>(centres.rows()));
  std::vector<int> out(static_cast<std::size_t>(points.rows()), 0);
  std::size_t found[4];
  double d2[4];
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const double query[3] = {points(i, 0), points(i, 1), points(i, 2)};
    const std::size_t hits = tree.knnSearch(query, k, found, d2);
    double best = std::numeric_limits<double>::infinity();
    int label = 0;
    for (std::size_t h = 0; h < hits; ++h) {  // the scan's arithmetic, lowest row on a tie
      const auto m = static_cast<Eigen::Index>(found[h]);
      const double dx = points(i, 0) - centres(m, 0), dy = points(i, 1) - centres(m, 1),
                   dz = points(i, 2) - centres(m, 2);
      const double d = dx * dx + dy * dy + dz * dz;
      if (d < best || (d == best && m < label)) best = d, label = static_cast<int>(m);
    }
    out[static_cast<std::size_t>(i)] = label;
  }
  return out;
}

bool sparseImprovable(const Points& centroids, const Points& targets, const std::vector<int>& targetOf) {
  const std::vector<std::vector<int>> cand = candidates(centroids, targets);
  std::vector<int> holder(static_cast<std::size_t>(targets.rows()), -1);
  for (std::size_t m = 0; m < targetOf.size(); ++m) {
    if (targetOf[m] < 0) return true;
    holder[static_cast<std::size_t>(targetOf[m])] = static_cast<int>(m);
  }
  std::vector<int> copy = targetOf;
  return improveBySwaps(centroids, targets, cand, copy, holder);
}

}  // namespace swarmtrack
