// The solver of one slot's game: problem checks, the tables, and solve() as
// its stages (start, iterate, summarise). The schemes are in mfg_schemes.cpp,
// the static step in static_equilibrium.cpp, the iteration in fixed_point.cpp.
#include "swarmtrack/power/mfg_solver.hpp"

#include "fixed_point.hpp"
#include "swarmtrack/core/check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace swarmtrack {

namespace {

// Mass and positivity over every stored time level, κ over the sub-slots, and the note.
void summarize(MfgSolution& solution) {
  MfgStats& stats = solution.stats;
  const auto y = static_cast<std::size_t>(solution.subslots);
  const auto n = static_cast<std::size_t>(solution.nodes);
  stats.massError = 0.0;
  stats.minDensity = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t <= y; ++t) {
    double mass = 0.0;
    for (std::size_t z = 0; z < n; ++z) {
      mass += solution.density[t * n + z];
      stats.minDensity = std::min(stats.minDensity, solution.density[t * n + z]);
    }
    stats.massError = std::max(stats.massError, std::abs(mass * solution.energyStep - 1.0));
  }
  stats.kappaMin = *std::min_element(solution.kappa.begin(), solution.kappa.end());
  stats.kappaMax = *std::max_element(solution.kappa.begin(), solution.kappa.end());
  double kappaSum = 0.0;
  for (double v : solution.kappa) kappaSum += v;
  stats.kappaMean = kappaSum / static_cast<double>(y);
  std::ostringstream note;
  if (stats.kappaMax >= 1.0) {
    note << "no interior equilibrium (kappa >= 1" << (stats.kappaMin < 1.0 ? " in part of the slot" : "")
         << "): the SINR target is out of reach for the population";
  }
  if (!stats.converged) {
    if (note.tellp() > 0) note << "; ";
    note << "not converged after " << stats.iterations << " iterations (residual " << stats.residual << " W)";
  }
  stats.note = note.str();
}

}  // namespace

void MfgProblem::validate() const {
  const std::size_t y = linkGain.size();
  SWARMTRACK_CHECK(y > 0, "MfgProblem: no sub-slots");
  SWARMTRACK_CHECK(meanGainUav.size() == y && meanGainJammer.size() == y,
                   "MfgProblem: linkGain, meanGainUav, meanGainJammer must have one entry per sub-slot");
  for (std::size_t k = 0; k < y; ++k) {
    SWARMTRACK_CHECK(linkGain[k] > 0.0 && std::isfinite(linkGain[k]),
                     "MfgProblem: representative link gain must be positive and finite");
    SWARMTRACK_CHECK(meanGainUav[k] >= 0.0 && meanGainJammer[k] >= 0.0, "MfgProblem: mean gains must be non-negative");
  }
  SWARMTRACK_CHECK(population >= 0 && jammers >= 0, "MfgProblem: negative population");
  SWARMTRACK_CHECK(stepDuration > 0.0 && energyMax > 0.0 && energyIntervals >= 2 && omega1 > 0.0,
                   "MfgProblem: need dt > 0, e0 > 0, Z >= 2, omega1 > 0");
}

MfgSolver::MfgSolver(MfgSolverSettings settings) : settings_(settings) {
  SWARMTRACK_CHECK(settings_.andersonMemory >= 1 && settings_.andersonMemory <= kMaxAndersonMemory,
                   "MfgSolver: Anderson memory must be in [1, 20]");
  SWARMTRACK_CHECK(settings_.maxIterations >= 1, "MfgSolver: need at least one iteration");
  method_ = makeFixedPointMethod(settings_);
}

MfgSolver::~MfgSolver() = default;
MfgSolver::MfgSolver(MfgSolver&&) noexcept = default;
MfgSolver& MfgSolver::operator=(MfgSolver&&) noexcept = default;

