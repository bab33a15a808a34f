#pragma once
// Power control parameters (SPEC §5, Algorithm 3).

#include "swarmtrack/core/config/archive.hpp"

#include <string>

namespace swarmtrack::config {

/// Fixed-point iteration of the JA-MFG (Algorithm 3); see docs/model.md §5.
struct MfgSolverConfig {
  int max_iterations = 500;         ///< cap on fixed-point iterations (one HJB + one FPK sweep each)
  double tolerance = 1e-9;          ///< converged when one more best response changes the policy by less (W, max norm)
  std::string method = "picard";    ///< picard | damped | anderson | fictitious, all on the mean power p-bar(y)
  double damping = 0.5;             ///< damped: weight of the new iterate
  int anderson_memory = 5;          ///< anderson: residual history length
  double anderson_mixing = 1.0;     ///< anderson: mixing beta (1 = undamped)
  bool instant_equilibrium = true;  ///< solve each sub-slot's static equilibrium in p-bar inside the sweep
  std::string selection = "highest";  ///< highest | lowest | nearest static equilibrium when several exist (kappa >= 1)
  std::string initial_density = "empirical";  ///< empirical (CIC histogram of the energies) | uniform (U(0, e0])
  bool warm_start = true;                     ///< start from the previous slot's mean power

  template <class A>
  void visit(A& a) {
    a.field("max_iterations", max_iterations, "fixed-point iteration cap", atLeast(1));
    a.field("tolerance", tolerance, "policy change tolerance, W", positive());
    a.choice("method", method, {"picard", "damped", "anderson", "fictitious"}, "fixed-point iteration on p-bar(y)");
    a.field("damping", damping, "damped: relaxation weight of the new iterate", between(0.0, 1.0));
    a.field("anderson_memory", anderson_memory, "anderson: residual history length", between(1.0, 20.0));
    a.field("anderson_mixing", anderson_mixing, "anderson: mixing beta", between(0.0, 1.0));
    a.field("instant_equilibrium", instant_equilibrium, "solve each sub-slot's static equilibrium in p-bar");
    a.choice("selection", selection, {"highest", "lowest", "nearest"}, "static equilibrium taken when several exist");
    a.choice("initial_density", initial_density, {"empirical", "uniform"}, "m(0, e): from the energies or U(0, e0]");
    a.field("warm_start", warm_start, "start from the previous slot's mean power");
  }
  void validate(const Scope& scope) const {
    if (damping <= 0.0) scope.fail("damping", damping, "must be > 0 (0 never moves)");
    if (anderson_mixing <= 0.0) scope.fail("anderson_mixing", anderson_mixing, "must be > 0");
  }
  bool operator==(const MfgSolverConfig&) const = default;
};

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

struct PowerConfig {
  std::string policy = "jamfg";     ///< jamfg | mfg_nojam | fractional | uniform
  double energy_max = 1.0;          ///< e0, J
  int energy_grid = 50;             ///< Z, energy intervals: nodes e = 0, e0/Z, ..., e0 (Z + 1 of them)
  double energy_noise = 0.01;       ///< nu in de = -p dt + nu dW (P1k), J/sqrt(s)
  bool execution_noise = true;      ///< apply nu dW to the UAVs' energies in execution too
  double omega1 = 1.0;              ///< SINR cost weight (eq. 19, applied once)
  double omega2 = 1.0;              ///< interference cost weight (eq. 20; no effect on the policy)
  std::string energy = "per_slot";  ///< per_slot (reset each slot) | carry
  MfgSolverConfig solver;
  FractionalConfig fractional;

  template <class A>
  void visit(A& a) {
    a.choice("policy", policy, {"jamfg", "mfg_nojam", "fractional", "uniform"}, "power control");
    a.field("energy_max", energy_max, "e0, energy budget, J", positive());
    a.field("energy_grid", energy_grid, "Z, energy grid intervals (Z + 1 nodes)", atLeast(2));
    a.field("energy_noise", energy_noise, "nu, energy diffusion", nonNegative());
    a.field("execution_noise", execution_noise, "apply nu dW to executed energies");
    a.field("omega1", omega1, "SINR cost weight", positive());
    a.field("omega2", omega2, "interference cost weight", nonNegative());
    a.choice("energy", energy, {"per_slot", "carry"}, "energy bookkeeping");
    a.field("solver", solver, "");
    a.field("fractional", fractional, "");
  }
  bool operator==(const PowerConfig&) const = default;
};

}  // namespace swarmtrack::config
