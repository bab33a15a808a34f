#include "swarmtrack/power/mfg_solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace swarmtrack {

void MfgProblem::validate() const {
  const std::size_t y = linkGain.size();
  if (y == 0) throw std::invalid_argument("MfgProblem: no sub-slots");
  if (meanGainUav.size() != y || meanGainJammer.size() != y) {
    throw std::invalid_argument("MfgProblem: linkGain, meanGainUav, meanGainJammer must have one entry per sub-slot");
  }
  for (std::size_t k = 0; k < y; ++k) {
    if (!(linkGain[k] > 0.0) || !std::isfinite(linkGain[k])) {
      throw std::invalid_argument("MfgProblem: representative link gain must be positive and finite");
    }
    if (!(meanGainUav[k] >= 0.0) || !(meanGainJammer[k] >= 0.0)) {
      throw std::invalid_argument("MfgProblem: mean gains must be non-negative");
    }
  }
  if (population < 0 || jammers < 0) throw std::invalid_argument("MfgProblem: negative population");
  if (!(stepDuration > 0.0) || !(energyMax > 0.0) || energyIntervals < 2 || !(omega1 > 0.0)) {
    throw std::invalid_argument("MfgProblem: need dt > 0, e0 > 0, Z >= 2, omega1 > 0");
  }
}

MfgSolver::MfgSolver(MfgSolverSettings settings) : settings_(settings) {
  if (settings_.andersonMemory < 1 || settings_.andersonMemory > 20) {
    throw std::invalid_argument("MfgSolver: Anderson memory must be in [1, 20]");
  }
  if (settings_.maxIterations < 1) throw std::invalid_argument("MfgSolver: need at least one iteration");
}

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
  if (m0.size() != static_cast<std::size_t>(problem.nodes())) throw std::invalid_argument("MfgSolver: m0 size");
  if (meanPowerIn.size() != static_cast<std::size_t>(problem.subslots())) {
    throw std::invalid_argument("MfgSolver: one mean power per sub-slot needed");
  }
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

