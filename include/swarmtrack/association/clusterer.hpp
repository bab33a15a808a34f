#pragma once
// Target association (SPEC §3, Algorithm 1): the clusterer family (one
// interface, one registry) and the association built on it.

#include "swarmtrack/association/config.hpp"
#include "swarmtrack/core/registry.hpp"
#include "swarmtrack/core/rng.hpp"
#include "swarmtrack/core/types.hpp"

#include <memory>
#include <string_view>
#include <vector>

namespace swarmtrack {

/// A partition of the swarm into M sub-swarms.
struct Clustering {
  std::vector<int> labels;  ///< sub-swarm 0..M-1 of every UAV
  Points centres;           ///< M x 3 sub-swarm centres (CETA: the centre UAVs; k-means/FCM: their centres)
  int iterations = 0;       ///< iterations the method took (CETA: 1)
};

/// Divides N points into M groups. Implementations are immutable after
/// construction; randomness comes only from the Rng argument.
class Clusterer {
 public:
  virtual ~Clusterer() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  [[nodiscard]] virtual Clustering cluster(const Points& uavs, int groups, Rng& rng) const = 0;
};

/// The clusterer variants by config name; each variant's file defines its entry.
using ClustererRegistry = Registry<Clusterer, const config::AssociationConfig&>;
const ClustererRegistry& clustererRegistry();

/// The clusterer named by `association.clusterer`, with its tunables.
std::unique_ptr<Clusterer> makeClusterer(const config::AssociationConfig& config);

/// Sub-swarms matched to targets, and what follows per UAV.
struct Association {
  std::vector<int> subswarm;          ///< sub-swarm of every UAV
  std::vector<int> targetOfSubswarm;  ///< target tracked by each sub-swarm (-1: none, `nearest` rule only)
  std::vector<int> targetOfUav;       ///< target of every UAV
  Points centroids;                   ///< M x 3 centroids, eq. (5)
};

/// Clusters, computes centroids (eq. 5) and matches sub-swarms to targets
/// with `config.match` (hungarian | nearest).
Association associate(const Clusterer& clusterer, const config::AssociationConfig& config, const Points& uavs,
                      const Points& targets, Rng& rng);

/// The re-association trigger of SPEC §3: true when the current sub-swarm →
/// target assignment is no longer the optimal matching for the sub-swarms'
/// current centroids (always true with `every_step`).
bool reassociationNeeded(const Association& current, const config::AssociationConfig& config, const Points& uavs,
                         const Points& targets);

/// Steps between two checks of the trigger (`check_every`; 0 = auto: 10 from
/// rematch_above UAVs on, else 1, every step as the paper).
int triggerInterval(const config::AssociationConfig& config, Eigen::Index uavs);

/// Whether the trigger is checked after step `step` (steps since the start):
/// every triggerInterval-th step, and every step with `every_step`.
bool reassociationDue(const config::AssociationConfig& config, Eigen::Index uavs, int step);

/// Whether `refresh` (auto: from rematch_above UAVs on) keeps the sub-swarms when the trigger fires.
bool rematchesOnly(const config::AssociationConfig& config, Eigen::Index uavs);

/// The association after the trigger fired (`association.refresh`): recluster
/// = associate() afresh (the paper); rematch = the current sub-swarms, their
/// centroids at the current positions, and a new matching: the Hungarian
/// method (M <= kDenseMatchLimit), the current matching improved by pair
/// swaps until none is left (sparse), or each to its nearest target (`nearest`).
/// rematch draws nothing from `rng`.
Association refreshAssociation(const Association& current, const Clusterer& clusterer,
                               const config::AssociationConfig& config, const Points& uavs, const Points& targets,
                               Rng& rng);

}  // namespace swarmtrack
