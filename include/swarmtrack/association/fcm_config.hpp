#pragma once
// Tunables of the fuzzy c-means baseline clusterer (Table III).

#include "swarmtrack/core/config/archive.hpp"

#include <string>

namespace swarmtrack::config {

struct FcmConfig {
  double fuzzifier = 2.0;     ///< m > 1 (2 in the paper's baseline)
  double tolerance = 1e-5;    ///< stop when the max membership change is below this
  int max_iterations = 1000;  ///< iteration cap

  template <class A>
  void visit(A& a) {
    a.field("fuzzifier", fuzzifier, "fuzzifier (> 1)", greaterThan(1.0));
    a.field("tolerance", tolerance, "membership change tolerance", positive());
    a.field("max_iterations", max_iterations, "iteration cap", atLeast(1));
  }
  bool operator==(const FcmConfig&) const = default;
};

}  // namespace swarmtrack::config
