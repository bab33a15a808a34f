#pragma once
// Sub-swarm -> target matching for many targets (src/association/sparse_matching.cpp).

#include "swarmtrack/core/types.hpp"

#include <vector>

namespace swarmtrack {

/// Above this many targets the one-to-one matching is sparseMatching, not the Hungarian method.
inline constexpr int kDenseMatchLimit = 256;

/// One target per sub-swarm (centroid rows; NaN rows are empty sub-swarms):
/// greedy over each centroid's nearest targets, then improving pair swaps.
/// O(M log M); locally optimal.
std::vector<int> sparseMatching(const Points& centroids, const Points& targets);

/// For each point, the nearest centre row (lowest row on a tie), by KD-tree:
/// the nearest-centre scan of the clusterers for many centres.
std::vector<int> nearestRows(const Points& points, const Points& centres);

/// Whether a pair swap among the candidates lowers the total distance of `targetOf`.
bool sparseImprovable(const Points& centroids, const Points& targets, const std::vector<int>& targetOf);

/// Applies improving pair swaps among the candidates to `targetOf` (every
/// entry a distinct target) until none is left (at most 100 passes); whether any was applied.
bool sparseImprove(const Points& centroids, const Points& targets, std::vector<int>& targetOf);

}  // namespace swarmtrack
