#pragma once
// Tunables of the CETA clusterer (Algorithm 1, eqs. 2-4).

#include "swarmtrack/core/config/archive.hpp"

#include <string>

namespace swarmtrack::config {

/// Density tie rule in eq. (3).
enum class CetaTies { kIndex, kStrict };
inline constexpr std::array<Named<CetaTies>, 2> kCetaTiesNames{
    {{"index", CetaTies::kIndex}, {"strict", CetaTies::kStrict}}};

/// How d_c is chosen (`association.ceta.density`): exact = the dc_quantile
/// rule (eq. 2 as in the paper); knn = d_c for a fixed expected neighbour
/// count (docs/model.md §2, "Large swarms"); auto = knn from knn_above UAVs on.
enum class CetaDensity { kAuto, kExact, kKnn };
inline constexpr std::array<Named<CetaDensity>, 3> kCetaDensityNames{
    {{"auto", CetaDensity::kAuto}, {"exact", CetaDensity::kExact}, {"knn", CetaDensity::kKnn}}};

struct CetaConfig {
  CetaTies ties = CetaTies::kIndex;          ///< index (CFSFDP tie break) | strict (literal eq. 3)
  double dc_quantile = 0.02;                 ///< d_c = this quantile of pairwise distances (paper: "first 2 %")
  int exact_quantile_limit = 3000;           ///< above this N, d_c is a sampled quantile
  int quantile_samples = 200000;             ///< random pairs for the sampled d_c (rank error sd sqrt(q(1-q)/S))
  CetaDensity density = CetaDensity::kAuto;  ///< exact | knn | auto (knn from knn_above UAVs on)
  int knn_above = 5000;                      ///< auto: knn from this many UAVs on
  double knn_neighbours = 2.0;               ///< knn: expected neighbours within d_c (paper: 0.02 * 99)
  int knn_samples = 4096;                    ///< knn: UAVs sampled to estimate d_c

  template <class A>
  void visit(A& a) {
    a.choice("ties", ties, kCetaTiesNames, "density tie rule in eq. (3)");
    a.field("dc_quantile", dc_quantile, "d_c as a quantile of pairwise distances", between(0.0, 1.0));
    a.field("exact_quantile_limit", exact_quantile_limit, "N above which d_c is sampled", atLeast(2));
    a.field("quantile_samples", quantile_samples, "random pairs drawn for the sampled d_c", atLeast(100));
    a.choice("density", density, kCetaDensityNames, "d_c rule: exact quantile | knn neighbour count | auto");
    a.field("knn_above", knn_above, "auto: N from which d_c comes from knn_neighbours", atLeast(2));
    a.field("knn_neighbours", knn_neighbours, "knn: expected neighbours within d_c", between(0.5, 1000.0));
    a.field("knn_samples", knn_samples, "knn: UAVs sampled to estimate d_c", atLeast(16));
  }
  bool operator==(const CetaConfig&) const = default;
};

}  // namespace swarmtrack::config