void MfgSolver::prepare(const MfgProblem& problem, MfgSolution& out) const {
  const int y = problem.subslots();
  const int n = problem.nodes();
  out.subslots = y;
  out.nodes = n;
  out.energyStep = problem.energyStep();
  out.stepDuration = problem.stepDuration;
  const auto cells = static_cast<std::size_t>(y) * static_cast<std::size_t>(n);
  out.density.assign(cells + static_cast<std::size_t>(n), 0.0);
  out.value.assign(cells + static_cast<std::size_t>(n), 0.0);
  out.policy.assign(cells, 0.0);
  out.valueGradient.assign(cells, 0.0);
  out.meanPowerAssumed.assign(static_cast<std::size_t>(y), 0.0);
  out.meanPower.assign(static_cast<std::size_t>(y), 0.0);
  out.interferenceUav.assign(static_cast<std::size_t>(y), 0.0);
  out.jamming.resize(static_cast<std::size_t>(y));
  out.kappa.resize(static_cast<std::size_t>(y));
  const double others = std::max(0, problem.population - 2);
  for (std::size_t k = 0; k < static_cast<std::size_t>(y); ++k) {
    out.jamming[k] = problem.jammers * problem.jammerPower * problem.meanGainJammer[k];
    out.kappa[k] = problem.sinrThreshold * others * problem.meanGainUav[k] / problem.linkGain[k];
  }
}

void MfgSolver::evaluate(const MfgProblem& problem, std::span<const double> m0, std::span<const double> meanPowerIn,
                         MfgSolution& out) {
  problem.validate();
  SWARMTRACK_CHECK(m0.size() == static_cast<std::size_t>(problem.nodes()), "MfgSolver: m0 size");
  SWARMTRACK_CHECK(meanPowerIn.size() == static_cast<std::size_t>(problem.subslots()),
                   "MfgSolver: one mean power per sub-slot needed");
  substeps_ = fpkSubsteps(problem.stepDuration, problem.energyStep(), problem.pMax, problem.energyNoise);
  prepare(problem, out);
  bestResponse(problem, meanPowerIn, out);
  forward(problem, m0, settings_.instantEquilibrium, out);
}

std::vector<double> MfgSolver::coldStart(const MfgProblem& problem, std::span<const double> m0) const {
  // A guess, not a solution: the energy-blind interior equilibrium where it
  // exists, capped by the rate that spends the mean energy over the slot.
  const auto y = static_cast<std::size_t>(problem.subslots());
  const double de = problem.energyStep();
  double meanEnergy = 0.0;
  for (std::size_t z = 0; z < m0.size(); ++z) meanEnergy += static_cast<double>(z) * de * m0[z] * de;
  const double evenRate = meanEnergy / (problem.stepDuration * static_cast<double>(y));
  const double others = std::max(0, problem.population - 2);
  std::vector<double> x(y);
  for (std::size_t k = 0; k < y; ++k) {
    const double g = problem.linkGain[k];
    const double kappa = problem.sinrThreshold * others * problem.meanGainUav[k] / g;
    const double jam = problem.jammingAware ? problem.jammers * problem.jammerPower * problem.meanGainJammer[k] : 0.0;
    double guess = evenRate;
    if (kappa < 1.0) guess = std::min(guess, problem.sinrThreshold * (jam + problem.noisePower) / (g * (1.0 - kappa)));
    x[k] = std::clamp(guess, 0.0, problem.pMax);
  }
  return x;
}

MfgSolution MfgSolver::solve(const MfgProblem& problem, std::span<const double> m0,
                             std::span<const double> warmMeanPower) {
  problem.validate();
  const auto y = static_cast<std::size_t>(problem.subslots());
  SWARMTRACK_CHECK(m0.size() == static_cast<std::size_t>(problem.nodes()), "MfgSolver: m0 size");
  substeps_ = fpkSubsteps(problem.stepDuration, problem.energyStep(), problem.pMax, problem.energyNoise);

  MfgSolution solution;
  prepare(problem, solution);
  prepare(problem, trial_);
  solution.stats.substeps = substeps_;
  solution.stats.warmStarted = warmMeanPower.size() == y;
  std::vector<double> x = solution.stats.warmStarted ? std::vector<double>(warmMeanPower.begin(), warmMeanPower.end())
                                                     : coldStart(problem, m0);
  for (double& v : x) v = std::clamp(v, 0.0, problem.pMax);
  iterate(problem, m0, x, solution);
  summarize(solution);
  return solution;
}

}  // namespace swarmtrack
