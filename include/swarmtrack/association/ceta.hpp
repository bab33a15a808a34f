#pragma once
// CETA (paper §III-A, Algorithm 1; SPEC §3): density-peak sub-swarm division.
// Local density rho (eq. 2) with cutoff d_c, distance to denser UAVs delta
// (eq. 3), eta = rho * delta (eq. 4); the M largest eta are the centres and
// every other UAV joins its nearest centre. One pass, no iteration.

#include "swarmtrack/association/clusterer.hpp"

#include <vector>

namespace swarmtrack {

/// Which UAV counts as "denser" in eq. (3) (`association.ceta.ties`):
/// kIndex: j denser than i if rho_j > rho_i, or rho_j == rho_i and j < i (CFSFDP);
/// kStrict: literal eq. (3), only rho_j > rho_i; every top-density UAV gets its max distance.
using TieRule = config::CetaTies;

/// How rho and delta are searched. Both give identical results.
enum class PeakSearch {
  kAutomatic,   ///< brute force for small N, cell list beyond
  kBruteForce,  ///< all pairs, O(N^2)
  kCellList,    ///< uniform grid with cells >= d_c, brute-force fallback for local maxima
};

/// eqs. (2)-(4) for every UAV.
struct DensityPeaks {
  double dc = 0.0;            ///< cutoff distance d_c, m
  std::vector<int> rho;       ///< eq. (2): UAVs strictly closer than d_c
  std::vector<double> delta;  ///< eq. (3), m
  std::vector<double> eta;    ///< eq. (4), rho * delta
};

/// The cutoff d_c: the k-th smallest of the P = N(N-1)/2 pairwise distances,
/// k = max(1, round(quantile * P)) (CFSFDP's reference code). For N above
/// `exactLimit` the same rank rule is applied to `samples` pairs drawn
/// uniformly with replacement; the estimate's rank in the full distribution
/// then has standard deviation sqrt(q (1 - q) / samples) (about 3e-4 for
/// q = 0.02, S = 2e5: the 2 % quantile becomes 2 +- 0.06 % at 95 %).
double cutoffDistance(const Points& points, double quantile, int exactLimit, int samples, Rng& rng);

/// The cutoff d_c for an expected neighbour count k (`density: knn`): the
/// rank rule on the ordered pairs (i, j), i one of `samples` UAVs drawn
/// uniformly with replacement (every UAV once if samples >= N), j != i,
/// at rank round(k * samples), from each sampled UAV's ceil(4k) + 4 nearest
/// others (KD-tree). The same rule as cutoffDistance with the quantile
/// q = k / (N - 1), so that the mean rho is k at any N instead of q (N - 1).
double knnCutoffDistance(const Points& points, double neighbours, int samples, Rng& rng);

/// Whether `density` (auto: from knn_above UAVs on) takes d_c from the neighbour count.
bool usesKnnCutoff(const config::CetaConfig& config, Eigen::Index uavs);

/// d_c as CETA takes it for these UAVs (0 below 2 UAVs).
double cetaCutoff(const config::CetaConfig& config, const Points& uavs, Rng& rng);

/// rho, delta and eta for the given d_c (eqs. 2-4).
DensityPeaks densityPeaks(const Points& points, double dc, TieRule ties, PeakSearch search = PeakSearch::kAutomatic);

/// Each UAV's nearest centre row, first minimum (the larger eta) on a tie: the all-pairs scan.
std::vector<int> nearestCentreScan(const Points& uavs, const Points& centres);

/// The M centre UAVs: largest eta first, ties to the lower index.
std::vector<int> selectCentres(const std::vector<double>& eta, int groups);

class CetaClusterer final : public Clusterer {
 public:
  static constexpr std::string_view kName = "ceta";
  static constexpr std::string_view kDescription =
      "CETA density peaks (paper Alg. 1): M largest rho*delta are centres, nearest-centre assignment";

  explicit CetaClusterer(config::CetaConfig config);
  [[nodiscard]] std::string_view name() const override { return kName; }
  [[nodiscard]] Clustering cluster(const Points& uavs, int groups, Rng& rng) const override;

  /// cluster() with its intermediate quantities (d_c, rho, delta, eta, centre UAVs).
  [[nodiscard]] Clustering cluster(const Points& uavs, int groups, Rng& rng, DensityPeaks& peaks,
                                   std::vector<int>& centreUavs) const;

  [[nodiscard]] const config::CetaConfig& config() const { return config_; }
  [[nodiscard]] TieRule ties() const { return ties_; }

 private:
  config::CetaConfig config_;
  TieRule ties_;
};

}  // namespace swarmtrack
