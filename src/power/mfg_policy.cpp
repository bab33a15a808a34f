#include "swarmtrack/power/mfg_policy.hpp"

#include "swarmtrack/core/check.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarmtrack {

MfgSolverSettings MfgPowerPolicy::settingsFrom(const config::MfgSolverConfig& solver) {
  MfgSolverSettings settings;
  settings.method = solver.method;
  settings.maxIterations = solver.max_iterations;
  settings.tolerance = solver.tolerance;
  settings.damping = solver.damping;
  settings.andersonMemory = solver.anderson_memory;
  settings.andersonMixing = solver.anderson_mixing;
  settings.instantEquilibrium = solver.instant_equilibrium;
  settings.selection = solver.selection;
  return settings;
}

MfgPowerPolicy::MfgPowerPolicy(const config::PowerConfig& power, const config::ChannelConfig& channel,
                               bool jammingAware)
    : config_(power), channel_(ChannelParams::fromConfig(channel)), solver_(settingsFrom(power.solver)) {
  problem_.jammingAware = jammingAware;
}

MfgProblem MfgPowerPolicy::makeProblem(const SlotGeometry& geometry) const {
  MfgProblem problem;
  problem.linkGain = geometry.linkGain;
  problem.meanGainUav = geometry.meanGainUav;
  problem.meanGainJammer = geometry.meanGainJammer;
  problem.population = geometry.population;
  problem.jammers = geometry.jammers;
  problem.stepDuration = geometry.stepDuration;
  problem.noisePower = channel_.noise;
  problem.sinrThreshold = channel_.sinrThreshold;
  problem.pMax = channel_.pMax;
  problem.jammerPower = channel_.jammerPower;
  problem.jammingAware = problem_.jammingAware;
  problem.energyMax = config_.energy_max;
  problem.energyIntervals = config_.energy_grid;
  problem.energyNoise = config_.energy_noise;
  problem.omega1 = config_.omega1;
  problem.omega2 = config_.omega2;
  return problem;
}

SlotReport MfgPowerPolicy::planSlot(const SlotGeometry& geometry, const std::vector<double>& energies) {
  MfgProblem problem = makeProblem(geometry);
  problem.validate();
  const std::vector<double> m0 = config_.solver.initial_density == config::InitialDensity::kUniform
                                     ? uniformDensity(problem.energyMax, problem.energyIntervals)
                                     : densityFromEnergies(energies, problem.energyMax, problem.energyIntervals);
  std::vector<double> warm;
  if (planned_ && config_.solver.warm_start && solution_.subslots == problem.subslots()) {
    warm = solution_.meanPowerAssumed;
  }
  solution_ = solver_.solve(problem, m0, warm);
  problem_ = std::move(problem);
  planned_ = true;
  const MfgStats& stats = solution_.stats;
  SlotReport report;
  report.kappa = stats.kappaMean;
  report.iterations = stats.iterations;
  report.residual = stats.residual;
  report.massError = stats.massError;
  report.converged = stats.converged;
  report.note = stats.note;
  return report;
}

int MfgPowerPolicy::clampSubslot(int subslot) const {
  if (!planned_) throw std::logic_error(std::string(name()) + ": transmitPower() before planSlot()");
  return std::clamp(subslot, 0, solution_.subslots - 1);
}

double MfgPowerPolicy::valueGradient(int subslot, double energy) const {
  const int y = clampSubslot(subslot);
  const int nodes = solution_.nodes;
  const double* row = solution_.valueGradient.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(nodes);
  // D⁻u lives on nodes 1..Z (node 0 holds the Neumann ghost's 0).
  const double position = std::clamp(energy / solution_.energyStep, 1.0, static_cast<double>(nodes - 1));
  const auto lower = std::min(static_cast<int>(position), nodes - 2);
  const double weight = position - lower;
  return (1.0 - weight) * row[lower] + weight * row[lower + 1];
}

double MfgPowerPolicy::executionPower(int subslot, double energy, double linkGain, double interference) const {
  const int y = clampSubslot(subslot);
  if (!(linkGain > 0.0) || !(energy > 0.0)) return 0.0;  // no receiver or no energy: silent
  const double g = problem_.linkGain[static_cast<std::size_t>(y)];
  const double p = problem_.sinrThreshold * (interference + problem_.noisePower) / linkGain +
                   valueGradient(y, energy) / (2.0 * problem_.omega1 * g * g);
  const double cap = std::min(problem_.pMax, energy / problem_.stepDuration);
  return std::clamp(p, 0.0, cap);
}

double MfgPowerPolicy::transmitPower(int subslot, double energy, double linkGain, double interferenceUav,
                                     double jamming) const {
  return executionPower(subslot, energy, linkGain, problem_.jammingAware ? interferenceUav + jamming : interferenceUav);
}

}  // namespace swarmtrack
