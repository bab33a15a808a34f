#pragma once
// Power control parameters (SPEC §5, Algorithm 3).

#include "swarmtrack/core/config/archive.hpp"
#include "swarmtrack/power/fractional_config.hpp"
#include "swarmtrack/power/mfg_solver_config.hpp"

#include <span>
#include <string>
#include <string_view>

namespace swarmtrack {
/// The registered variants' names, in registration order (power/power_policy.cpp).
std::span<const std::string_view> powerPolicyNames();
}  // namespace swarmtrack

namespace swarmtrack::config {

/// Energy budgets reset each slot, or carried over.
enum class EnergyBookkeeping { kPerSlot, kCarry };
inline constexpr std::array<Named<EnergyBookkeeping>, 2> kEnergyBookkeepingNames{
    {{"per_slot", EnergyBookkeeping::kPerSlot}, {"carry", EnergyBookkeeping::kCarry}}};

/// The representative own-link gain g of the mean field (SPEC §5): the median
/// over links (the default), or their mean.
enum class RepresentativeGain { kMedian, kMean };
inline constexpr std::array<Named<RepresentativeGain>, 2> kRepresentativeGainNames{
    {{"median", RepresentativeGain::kMedian}, {"mean", RepresentativeGain::kMean}}};

struct PowerConfig {
  std::string policy = "jamfg";  ///< jamfg | mfg_nojam | fractional | uniform
  double energy_max = 1.0;       ///< e0, J
  int energy_grid = 50;          ///< Z, energy intervals: nodes e = 0, e0/Z, ..., e0 (Z + 1 of them)
  double energy_noise = 0.01;    ///< nu in de = -p dt + nu dW (P1k), J/sqrt(s)
  bool execution_noise = true;   ///< apply nu dW to the UAVs' energies in execution too
  double omega1 = 1.0;           ///< SINR cost weight (eq. 19, applied once)
  double omega2 = 1.0;           ///< interference cost weight (eq. 20; no effect on the policy)
  EnergyBookkeeping energy = EnergyBookkeeping::kPerSlot;                ///< per_slot (reset each slot) | carry
  RepresentativeGain representative_gain = RepresentativeGain::kMedian;  ///< g of the mean field: median | mean
  MfgSolverConfig solver;
  FractionalConfig fractional;

  template <class A>
  void visit(A& a) {
    a.choice("policy", policy, powerPolicyNames(), "power control");
    a.field("energy_max", energy_max, "e0, energy budget, J", positive());
    a.field("energy_grid", energy_grid, "Z, energy grid intervals (Z + 1 nodes)", atLeast(2));
    a.field("energy_noise", energy_noise, "nu, energy diffusion", nonNegative());
    a.field("execution_noise", execution_noise, "apply nu dW to executed energies");
    a.field("omega1", omega1, "SINR cost weight", positive());
    a.field("omega2", omega2, "interference cost weight", nonNegative());
    a.choice("energy", energy, kEnergyBookkeepingNames, "energy bookkeeping");
    a.choice("representative_gain", representative_gain, kRepresentativeGainNames,
             "representative own-link gain g of the mean field (and of kappa)");
    a.field("solver", solver, "");
    a.field("fractional", fractional, "");
  }
  bool operator==(const PowerConfig&) const = default;
};

}  // namespace swarmtrack::config
