#pragma once
// Tunables of the k-means baseline clusterer (Table III).

#include "swarmtrack/core/config/archive.hpp"

#include <string>

namespace swarmtrack::config {

/// Initial centres.
enum class KmeansInit { kPlusPlus, kRandom };
inline constexpr std::array<Named<KmeansInit>, 2> kKmeansInitNames{
    {{"kmeans++", KmeansInit::kPlusPlus}, {"random", KmeansInit::kRandom}}};

struct KmeansConfig {
  KmeansInit init = KmeansInit::kPlusPlus;  ///< kmeans++ | random
  int local_trials = 0;                     ///< kmeans++ candidates per centre; 0: 2 + floor(ln M) (sklearn), 1: plain
  int max_iterations = 1000;                ///< Lloyd iterations cap (convergence: no label changes)

  template <class A>
  void visit(A& a) {
    a.choice("init", init, kKmeansInitNames, "initial centres");
    a.field("local_trials", local_trials,
            "kmeans++ candidates per centre (greedy kmeans++); 0: 2 + floor(ln M) as scikit-learn, 1: plain",
            atLeast(0));
    a.field("max_iterations", max_iterations, "Lloyd iterations cap", atLeast(1));
  }
  bool operator==(const KmeansConfig&) const = default;
};

}  // namespace swarmtrack::config
