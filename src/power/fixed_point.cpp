// The fixed-point iteration in p̄ (MfgSolver::iterate) and its rules: plain
// Picard (the default), damped, Anderson and fictitious play. Each rule only
// moves the iterate; the loop evaluates Φ, tests convergence and clips.
#include "fixed_point.hpp"

#include "swarmtrack/core/check.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace swarmtrack {

namespace {

// picard: x ← Φ(x).
class Picard final : public FixedPointMethod {
 public:
  void advance(int /*iteration*/, double /*residual*/, std::span<const double> f, std::vector<double>& x) override {
    for (std::size_t k = 0; k < x.size(); ++k) x[k] += f[k];
  }
};

// damped: x ← x + θ (Φ(x) − x).
class Damped final : public FixedPointMethod {
 public:
  explicit Damped(double theta) : theta_(theta) {}
  void advance(int /*iteration*/, double /*residual*/, std::span<const double> f, std::vector<double>& x) override {
    for (std::size_t k = 0; k < x.size(); ++k) x[k] += theta_ * f[k];
  }

 private:
  double theta_;
};

// fictitious: x_{k+1} = (k x_k + Φ(x_k)) / (k + 1), the running average of
// the best responses' mean power.
class Fictitious final : public FixedPointMethod {
 public:
  void advance(int iteration, double /*residual*/, std::span<const double> f, std::vector<double>& x) override {
    for (std::size_t k = 0; k < x.size(); ++k) x[k] += f[k] / (iteration + 1.0);
  }
};

// Anderson's normal equations: at most kMaxAndersonMemory unknowns, on the stack.
using SmallMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxAndersonMemory, kMaxAndersonMemory>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxAndersonMemory, 1>;

// anderson: Anderson acceleration (type II, mixing β) over the last `memory`
// differences of iterates and residuals. When the residual grows past ten
// times the best so far, it forgets its history and restarts from the best
// point with one mixing step.
class Anderson final : public FixedPointMethod {
 public:
  Anderson(int memory, double mixing) : memory_(memory), beta_(mixing) {}

  void reset() override {
    xs_.clear();
    fs_.clear();
    bestResidual_ = std::numeric_limits<double>::infinity();
  }

  void advance(int /*iteration*/, double residual, std::span<const double> f, std::vector<double>& x) override {
    if (residual < bestResidual_) {
      bestResidual_ = residual;
      bestX_ = x;
      bestF_.assign(f.begin(), f.end());
    } else if (residual > 10.0 * bestResidual_) {
      xs_.clear();
      fs_.clear();
      for (std::size_t k = 0; k < x.size(); ++k) x[k] = bestX_[k] + beta_ * bestF_[k];
      return;
    }
    xs_.push_back(x);
    fs_.emplace_back(f.begin(), f.end());
    if (static_cast<int>(xs_.size()) > memory_ + 1) {
      xs_.erase(xs_.begin());
      fs_.erase(fs_.begin());
    }
    const int m = static_cast<int>(xs_.size()) - 1;  // differences available
    SmallVector gamma;
    const bool solved = m > 0 && leastSquares(f, m, gamma);
    for (std::size_t k = 0; k < x.size(); ++k) {
      double next = x[k] + beta_ * f[k];
      if (solved) {
        for (int j = 0; j < m; ++j) {
          const auto jj = static_cast<std::size_t>(j);
          const double dx = xs_[jj + 1][k] - xs_[jj][k];
          const double df = fs_[jj + 1][k] - fs_[jj][k];
          next -= (dx + beta_ * df) * gamma(j);
        }
      }
      x[k] = next;
    }
  }

