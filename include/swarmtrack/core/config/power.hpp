#pragma once
// Power control parameters (SPEC §5, Algorithm 3).

#include "swarmtrack/core/config/archive.hpp"

#include <string>

namespace swarmtrack::config {

struct MfgSolverConfig {
  int max_iterations = 500;    ///< fixed-point iteration cap
  double tolerance = 1e-9;     ///< stop when the policy changes less than this (W, max norm)
  double damping = 0.5;        ///< relaxation weight of the new iterate

  template <class A>
  void visit(A& a) {
    a.field("max_iterations", max_iterations, "fixed-point iteration cap", atLeast(1));
    a.field("tolerance", tolerance, "policy change tolerance, W", positive());
    a.field("damping", damping, "relaxation weight of the new iterate", between(0.0, 1.0));
  }
  bool operator==(const MfgSolverConfig&) const = default;
};

struct FractionalConfig {
  double exponent = 0.5;             ///< s in p = p_max (g/g_ref)^(-s)
  double reference_distance = 10.0;  ///< g_ref = path gain at this distance, m

  template <class A>
  void visit(A& a) {
    a.field("exponent", exponent, "s, compensation exponent", nonNegative());
    a.field("reference_distance", reference_distance, "g_ref distance, m", positive());
  }
  bool operator==(const FractionalConfig&) const = default;
};

struct PowerConfig {
  std::string policy = "jamfg";      ///< jamfg | mfg_nojam | fractional | uniform
  double energy_max = 1.0;           ///< e0, J
  int energy_grid = 50;              ///< Z, energy grid points
  double energy_noise = 0.01;        ///< nu in de = -p dt + nu dW
  double omega1 = 1.0;               ///< SINR cost weight
  double omega2 = 1.0;               ///< interference cost weight
  std::string energy = "per_slot";   ///< per_slot (reset each slot) | carry
  MfgSolverConfig solver;
  FractionalConfig fractional;

  template <class A>
  void visit(A& a) {
    a.choice("policy", policy, {"jamfg", "mfg_nojam", "fractional", "uniform"}, "power control");
    a.field("energy_max", energy_max, "e0, energy budget, J", positive());
    a.field("energy_grid", energy_grid, "Z, energy grid points", atLeast(2));
    a.field("energy_noise", energy_noise, "nu, energy diffusion", nonNegative());
    a.field("omega1", omega1, "SINR cost weight", positive());
    a.field("omega2", omega2, "interference cost weight", nonNegative());
    a.choice("energy", energy, {"per_slot", "carry"}, "energy bookkeeping");
    a.field("solver", solver, "");
    a.field("fractional", fractional, "");
  }
  bool operator==(const PowerConfig&) const = default;
};

}  // namespace swarmtrack::config