namespace {

double maxAbsDifference(std::span<const double> a, std::span<const double> b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

// Solves the small symmetric positive system A γ = b (Cholesky; A is m x m,
// row-major, m ≤ 20). Returns false when A is not positive definite.
bool solveSmallSpd(std::array<double, 400>& a, std::array<double, 20>& b, int m) {
  for (int j = 0; j < m; ++j) {
    double diagonal = a[static_cast<std::size_t>(j * m + j)];
    for (int k = 0; k < j; ++k)
      diagonal -= a[static_cast<std::size_t>(j * m + k)] * a[static_cast<std::size_t>(j * m + k)];
    if (!(diagonal > 0.0)) return false;
    const double root = std::sqrt(diagonal);
    a[static_cast<std::size_t>(j * m + j)] = root;
    for (int i = j + 1; i < m; ++i) {
      double sum = a[static_cast<std::size_t>(i * m + j)];
      for (int k = 0; k < j; ++k)
        sum -= a[static_cast<std::size_t>(i * m + k)] * a[static_cast<std::size_t>(j * m + k)];
      a[static_cast<std::size_t>(i * m + j)] = sum / root;
    }
  }
  for (int i = 0; i < m; ++i) {
    double sum = b[static_cast<std::size_t>(i)];
    for (int k = 0; k < i; ++k) sum -= a[static_cast<std::size_t>(i * m + k)] * b[static_cast<std::size_t>(k)];
    b[static_cast<std::size_t>(i)] = sum / a[static_cast<std::size_t>(i * m + i)];
  }
  for (int i = m - 1; i >= 0; --i) {
    double sum = b[static_cast<std::size_t>(i)];
    for (int k = i + 1; k < m; ++k) sum -= a[static_cast<std::size_t>(k * m + i)] * b[static_cast<std::size_t>(k)];
    b[static_cast<std::size_t>(i)] = sum / a[static_cast<std::size_t>(i * m + i)];
  }
  return true;
}

}  // namespace

MfgSolution MfgSolver::solve(const MfgProblem& problem, std::span<const double> m0,
                             std::span<const double> warmMeanPower) {
  problem.validate();
  const auto y = static_cast<std::size_t>(problem.subslots());
  if (m0.size() != static_cast<std::size_t>(problem.nodes())) throw std::invalid_argument("MfgSolver: m0 size");
  substeps_ = fpkSubsteps(problem.stepDuration, problem.energyStep(), problem.pMax, problem.energyNoise);

  MfgSolution solution;
  prepare(problem, solution);
  prepare(problem, trial_);
  MfgStats& stats = solution.stats;
  stats.substeps = substeps_;
  stats.warmStarted = warmMeanPower.size() == y;
  std::vector<double> x =
      stats.warmStarted ? std::vector<double>(warmMeanPower.begin(), warmMeanPower.end()) : coldStart(problem, m0);
  for (double& v : x) v = std::clamp(v, 0.0, problem.pMax);

  // Anderson history: iterates and residuals, newest last.
  const int memory = settings_.andersonMemory;
  std::vector<std::vector<double>> xs;
  std::vector<std::vector<double>> fs;
  std::vector<double> f(y);
  std::vector<double> bestX = x;
  std::vector<double> bestF(y, 0.0);
  double bestResidual = std::numeric_limits<double>::infinity();
  const double tolerance = settings_.tolerance;
  const double beta =
      settings_.method == MfgSolverSettings::Method::kAnderson ? settings_.andersonMixing : settings_.damping;

  auto restartFromBest = [&] {
    xs.clear();
    fs.clear();
    for (std::size_t k = 0; k < y; ++k) x[k] = std::clamp(bestX[k] + beta * bestF[k], 0.0, problem.pMax);
  };

  for (int iteration = 1; iteration <= settings_.maxIterations; ++iteration) {
    bestResponse(problem, x, solution);
    forward(problem, m0, settings_.instantEquilibrium, solution);
    for (std::size_t k = 0; k < y; ++k) f[k] = solution.meanPower[k] - x[k];
    double residual = 0.0;
    for (double v : f) residual = std::max(residual, std::abs(v));
    stats.iterations = iteration;
    stats.meanPowerResidual = residual;
    stats.residualHistory.push_back(residual);
    if (!std::isfinite(residual)) throw std::runtime_error("MfgSolver: non-finite residual");

    if (residual <= tolerance) {
      // Converged in p̄; measure what the reported residual is: the change of
      // the policy under one more best response.
      bestResponse(problem, solution.meanPower, trial_);
      stats.residual = maxAbsDifference(trial_.policy, solution.policy);
      if (stats.residual <= tolerance) {
        stats.converged = true;
        break;
      }
    }
    if (residual < bestResidual) {
      bestResidual = residual;
      bestX = x;
      bestF = f;
    } else if (settings_.method == MfgSolverSettings::Method::kAnderson && residual > 10.0 * bestResidual) {
      restartFromBest();  // Anderson wandered off: start again from the best point
      continue;
    }

    switch (settings_.method) {
      case MfgSolverSettings::Method::kPicard:
        for (std::size_t k = 0; k < y; ++k) x[k] += f[k];
        break;
      case MfgSolverSettings::Method::kDamped:
        for (std::size_t k = 0; k < y; ++k) x[k] += beta * f[k];
        break;
      case MfgSolverSettings::Method::kFictitious:
        // x_{k+1} = (k x_k + Φ(x_k)) / (k + 1): the running average of the best responses' mean power.
        for (std::size_t k = 0; k < y; ++k) x[k] += f[k] / (iteration + 1.0);
        break;
      case MfgSolverSettings::Method::kAnderson: {
        xs.push_back(x);
        fs.push_back(f);
        if (static_cast<int>(xs.size()) > memory + 1) {
          xs.erase(xs.begin());
          fs.erase(fs.begin());
        }
        const int m = static_cast<int>(xs.size()) - 1;  // differences available
        std::array<double, 400> normal{};
        std::array<double, 20> rhs{};
        bool solved = false;
        if (m > 0) {
          // ΔF_j = f_{j+1} − f_j; least squares min ‖f − ΔF γ‖ by regularised normal equations.
          double trace = 0.0;
          for (int i = 0; i < m; ++i) {
            for (int j = 0; j <= i; ++j) {
              double sum = 0.0;
              for (std::size_t k = 0; k < y; ++k) {
                sum += (fs[static_cast<std::size_t>(i + 1)][k] - fs[static_cast<std::size_t>(i)][k]) *
                       (fs[static_cast<std::size_t>(j + 1)][k] - fs[static_cast<std::size_t>(j)][k]);
              }
              normal[static_cast<std::size_t>(i * m + j)] = sum;
              normal[static_cast<std::size_t>(j * m + i)] = sum;
            }
            trace += normal[static_cast<std::size_t>(i * m + i)];
            double sum = 0.0;
            for (std::size_t k = 0; k < y; ++k) {
              sum += (fs[static_cast<std::size_t>(i + 1)][k] - fs[static_cast<std::size_t>(i)][k]) * f[k];
            }
            rhs[static_cast<std::size_t>(i)] = sum;
          }
          for (int i = 0; i < m; ++i) normal[static_cast<std::size_t>(i * m + i)] += 1e-12 * trace + 1e-300;
          solved = trace > 0.0 && solveSmallSpd(normal, rhs, m);
        }
        for (std::size_t k = 0; k < y; ++k) {
          double next = x[k] + beta * f[k];
          if (solved) {
            for (int j = 0; j < m; ++j) {
              const auto jj = static_cast<std::size_t>(j);
              const double dx = xs[jj + 1][k] - xs[jj][k];
              const double df = fs[jj + 1][k] - fs[jj][k];
              next -= (dx + beta * df) * rhs[jj];
            }
          }
          x[k] = next;
        }
        break;
      }
    }
    for (double& v : x) v = std::clamp(v, 0.0, problem.pMax);
  }

  if (!stats.converged) {
    // Report the residual of what is returned: one more best response.
    bestResponse(problem, solution.meanPower, trial_);
    stats.residual = maxAbsDifference(trial_.policy, solution.policy);
  }

  // Mass and positivity over every stored time level.
  const auto n = static_cast<std::size_t>(problem.nodes());
  const double de = problem.energyStep();
  stats.massError = 0.0;
  stats.minDensity = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t <= y; ++t) {
    double mass = 0.0;
    for (std::size_t z = 0; z < n; ++z) {
      mass += solution.density[t * n + z];
      stats.minDensity = std::min(stats.minDensity, solution.density[t * n + z]);
    }
    stats.massError = std::max(stats.massError, std::abs(mass * de - 1.0));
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
  return solution;
}

}  // namespace swarmtrack
