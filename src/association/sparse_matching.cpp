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
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>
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

// Each sub-swarm's nearest targets, nearest first (ties: lower index): at
// most kCandidates per sub-swarm, `count[m]` of them from `first[m * kCandidates]`.
struct Candidates {
  std::vector<int> first;
  std::vector<int> count;
  [[nodiscard]] std::span<const int> of(Eigen::Index m) const {
    const auto at = static_cast<std::size_t>(m) * kCandidates;
    return {first.data() + at, static_cast<std::size_t>(count[static_cast<std::size_t>(m)])};
  }
};

Candidates searchCandidates(const Points& centroids, const Points& targets) {
  PointsCloud cloud{&targets};
  TargetTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  const std::size_t k = std::min<std::size_t>(kCandidates, static_cast<std::size_t>(targets.rows()));
  const auto groups = static_cast<std::size_t>(centroids.rows());
  Candidates out;
  out.first.assign(groups * kCandidates, -1);
  out.count.assign(groups, 0);
  // Each query reads the tree and writes only its own list: the same lists on any number of threads.
#pragma omp parallel for schedule(dynamic, 64)
  for (Eigen::Index m = 0; m < centroids.rows(); ++m) {
    if (!centroids.row(m).allFinite()) continue;
    std::array<std::size_t, kCandidates> found{};
    std::array<double, kCandidates> d2{};
    std::array<std::pair<double, int>, kCandidates> sorted{};
    const double query[3] = {centroids(m, 0), centroids(m, 1), centroids(m, 2)};
    const std::size_t hits = tree.knnSearch(query, k, found.data(), d2.data());
    for (std::size_t h = 0; h < hits; ++h) sorted[h] = {d2[h], static_cast<int>(found[h])};
    std::sort(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(hits));
    for (std::size_t h = 0; h < hits; ++h) out.first[static_cast<std::size_t>(m) * kCandidates + h] = sorted[h].second;
    out.count[static_cast<std::size_t>(m)] = static_cast<int>(hits);
  }
  return out;
}

bool sameBits(const Points& a, const Points& b) {
  return a.rows() == b.rows() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(double)) == 0;
}

// The trigger (after every step) and the re-match that may follow it ask for
// the candidates of the same centroids and targets: the last lists of this
// thread are kept and returned again for bitwise-equal inputs (the same
// lists as a new search, without its O(M log M) to O(M^2) queries; with the
// targets on a ring around the swarm, every query's ball meets most leaves).
const Candidates& candidates(const Points& centroids, const Points& targets) {
  struct Memo {
    Points centroids;
    Points targets;
    Candidates lists;
  };
  thread_local Memo memo;
  if (memo.lists.count.empty() || !sameBits(memo.centroids, centroids) || !sameBits(memo.targets, targets)) {
    memo.lists = searchCandidates(centroids, targets);
    memo.centroids = centroids;
    memo.targets = targets;
  }
  return memo.lists;
}

// Swaps targets between m and the holder of one of m's candidates when that lowers the sum.
bool improveBySwaps(const Points& centroids, const Points& targets, const Candidates& cand, std::vector<int>& targetOf,
                    std::vector<int>& holder) {
  bool any = false;
  for (Eigen::Index m = 0; m < centroids.rows(); ++m) {
    for (int t : cand.of(m)) {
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
  const Candidates& cand = candidates(centroids, targets);
  std::vector<std::tuple<double, int, int>> edges;
  edges.reserve(cand.first.size());
  for (std::size_t m = 0; m < groups; ++m) {
    for (int t : cand.of(static_cast<Eigen::Index>(m)))
      edges.emplace_back(distance(centroids, static_cast<Eigen::Index>(m), targets, t), m, t);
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
  // Each query reads the tree and writes only its own label: the same labels on any number of threads.
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    std::size_t found[4];
    double d2[4];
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
  const Candidates& cand = candidates(centroids, targets);
  std::vector<int> holder(static_cast<std::size_t>(targets.rows()), -1);
  for (std::size_t m = 0; m < targetOf.size(); ++m) {
    if (targetOf[m] < 0) return true;
    holder[static_cast<std::size_t>(targetOf[m])] = static_cast<int>(m);
  }
  std::vector<int> copy = targetOf;
  return improveBySwaps(centroids, targets, cand, copy, holder);
}

bool sparseImprove(const Points& centroids, const Points& targets, std::vector<int>& targetOf) {
  const Candidates& cand = candidates(centroids, targets);
  std::vector<int> holder(static_cast<std::size_t>(targets.rows()), -1);
  for (std::size_t m = 0; m < targetOf.size(); ++m) {
    SWARMTRACK_CHECK(targetOf[m] >= 0 && holder[static_cast<std::size_t>(targetOf[m])] < 0,
                     "sparseImprove: needs distinct targets");
    holder[static_cast<std::size_t>(targetOf[m])] = static_cast<int>(m);
  }
  bool any = false;
  for (int pass = 0; pass < 100 && improveBySwaps(centroids, targets, cand, targetOf, holder); ++pass) any = true;
  return any;
}

}  // namespace swarmtrack
