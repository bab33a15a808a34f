// k-means baseline of Table III (paper §IV-A, ref. [04]).
#include "swarmtrack/association/kmeans.hpp"

#include "swarmtrack/core/check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace swarmtrack {

namespace {

inline double squaredDistanceTo(const Points& points, Eigen::Index i, const Points& centres, Eigen::Index c) {
  const double dx = points(i, 0) - centres(c, 0);
  const double dy = points(i, 1) - centres(c, 1);
  const double dz = points(i, 2) - centres(c, 2);
  return dx * dx + dy * dy + dz * dz;
}

void checkArguments(const Points& points, int groups, const char* who) {
  SWARMTRACK_CHECK(groups >= 1 && groups <= points.rows(), std::string(who) + ": need 1 <= M <= N");
}

// Moves the points farthest from their centres (from groups with more than
// one member) into the empty groups. Returns true if anything moved.
bool fillEmptyGroups(const Points& points, const Points& centres, std::vector<int>& labels, int groups) {
  std::vector<int> sizes(static_cast<std::size_t>(groups), 0);
  for (int label : labels) ++sizes[static_cast<std::size_t>(label)];
  if (std::find(sizes.begin(), sizes.end(), 0) == sizes.end()) return false;
  std::vector<Index> order(labels.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> d2(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    d2[i] = squaredDistanceTo(points, static_cast<Eigen::Index>(i), centres, labels[i]);
  }
  std::stable_sort(order.begin(), order.end(), [&d2](Index a, Index b) {
    return d2[static_cast<std::size_t>(a)] > d2[static_cast<std::size_t>(b)];
  });
  std::size_t next = 0;
  for (int g = 0; g < groups; ++g) {
    if (sizes[static_cast<std::size_t>(g)] > 0) continue;
    while (sizes[static_cast<std::size_t>(labels[static_cast<std::size_t>(order[next])])] < 2) ++next;
    const auto i = static_cast<std::size_t>(order[next++]);
    --sizes[static_cast<std::size_t>(labels[i])];
    labels[i] = g;
    sizes[static_cast<std::size_t>(g)] = 1;
  }
  return true;
}

// Assignment (ties: lower centre index): each point's label and squared
// distance to its centre. Returns how many labels changed; adds the squared
// distances to `objective` in point order.
int assignToNearest(const Points& points, const Points& centres, std::vector<int>& labels, std::vector<double>& d2,
                    double& objective) {
  const auto groups = static_cast<int>(centres.rows());
  int changed = 0;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    int label = 0;
    for (int c = 0; c < groups; ++c) {
      const double value = squaredDistanceTo(points, i, centres, c);
      if (value < best) {
        best = value;
        label = c;
      }
    }
    auto& current = labels[static_cast<std::size_t>(i)];
    if (current != label) ++changed;
    current = label;
    d2[static_cast<std::size_t>(i)] = best;
    objective += best;
  }
  return changed;
}

// Update: each non-empty group's centre moves to its member mean (`sums` and
// `counts` keep the members' sums and sizes). Returns how many groups are empty.
int moveToMeans(const Points& points, const std::vector<int>& labels, Points& centres, Points& sums,
                std::vector<int>& counts) {
  sums.setZero();
  std::fill(counts.begin(), counts.end(), 0);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const int label = labels[static_cast<std::size_t>(i)];
    sums.row(label) += points.row(i);
    ++counts[static_cast<std::size_t>(label)];
  }
  int empty = 0;
  for (int c = 0; c < static_cast<int>(centres.rows()); ++c) {
    if (counts[static_cast<std::size_t>(c)] > 0) {
      centres.row(c) = sums.row(c) / counts[static_cast<std::size_t>(c)];
    } else {
      ++empty;
    }
  }
  return empty;
}

// scikit-learn's relocation: an empty cluster's centre jumps to the point
// farthest from its centre, which leaves its old cluster's mean. `far` is
// scratch of one entry per point.
void relocateEmpty(const Points& points, const std::vector<int>& labels, const std::vector<double>& d2, Points& centres,
                   Points& sums, std::vector<int>& counts, std::vector<Index>& far) {
  std::iota(far.begin(), far.end(), 0);
  std::stable_sort(far.begin(), far.end(), [&d2](Index a, Index b) {
    return d2[static_cast<std::size_t>(a)] > d2[static_cast<std::size_t>(b)];
  });
  std::size_t next = 0;
  for (int c = 0; c < static_cast<int>(centres.rows()); ++c) {
    if (counts[static_cast<std::size_t>(c)] > 0) continue;
    const Index p = far[next++];
    const int old = labels[static_cast<std::size_t>(p)];
    centres.row(c) = points.row(p);
    sums.row(old) -= points.row(p);
    if (--counts[static_cast<std::size_t>(old)] > 0) {
      centres.row(old) = sums.row(old) / counts[static_cast<std::size_t>(old)];
    }
  }
}

// The member mean of each group (every group non-empty); `counts` is scratch.
Points memberMeans(const Points& points, const std::vector<int>& labels, int groups, std::vector<int>& counts) {
  Points centres = Points::Zero(groups, 3);
  std::fill(counts.begin(), counts.end(), 0);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const int label = labels[static_cast<std::size_t>(i)];
    centres.row(label) += points.row(i);
    ++counts[static_cast<std::size_t>(label)];
  }
  for (int c = 0; c < groups; ++c) centres.row(c) /= counts[static_cast<std::size_t>(c)];
  return centres;
}

}  // namespace

