#include "swarmtrack/power/energy.hpp"

#include "swarmtrack/core/check.hpp"

#include <algorithm>
#include <cmath>

namespace swarmtrack {

std::vector<double> drawEnergyBudgets(std::size_t n, double energyMax, Rng& rng) {
  std::vector<double> budgets(n);
  for (double& b : budgets) b = energyMax * rng.uniformPositive();
  return budgets;
}

double stepEnergy(double energy, double power, double dt, double nu, double energyMax, Rng* rng) {
  double next = energy - power * dt;
  if (rng != nullptr && nu > 0.0) next += nu * std::sqrt(dt) * rng->normal();
  return std::clamp(next, 0.0, energyMax);
}

EnergyBook::EnergyBook(const config::PowerConfig& power, std::vector<double> budgets)
    : energyMax_(power.energy_max),
      nu_(power.energy_noise),
      perSlot_(power.energy == config::EnergyBookkeeping::kPerSlot),
      noise_(power.execution_noise),
      budgets_(std::move(budgets)),
      energies_(budgets_) {
  for (double b : budgets_) SWARMTRACK_CHECK(b >= 0.0 && b <= energyMax_, "EnergyBook: budgets must lie in [0, e0]");
}

void EnergyBook::beginSlot() {
  if (perSlot_) energies_ = budgets_;
}

void EnergyBook::step(std::span<const double> power, double dt, Rng& rng) {
  SWARMTRACK_CHECK(power.size() == energies_.size(), "EnergyBook: one power per UAV needed");
  for (std::size_t i = 0; i < energies_.size(); ++i) {
    const double spent = std::min(power[i] * dt, energies_[i]);
    consumed_ += spent;
    energies_[i] = stepEnergy(energies_[i], power[i], dt, nu_, energyMax_, noise_ ? &rng : nullptr);
  }
}

}  // namespace swarmtrack