 private:
  // γ minimising ‖f − ΔF γ‖, ΔF_j = f_{j+1} − f_j, from the normal equations
  // regularised by 1e-12 of their trace (LDLT). False when they are not
  // positive definite; the step is then the plain mixing step.
  bool leastSquares(std::span<const double> f, int m, SmallVector& gamma) const {
    SmallMatrix normal(m, m);
    SmallVector rhs(m);
    double trace = 0.0;
    for (int i = 0; i < m; ++i) {
      const auto& fi = fs_[static_cast<std::size_t>(i)];
      const auto& fiNext = fs_[static_cast<std::size_t>(i + 1)];
      for (int j = 0; j <= i; ++j) {
        const auto& fj = fs_[static_cast<std::size_t>(j)];
        const auto& fjNext = fs_[static_cast<std::size_t>(j + 1)];
        double sum = 0.0;
        for (std::size_t k = 0; k < f.size(); ++k) sum += (fiNext[k] - fi[k]) * (fjNext[k] - fj[k]);
        normal(i, j) = sum;
        normal(j, i) = sum;
      }
      trace += normal(i, i);
      double sum = 0.0;
      for (std::size_t k = 0; k < f.size(); ++k) sum += (fiNext[k] - fi[k]) * f[k];
      rhs(i) = sum;
    }
    if (!(trace > 0.0)) return false;
    normal.diagonal().array() += 1e-12 * trace + 1e-300;
    const Eigen::LDLT<SmallMatrix> ldlt(normal);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().array() > 0.0).all()) return false;
    gamma = ldlt.solve(rhs);
    return true;
  }

  int memory_;
  double beta_;
  std::vector<std::vector<double>> xs_;  // iterates, newest last
  std::vector<std::vector<double>> fs_;  // their residuals
  double bestResidual_ = std::numeric_limits<double>::infinity();
  std::vector<double> bestX_;
  std::vector<double> bestF_;
};

double maxAbsDifference(std::span<const double> a, std::span<const double> b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

}  // namespace

std::unique_ptr<FixedPointMethod> makeFixedPointMethod(const MfgSolverSettings& settings) {
  switch (settings.method) {
    case MfgSolverSettings::Method::kPicard:
      return std::make_unique<Picard>();
    case MfgSolverSettings::Method::kDamped:
      return std::make_unique<Damped>(settings.damping);
    case MfgSolverSettings::Method::kAnderson:
      return std::make_unique<Anderson>(settings.andersonMemory, settings.andersonMixing);
    case MfgSolverSettings::Method::kFictitious:
      return std::make_unique<Fictitious>();
  }
  throw InternalError("makeFixedPointMethod: unknown method");
}

double MfgSolver::policyChange(const MfgProblem& problem, const MfgSolution& solution) {
  bestResponse(problem, solution.meanPower, trial_);
  return maxAbsDifference(trial_.policy, solution.policy);
}

void MfgSolver::iterate(const MfgProblem& problem, std::span<const double> m0, std::vector<double>& x,
                        MfgSolution& solution) {
  MfgStats& stats = solution.stats;
  std::vector<double> f(x.size());
  const double tolerance = settings_.tolerance;
  method_->reset();
  for (int iteration = 1; iteration <= settings_.maxIterations; ++iteration) {
    bestResponse(problem, x, solution);
    forward(problem, m0, settings_.instantEquilibrium, solution);
    for (std::size_t k = 0; k < x.size(); ++k) f[k] = solution.meanPower[k] - x[k];
    double residual = 0.0;
    for (double v : f) residual = std::max(residual, std::abs(v));
    stats.iterations = iteration;
    stats.meanPowerResidual = residual;
    stats.residualHistory.push_back(residual);
    if (!std::isfinite(residual)) throw std::runtime_error("MfgSolver: non-finite residual");
    if (residual <= tolerance) {
      // Converged in p̄; the reported residual is the change of the policy
      // under one more best response.
      stats.residual = policyChange(problem, solution);
      if (stats.residual <= tolerance) {
        stats.converged = true;
        return;
      }
    }
    method_->advance(iteration, residual, f, x);
    for (double& v : x) v = std::clamp(v, 0.0, problem.pMax);
  }
  // Not converged: report the residual of what is returned the same way.
  stats.residual = policyChange(problem, solution);
}

}  // namespace swarmtrack
