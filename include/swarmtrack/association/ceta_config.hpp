#pragma once
// Tunables of the CETA clusterer (Algorithm 1, eqs. 2-4).

#include "swarmtrack/core/config/archive.hpp"

#include <string>

namespace swarmtrack::config {

/// Density tie rule in eq. (3).
enum class CetaTies { kIndex, kStrict };
inline constexpr std::array<Named<CetaTies>, 2> kCetaTiesNames{
    {{"index", CetaTies::kIndex}, {"strict", CetaTies::kStrict}}};

struct CetaConfig {
  CetaTies ties = CetaTies::kIndex;  ///< index (CFSFDP tie break) | strict (literal eq. 3)
  double dc_quantile = 0.02;         ///< d_c = this quantile of pairwise distances (paper: "first 2 %")
  int exact_quantile_limit = 3000;   ///< above this N, d_c is a sampled quantile
  int quantile_samples = 200000;     ///< random pairs for the sampled d_c (rank error sd sqrt(q(1-q)/S))

  template <class A>
  void visit(A& a) {
    a.choice("ties", ties, kCetaTiesNames, "density tie rule in eq. (3)");
    a.field("dc_quantile", dc_quantile, "d_c as a quantile of pairwise distances", between(0.0, 1.0));
    a.field("exact_quantile_limit", exact_quantile_limit, "N above which d_c is sampled", atLeast(2));
    a.field("quantile_samples", quantile_samples, "random pairs drawn for the sampled d_c", atLeast(100));
  }
  bool operator==(const CetaConfig&) const = default;
};

}  // namespace swarmtrack::config
