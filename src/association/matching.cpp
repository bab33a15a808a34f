// Sub-swarm -> target matching and the re-association trigger (SPEC §3).
#include "swarmtrack/association/matching.hpp"

#include "swarmtrack/association/clusterer.hpp"
#include "swarmtrack/association/sparse_matching.hpp"
#include "swarmtrack/core/check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmtrack {

Matching hungarian(const Eigen::MatrixXd& cost) {
  // Shortest augmenting paths with row/column potentials (Kuhn-Munkres in the
  // O(R^2 C) form); 1-based arrays, column 0 is the virtual start.
  const auto rows = static_cast<int>(cost.rows());
  const auto cols = static_cast<int>(cost.cols());
  SWARMTRACK_CHECK(rows <= cols, "hungarian: more rows than columns");
  SWARMTRACK_CHECK(cost.allFinite(), "hungarian: costs must be finite");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> u(static_cast<std::size_t>(rows) + 1, 0.0);
  std::vector<double> v(static_cast<std::size_t>(cols) + 1, 0.0);
  std::vector<int> rowOfCol(static_cast<std::size_t>(cols) + 1, 0);
  std::vector<int> way(static_cast<std::size_t>(cols) + 1, 0);
  std::vector<double> minv(static_cast<std::size_t>(cols) + 1);
  std::vector<char> used(static_cast<std::size_t>(cols) + 1);
  for (int i = 1; i <= rows; ++i) {
    rowOfCol[0] = i;
    int j0 = 0;
    std::fill(minv.begin(), minv.end(), kInf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[static_cast<std::size_t>(j0)] = 1;
      const int i0 = rowOfCol[static_cast<std::size_t>(j0)];
      double delta = kInf;
      int j1 = 0;
      for (int j = 1; j <= cols; ++j) {
        if (used[static_cast<std::size_t>(j)]) continue;
        const double reduced = cost(i0 - 1, j - 1) - u[static_cast<std::size_t>(i0)] - v[static_cast<std::size_t>(j)];
        if (reduced < minv[static_cast<std::size_t>(j)]) {
          minv[static_cast<std::size_t>(j)] = reduced;
          way[static_cast<std::size_t>(j)] = j0;
        }
        if (minv[static_cast<std::size_t>(j)] < delta) {
          delta = minv[static_cast<std::size_t>(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= cols; ++j) {
        if (used[static_cast<std::size_t>(j)]) {
          u[static_cast<std::size_t>(rowOfCol[static_cast<std::size_t>(j)])] += delta;
          v[static_cast<std::size_t>(j)] -= delta;
        } else {
          minv[static_cast<std::size_t>(j)] -= delta;
        }
      }
      j0 = j1;
    } while (rowOfCol[static_cast<std::size_t>(j0)] != 0);
    do {
      const int j1 = way[static_cast<std::size_t>(j0)];
      rowOfCol[static_cast<std::size_t>(j0)] = rowOfCol[static_cast<std::size_t>(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  Matching result;
  result.columnOfRow.assign(static_cast<std::size_t>(rows), -1);
  for (int j = 1; j <= cols; ++j) {
    const int i = rowOfCol[static_cast<std::size_t>(j)];
    if (i > 0) result.columnOfRow[static_cast<std::size_t>(i - 1)] = j - 1;
  }
  for (int i = 0; i < rows; ++i) result.cost += cost(i, result.columnOfRow[static_cast<std::size_t>(i)]);
  return result;
}

Matching nearestColumns(const Eigen::MatrixXd& cost) {
  SWARMTRACK_CHECK(cost.cols() >= 1, "nearest: no columns");
  Matching result;
  result.columnOfRow.resize(static_cast<std::size_t>(cost.rows()));
  for (Eigen::Index i = 0; i < cost.rows(); ++i) {
    Eigen::Index best = 0;
    result.cost += cost.row(i).minCoeff(&best);  // first minimum: ties to the lower index
    result.columnOfRow[static_cast<std::size_t>(i)] = static_cast<int>(best);
  }
  return result;
}

Eigen::MatrixXd distanceMatrix(const Points& a, const Points& b) {
  Eigen::MatrixXd d(a.rows(), b.rows());
  for (Eigen::Index j = 0; j < b.rows(); ++j) d.col(j) = (a.rowwise() - b.row(j)).rowwise().norm();
  return d;
}

std::vector<int> groupSizes(const std::vector<int>& labels, int groups) {
  std::vector<int> sizes(static_cast<std::size_t>(groups), 0);
  for (int label : labels) {
    SWARMTRACK_CHECK(label >= 0 && label < groups, "label outside 0..M-1");
    ++sizes[static_cast<std::size_t>(label)];
  }
  return sizes;
}

Points centroidsOf(const Points& points, const std::vector<int>& labels, int groups) {
  SWARMTRACK_CHECK(static_cast<Eigen::Index>(labels.size()) == points.rows(), "centroids: one label per point");
  const std::vector<int> sizes = groupSizes(labels, groups);
  Points centroids = Points::Zero(groups, 3);
  for (Eigen::Index i = 0; i < points.rows(); ++i) centroids.row(labels[static_cast<std::size_t>(i)]) += points.row(i);
  for (int m = 0; m < groups; ++m) {
    if (sizes[static_cast<std::size_t>(m)] > 0) {
      centroids.row(m) /= sizes[static_cast<std::size_t>(m)];  // eq. (5)
    } else {
      centroids.row(m).setConstant(std::numeric_limits<double>::quiet_NaN());
    }
  }
  return centroids;
}

namespace {

// Centroid-target distances; an empty sub-swarm costs nothing wherever it goes.
Eigen::MatrixXd matchingCost(const Points& uavs, const std::vector<int>& subswarm, int groups, const Points& targets) {
  const Points centroids = centroidsOf(uavs, subswarm, groups);
  Eigen::MatrixXd cost = distanceMatrix(centroids, targets);
  for (Eigen::Index m = 0; m < cost.rows(); ++m) {
    if (!cost.row(m).allFinite()) cost.row(m).setZero();
  }
  return cost;
}

bool useNearest(const config::AssociationConfig& config) { return config.match == config::MatchRule::kNearest; }

// The sub-swarms' (centroids') targets, matched afresh: sparse above the dense limit, else on the full cost.
std::vector<int> matchFromScratch(const Association& a, const Points& uavs, const Points& targets, bool nearest) {
  const auto groups = static_cast<int>(targets.rows());
  if (!nearest && groups > kDenseMatchLimit) return sparseMatching(a.centroids, targets);
  const Eigen::MatrixXd cost = matchingCost(uavs, a.subswarm, groups, targets);
  return (nearest ? nearestColumns(cost) : hungarian(cost)).columnOfRow;
}

// Each UAV's target from its sub-swarm's.
void assignUavs(Association& a) {
  a.targetOfUav.resize(a.subswarm.size());
  for (std::size_t i = 0; i < a.subswarm.size(); ++i) {
    a.targetOfUav[i] = a.targetOfSubswarm[static_cast<std::size_t>(a.subswarm[i])];
  }
}

}  // namespace

Association associate(const Clusterer& clusterer, const config::AssociationConfig& config, const Points& uavs,
                      const Points& targets, Rng& rng) {
  const auto groups = static_cast<int>(targets.rows());
  SWARMTRACK_CHECK(groups >= 1, "associate: no targets");
  const bool nearest = useNearest(config);
  Clustering clustering = clusterer.cluster(uavs, groups, rng);
  Association result;
  result.subswarm = std::move(clustering.labels);
  result.centroids = centroidsOf(uavs, result.subswarm, groups);
  result.targetOfSubswarm = matchFromScratch(result, uavs, targets, nearest);
  assignUavs(result);
  return result;
}

bool reassociationNeeded(const Association& current, const config::AssociationConfig& config, const Points& uavs,
                         const Points& targets) {
  const bool nearest = useNearest(config);
  if (config.every_step) return true;
  const auto groups = static_cast<int>(current.targetOfSubswarm.size());
  SWARMTRACK_CHECK(targets.rows() == groups, "reassociationNeeded: one target per sub-swarm expected");
  if (!nearest && groups > kDenseMatchLimit) {
    return sparseImprovable(centroidsOf(uavs, current.subswarm, groups), targets, current.targetOfSubswarm);
  }
  const Eigen::MatrixXd cost = matchingCost(uavs, current.subswarm, groups, targets);
  // Ties are not a reason to re-associate: require a gain above round-off.
  constexpr double kRelativeTolerance = 1e-9;
  if (nearest) {
    // The paper's criterion: some sub-swarm's target is not its nearest one.
    for (int m = 0; m < groups; ++m) {
      const int target = current.targetOfSubswarm[static_cast<std::size_t>(m)];
      if (target < 0) return true;
      const double best = cost.row(m).minCoeff();
      if (cost(m, target) > best + kRelativeTolerance * std::max(1.0, best)) return true;
    }
    return false;
  }
  double assigned = 0.0;
  for (int m = 0; m < groups; ++m) {
    const int target = current.targetOfSubswarm[static_cast<std::size_t>(m)];
    if (target < 0) return true;
    assigned += cost(m, target);
  }
  const double optimal = hungarian(cost).cost;
  return assigned > optimal + kRelativeTolerance * std::max(1.0, optimal);
}

int triggerInterval(const config::AssociationConfig& config, Eigen::Index uavs) {
  if (config.check_every > 0) return config.check_every;
  return uavs >= config.rematch_above ? 10 : 1;
}

bool reassociationDue(const config::AssociationConfig& config, Eigen::Index uavs, int step) {
  return config.every_step || step % triggerInterval(config, uavs) == 0;
}

bool rematchesOnly(const config::AssociationConfig& config, Eigen::Index uavs) {
  return config.refresh == config::Refresh::kRematch ||
         (config.refresh == config::Refresh::kAuto && uavs >= config.rematch_above);
}

Association refreshAssociation(const Association& current, const Clusterer& clusterer,
                               const config::AssociationConfig& config, const Points& uavs, const Points& targets,
                               Rng& rng) {
  if (!rematchesOnly(config, uavs.rows())) return associate(clusterer, config, uavs, targets, rng);
  const auto groups = static_cast<int>(targets.rows());
  SWARMTRACK_CHECK(static_cast<int>(current.targetOfSubswarm.size()) == groups,
                   "refreshAssociation: one target per sub-swarm expected");
  Association result;
  result.subswarm = current.subswarm;
  result.centroids = centroidsOf(uavs, result.subswarm, groups);
  const bool nearest = useNearest(config);
  const bool distinct =
      std::none_of(current.targetOfSubswarm.begin(), current.targetOfSubswarm.end(), [](int t) { return t < 0; });
  if (!nearest && groups > kDenseMatchLimit && distinct) {
    result.targetOfSubswarm = current.targetOfSubswarm;  // few swaps: few sub-swarms change target
    sparseImprove(result.centroids, targets, result.targetOfSubswarm);
  } else {
    result.targetOfSubswarm = matchFromScratch(result, uavs, targets, nearest);
  }
  assignUavs(result);
  return result;
}

}  // namespace swarmtrack
