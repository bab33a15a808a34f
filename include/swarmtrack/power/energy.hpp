#pragma once
// Energy bookkeeping of the UAVs in execution (SPEC §5, P1h, P1k).
//
// Budgets e_i(0) ~ U(0, e0] are drawn once per run. `energy: per_slot` resets
// every UAV to its budget at each slot start (so the slot's MFG starts from
// the budget distribution); `carry` keeps what is left. Each step
//   e ← clip(e − p Δt + ν √Δt ξ, 0, e0),  ξ ~ N(0, 1),
// the Euler–Maruyama step of (P1k). The noise applies in execution by default
// (`execution_noise: true`), so executed energies follow the dynamics the MFG
// was solved for; clipping at 0 and e0 plays the part of the FPK's zero-flux
// boundaries. Powers are already clipped to e/Δt, so consumption alone never
// goes below zero.

#include "swarmtrack/core/rng.hpp"
#include "swarmtrack/power/config.hpp"

#include <span>
#include <vector>

namespace swarmtrack {

/// n budgets uniform in (0, e0] (Rng::uniformPositive, never exactly 0).
std::vector<double> drawEnergyBudgets(std::size_t n, double energyMax, Rng& rng);

/// One UAV's energy after a step at power p (noise only when `rng` is given).
double stepEnergy(double energy, double power, double dt, double nu, double energyMax, Rng* rng);

/// The energies of a population of UAVs across slots.
class EnergyBook {
 public:
  EnergyBook(const config::PowerConfig& power, std::vector<double> budgets);

  /// Called at each slot start: per_slot resets to the budgets, carry keeps.
  void beginSlot();
  /// Spends `power` (W, one per UAV) for dt seconds; noise drawn from `rng`
  /// in UAV order when execution noise is on.
  void step(std::span<const double> power, double dt, Rng& rng);

  [[nodiscard]] const std::vector<double>& energies() const { return energies_; }
  [[nodiscard]] const std::vector<double>& budgets() const { return budgets_; }
  /// Energy spent by consumption (Σ p Δt) since construction, J.
  [[nodiscard]] double consumed() const { return consumed_; }

 private:
  double energyMax_;
  double nu_;
  bool perSlot_;
  bool noise_;
  std::vector<double> budgets_;
  std::vector<double> energies_;
  double consumed_ = 0.0;
};

}  // namespace swarmtrack
