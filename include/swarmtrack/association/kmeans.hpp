#pragma once
// k-means baseline of Table III: Lloyd's algorithm to convergence (no label
// changes), initialised by greedy k-means++ (Arthur & Vassilvitskii 2007, with
// scikit-learn's local trials) or by M distinct random UAVs (Forgy).

#include "swarmtrack/association/clusterer.hpp"

#include <vector>

namespace swarmtrack {

/// Result of Lloyd's iterations from given centres.
struct LloydResult {
  Clustering clustering;          ///< labels, final centres (member means), iterations
  std::vector<double> objective;  ///< sum of squared distances to the assigned centre after each assignment
  bool converged = false;         ///< false when max_iterations was hit
};

/// Lloyd from `initialCentres` (M x 3). One iteration = assign every point to
/// its nearest centre (ties: lower index), then move centres to member means;
/// it stops at the first assignment that changes no label, which is counted
/// (as scikit-learn's n_iter_). An emptied cluster's centre moves to the point
/// farthest from its assigned centre (scikit-learn's rule).
LloydResult lloyd(const Points& points, const Points& initialCentres, int maxIterations);

/// Greedy k-means++ seeding (scikit-learn's `kmeans_plusplus`): first centre
/// uniform; each next one: draw `localTrials` candidates with probability
/// proportional to D^2 (squared distance to the nearest chosen centre) and keep
/// the one that lowers sum D^2 most. localTrials = 1 is plain k-means++;
/// 0 means 2 + floor(ln M).
Points kmeansPlusPlusCentres(const Points& points, int groups, Rng& rng, int localTrials = 0);

/// M distinct points chosen uniformly.
Points randomCentres(const Points& points, int groups, Rng& rng);

class KmeansClusterer final : public Clusterer {
 public:
  static constexpr std::string_view kName = "kmeans";
  static constexpr std::string_view kDescription =
      "k-means baseline (Table III): Lloyd to convergence from kmeans++ or random centres";

  explicit KmeansClusterer(config::KmeansConfig config);
  [[nodiscard]] std::string_view name() const override { return kName; }
  [[nodiscard]] Clustering cluster(const Points& uavs, int groups, Rng& rng) const override;
  [[nodiscard]] const config::KmeansConfig& config() const { return config_; }

 private:
  config::KmeansConfig config_;
  bool plusPlus_;
};

}  // namespace swarmtrack
