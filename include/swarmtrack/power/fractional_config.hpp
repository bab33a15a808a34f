#pragma once
// Tunables of fractional power control.

#include "swarmtrack/core/config/archive.hpp"

namespace swarmtrack::config {

struct FractionalConfig {
  double exponent = 0.5;             ///< s in p = p_max (g/g_ref)^(-s)
  double reference_distance = 10.0;  ///< g_ref = mean gain Omega d^-alpha at this distance, m

  template <class A>
  void visit(A& a) {
    a.field("exponent", exponent, "s, compensation exponent", nonNegative());
    a.field("reference_distance", reference_distance, "g_ref distance, m", positive());
  }
  bool operator==(const FractionalConfig&) const = default;
};

}  // namespace swarmtrack::config