LloydResult lloyd(const Points& points, const Points& initialCentres, int maxIterations) {
  const Eigen::Index n = points.rows();
  const auto groups = static_cast<int>(initialCentres.rows());
  checkArguments(points, groups, "lloyd");
  LloydResult result;
  Points centres = initialCentres;
  std::vector<int> labels(static_cast<std::size_t>(n), -1);
  std::vector<double> d2(static_cast<std::size_t>(n), 0.0);
  Points sums(groups, 3);
  std::vector<int> counts(static_cast<std::size_t>(groups));
  std::vector<Index> far(static_cast<std::size_t>(n));
  int iterations = 0;
  for (int iteration = 1; iteration <= maxIterations; ++iteration) {
    iterations = iteration;
    double objective = 0.0;
    const int changed = assignToNearest(points, centres, labels, d2, objective);
    result.objective.push_back(objective);
    if (changed == 0) {
      result.converged = true;
      break;
    }
    if (moveToMeans(points, labels, centres, sums, counts) > 0)
      relocateEmpty(points, labels, d2, centres, sums, counts, far);
  }
  // Only with coincident points or no convergence can a group be empty here.
  fillEmptyGroups(points, centres, labels, groups);
  result.clustering.centres = memberMeans(points, labels, groups, counts);
  result.clustering.labels = std::move(labels);
  result.clustering.iterations = iterations;
  return result;
}

Points kmeansPlusPlusCentres(const Points& points, int groups, Rng& rng, int localTrials) {
  checkArguments(points, groups, "kmeans++");
  SWARMTRACK_CHECK(localTrials >= 0, "kmeans++: local trials must be >= 0");
  const int trials = localTrials > 0 ? localTrials : 2 + static_cast<int>(std::log(static_cast<double>(groups)));
  const Eigen::Index n = points.rows();
  const auto un = static_cast<std::size_t>(n);
  Points centres(groups, 3);
  std::vector<double> closest(un);     // D^2 to the nearest chosen centre
  std::vector<double> cumulative(un);  // running sum of D^2
  std::vector<double> candidate(un);   // D^2 if the current candidate were added
  std::vector<double> best(un);
  const Eigen::Index first = static_cast<Eigen::Index>(rng.uniformIndex(static_cast<std::uint64_t>(n)));
  centres.row(0) = points.row(first);
  for (Eigen::Index i = 0; i < n; ++i) closest[static_cast<std::size_t>(i)] = squaredDistanceTo(points, i, centres, 0);
  double potential = std::accumulate(closest.begin(), closest.end(), 0.0);
  for (int slot = 1; slot < groups; ++slot) {
    std::partial_sum(closest.begin(), closest.end(), cumulative.begin());
    double bestPotential = std::numeric_limits<double>::infinity();
    Eigen::Index bestIndex = 0;
    for (int t = 0; t < trials; ++t) {
      // First index whose running sum reaches the draw (numpy searchsorted, side left).
      const double draw = rng.uniform01() * potential;
      auto index =
          static_cast<Eigen::Index>(std::lower_bound(cumulative.begin(), cumulative.end(), draw) - cumulative.begin());
      index = std::min(index, n - 1);
      double sum = 0.0;
      for (Eigen::Index i = 0; i < n; ++i) {
        const double dx = points(i, 0) - points(index, 0);
        const double dy = points(i, 1) - points(index, 1);
        const double dz = points(i, 2) - points(index, 2);
        const double value = std::min(closest[static_cast<std::size_t>(i)], dx * dx + dy * dy + dz * dz);
        candidate[static_cast<std::size_t>(i)] = value;
        sum += value;
      }
      if (sum < bestPotential) {  // first best on ties, as numpy argmin
        bestPotential = sum;
        bestIndex = index;
        best.swap(candidate);
      }
    }
    centres.row(slot) = points.row(bestIndex);
    closest.swap(best);
    potential = bestPotential;
  }
  return centres;
}

Points randomCentres(const Points& points, int groups, Rng& rng) {
  checkArguments(points, groups, "random centres");
  std::vector<Eigen::Index> index(static_cast<std::size_t>(points.rows()));
  std::iota(index.begin(), index.end(), 0);
  Points centres(groups, 3);
  for (int c = 0; c < groups; ++c) {  // partial Fisher-Yates: M distinct points
    const auto j = static_cast<std::size_t>(c) + rng.uniformIndex(index.size() - static_cast<std::size_t>(c));
    std::swap(index[static_cast<std::size_t>(c)], index[j]);
    centres.row(c) = points.row(index[static_cast<std::size_t>(c)]);
  }
  return centres;
}

KmeansClusterer::KmeansClusterer(config::KmeansConfig config)
    : config_(std::move(config)), plusPlus_(config_.init == config::KmeansInit::kPlusPlus) {
  SWARMTRACK_CHECK(config_.local_trials >= 0, "kmeans.local_trials must be >= 0");
}

Clustering KmeansClusterer::cluster(const Points& uavs, int groups, Rng& rng) const {
  const Points initial =
      plusPlus_ ? kmeansPlusPlusCentres(uavs, groups, rng, config_.local_trials) : randomCentres(uavs, groups, rng);
  return lloyd(uavs, initial, config_.max_iterations).clustering;
}

namespace association_variants {

ClustererRegistry::Entry kmeansEntry() {
  return {KmeansClusterer::kName, KmeansClusterer::kDescription,
          [](const config::AssociationConfig& c) -> std::unique_ptr<Clusterer> {
            return std::make_unique<KmeansClusterer>(c.kmeans);
          }};
}

}  // namespace association_variants

}  // namespace swarmtrack
