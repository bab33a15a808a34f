#pragma once
// Partition quality metrics of Table III (paper §IV-A).

#include "swarmtrack/core/types.hpp"

#include <vector>

namespace swarmtrack {

/// SSE (eq. 35): summed squared distance of every point to its group's
/// centroid (eq. 5). Empty groups contribute nothing.
double sumSquaredErrors(const Points& points, const std::vector<int>& labels, int groups);

/// Per-point silhouette (eq. 36) as scikit-learn defines it:
/// s = (b - a) / max(a, b), a = mean distance to the other members of the
/// point's group, b = smallest mean distance to another non-empty group;
/// s = 0 for a point alone in its group (and when a = b = 0).
std::vector<double> silhouetteSamples(const Points& points, const std::vector<int>& labels, int groups);

/// Mean silhouette over all points (sklearn.metrics.silhouette_score).
/// Throws InternalError unless 2 <= non-empty groups <= N - 1, as sklearn refuses.
double silhouetteScore(const Points& points, const std::vector<int>& labels, int groups);

}  // namespace swarmtrack
