#pragma once
// Sub-swarm -> target matching (SPEC §3) and the helpers around it.

#include "swarmtrack/core/types.hpp"

#include <Eigen/Core>

#include <vector>

namespace swarmtrack {

/// An assignment of rows to columns.
struct Matching {
  std::vector<int> columnOfRow;  ///< column of every row (all distinct)
  double cost = 0.0;             ///< summed cost of the chosen entries
};

/// Minimum-cost assignment (Hungarian method with potentials, O(R^2 C)) of
/// every row of an R x C cost matrix, R <= C, to a distinct column. Exact.
/// Throws InternalError if R > C or a cost is not finite.
Matching hungarian(const Eigen::MatrixXd& cost);

/// The paper's literal rule: each row takes its cheapest column (ties: lower
/// index); columns may repeat or stay unused.
Matching nearestColumns(const Eigen::MatrixXd& cost);

/// Euclidean distances between the rows of `a` (R x 3) and of `b` (C x 3).
Eigen::MatrixXd distanceMatrix(const Points& a, const Points& b);

/// Centroids (eq. 5) of `groups` groups; an empty group's centroid is NaN.
Points centroidsOf(const Points& points, const std::vector<int>& labels, int groups);

/// Sizes of the groups.
std::vector<int> groupSizes(const std::vector<int>& labels, int groups);

}  // namespace swarmtrack
