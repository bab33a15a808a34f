#pragma once
// Clusterers compared on the same deployments (Table III, SPEC §7 T3).

#include "swarmtrack/association/clusterer.hpp"
#include "swarmtrack/world/world.hpp"

#include <string>
#include <vector>

namespace swarmtrack {

/// A clusterer with its settings, under a label for tables.
struct ClustererSetting {
  std::string label;                 ///< e.g. "ceta (index)"
  config::AssociationConfig config;  ///< `clusterer` names the variant
};

/// Table III's five settings on top of `base`: CETA with ties index and
/// strict, k-means with kmeans++ and random init, FCM.
std::vector<ClustererSetting> table3Settings(const config::AssociationConfig& base);

/// Launch group of every UAV of a clustered deployment (deployUavs' layout:
/// groups of floor(N/G), the first N mod G one larger); empty otherwise.
std::vector<int> launchGroups(const config::WorldConfig& world);

/// How one partition of one deployment scores.
struct PartitionScore {
  int iterations = 0;       ///< the method's iteration count
  double sse = 0.0;         ///< eq. (35)
  double silhouette = 0.0;  ///< eq. (36)
  int centreGroups = -1;    ///< distinct launch groups among the UAVs nearest the M centres (-1: no groups)
  bool recovered = false;   ///< partition equals the launch groups up to relabelling
  int topDensityTies = -1;  ///< CETA: UAVs sharing the largest rho (-1: other methods)
};

/// Scores a partition (labels, centres) against the launch groups (may be empty).
PartitionScore scorePartition(const Points& uavs, const Clustering& clustering, int groups,
                              const std::vector<int>& launch);

/// One deployment, every setting.
struct ComparisonRun {
  Points uavs;
  std::vector<Clustering> partitions;  ///< one per setting
  std::vector<PartitionScore> scores;  ///< one per setting
};

/// Deploys run `run` of `seed` (stream "deployment", via makeInitialState)
/// and clusters it into M = targets groups with every setting; each setting
/// gets its own copy of stream (seed, run, "association").
ComparisonRun compareClusterers(const config::WorldConfig& world, const std::vector<ClustererSetting>& settings,
                                std::uint64_t seed, std::uint64_t run);

}  // namespace swarmtrack
