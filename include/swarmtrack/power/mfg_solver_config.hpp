#pragma once
// Tunables of the JA-MFG fixed-point solver (Algorithm 3); see docs/model.md §5.

#include "swarmtrack/core/config/archive.hpp"

#include <string>

namespace swarmtrack::config {

/// The slot's initial energy density.
enum class InitialDensity { kEmpirical, kUniform };
inline constexpr std::array<Named<InitialDensity>, 2> kInitialDensityNames{
    {{"empirical", InitialDensity::kEmpirical}, {"uniform", InitialDensity::kUniform}}};

/// The static equilibrium taken when several exist.
enum class EquilibriumSelection { kHighest, kLowest, kNearest };
inline constexpr std::array<Named<EquilibriumSelection>, 3> kEquilibriumSelectionNames{
    {{"highest", EquilibriumSelection::kHighest},
     {"lowest", EquilibriumSelection::kLowest},
     {"nearest", EquilibriumSelection::kNearest}}};

/// Fixed-point iteration on the mean power.
enum class FixedPointMethod { kPicard, kDamped, kAnderson, kFictitious };
inline constexpr std::array<Named<FixedPointMethod>, 4> kFixedPointMethodNames{
    {{"picard", FixedPointMethod::kPicard},
     {"damped", FixedPointMethod::kDamped},
     {"anderson", FixedPointMethod::kAnderson},
     {"fictitious", FixedPointMethod::kFictitious}}};

/// Fixed-point iteration of the JA-MFG (Algorithm 3); see docs/model.md §5.
struct MfgSolverConfig {
  int max_iterations = 500;  ///< cap on fixed-point iterations (one HJB + one FPK sweep each)
  double tolerance = 1e-9;   ///< converged when one more best response changes the policy by less (W, max norm)
  FixedPointMethod method =
      FixedPointMethod::kPicard;    ///< picard | damped | anderson | fictitious, all on the mean power p-bar(y)
  double damping = 0.5;             ///< damped: weight of the new iterate
  int anderson_memory = 5;          ///< anderson: residual history length
  double anderson_mixing = 1.0;     ///< anderson: mixing beta (1 = undamped)
  bool instant_equilibrium = true;  ///< solve each sub-slot's static equilibrium in p-bar inside the sweep
  EquilibriumSelection selection = EquilibriumSelection::kHighest;  ///< highest | lowest | nearest static equilibrium
                                                                    ///< when several exist (kappa >= 1)
  InitialDensity initial_density =
      InitialDensity::kEmpirical;  ///< empirical (CIC histogram of the energies) | uniform (U(0, e0])
  bool warm_start = true;          ///< start from the previous slot's mean power

  template <class A>
  void visit(A& a) {
    a.field("max_iterations", max_iterations, "fixed-point iteration cap", atLeast(1));
    a.field("tolerance", tolerance, "policy change tolerance, W", positive());
    a.choice("method", method, kFixedPointMethodNames, "fixed-point iteration on p-bar(y)");
    a.field("damping", damping, "damped: relaxation weight of the new iterate", between(0.0, 1.0));
    a.field("anderson_memory", anderson_memory, "anderson: residual history length", between(1.0, 20.0));
    a.field("anderson_mixing", anderson_mixing, "anderson: mixing beta", between(0.0, 1.0));
    a.field("instant_equilibrium", instant_equilibrium, "solve each sub-slot's static equilibrium in p-bar");
    a.choice("selection", selection, kEquilibriumSelectionNames, "static equilibrium taken when several exist");
    a.choice("initial_density", initial_density, kInitialDensityNames, "m(0, e): from the energies or U(0, e0]");
    a.field("warm_start", warm_start, "start from the previous slot's mean power");
  }
  void validate(const Scope& scope) const {
    if (damping <= 0.0) scope.fail("damping", damping, "must be > 0 (0 never moves)");
    if (anderson_mixing <= 0.0) scope.fail("anderson_mixing", anderson_mixing, "must be > 0");
  }
  bool operator==(const MfgSolverConfig&) const = default;
};

}  // namespace swarmtrack::config
