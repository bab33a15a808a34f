// The discretisation of the game on the energy grid (see mfg_solver.hpp):
// densities on the nodes, the FPK and HJB steps, and the two sweeps of one
// evaluation of Φ (HJB backward with the policy of eq. 21, FPK forward).
#include "swarmtrack/power/mfg_solver.hpp"

#include "swarmtrack/core/check.hpp"

#include <algorithm>
#include <cmath>

namespace swarmtrack {

namespace {

// One sub-slot of `substeps` equal steps: `step(in, out)` applied from `from`
// into `to` (which must not alias), through the scratch rows a and b (size n).
template <class Step>
void advanceSubslot(std::span<const double> from, std::span<double> to, int substeps, std::vector<double>& a,
                    std::vector<double>& b, const Step& step) {
  if (substeps == 1) {
    step(from, to);
    return;
  }
  std::copy(from.begin(), from.end(), a.begin());
  for (int s = 0; s < substeps; ++s) {
    step(a, b);
    std::swap(a, b);
  }
  std::copy_n(a.begin(), to.size(), to.begin());
}

}  // namespace

int fpkSubsteps(double stepDuration, double energyStep, double pMax, double nu) {
  const double courant = stepDuration * pMax / energyStep + nu * nu * stepDuration / (energyStep * energyStep);
  // A Courant number of exactly 1 is still monotone; the slack keeps rounding
  // (0.2 · 0.1 / 0.02 = 1.0000000000000002) from splitting a step.
  constexpr double kSlack = 1e-12;
  return courant > 1.0 + kSlack ? static_cast<int>(std::ceil(courant - kSlack)) : 1;
}

void fpkStep(std::span<const double> m, std::span<const double> p, double dt, double energyStep, double nu,
             std::span<double> out) {
  const std::size_t n = m.size();
  SWARMTRACK_CHECK(n >= 2, "fpkStep: needs at least two energy nodes");
  const double r = dt / energyStep;
  const double d = nu * nu * dt / (2.0 * energyStep * energyStep);
  // Downward flux through face z+1/2: advection of the upper node's mass plus
  // diffusion; none through the outer faces (zero flux), so mass is conserved.
  // Each interior node evaluates both its faces (the same expression, so the
  // same value as carrying it over), which lets the loop vectorise.
  const double* mIn = m.data();
  const double* pIn = p.data();
  double* mOut = out.data();
  const auto flux = [&](std::size_t z) { return r * pIn[z + 1] * mIn[z + 1] + d * (mIn[z + 1] - mIn[z]); };
  mOut[0] = mIn[0] + flux(0) - 0.0;
  for (std::size_t z = 1; z + 1 < n; ++z) mOut[z] = mIn[z] + flux(z) - flux(z - 1);
  mOut[n - 1] = mIn[n - 1] - flux(n - 2);
}

void hjbStep(std::span<const double> u, std::span<const double> p, std::span<const double> cost, double dt,
             double energyStep, double nu, std::span<double> out) {
  const std::size_t n = u.size();
  const double d = nu * nu * dt / (2.0 * energyStep * energyStep);
  const double inverseStep = 1.0 / energyStep;
  // Backward difference for u_e (eq. 26), Neumann ghosts u(−1) = u(0), u(Z+1) = u(Z).
  out[0] = u[0] + dt * cost[0] + d * (u[1] - u[0]);
  for (std::size_t z = 1; z + 1 < n; ++z) {
    out[z] = u[z] + dt * (cost[z] - p[z] * (u[z] - u[z - 1]) * inverseStep) + d * (u[z + 1] - 2.0 * u[z] + u[z - 1]);
  }
  const std::size_t t = n - 1;
  out[t] = u[t] + dt * (cost[t] - p[t] * (u[t] - u[t - 1]) * inverseStep) + d * (u[t - 1] - u[t]);
}

std::vector<double> uniformDensity(double energyMax, int energyIntervals) {
  const auto n = static_cast<std::size_t>(energyIntervals) + 1;
  // Density 1/e0 on (0, e0]; the end nodes' cells stick out by Δe/2, so they
  // get half weight: Σ m Δe = (Z − 1 + 2·½) (e0/Z) / e0 = 1.
  std::vector<double> m(n, 1.0 / energyMax);
  m.front() *= 0.5;
  m.back() *= 0.5;
  return m;
}

std::vector<double> densityFromEnergies(std::span<const double> energies, double energyMax, int energyIntervals) {
  const auto n = static_cast<std::size_t>(energyIntervals) + 1;
  const double de = energyMax / energyIntervals;
  if (energies.empty()) {
    return uniformDensity(energyMax, energyIntervals);
  }
  std::vector<double> m(n, 0.0);
  for (double e : energies) {
    const double position = std::clamp(e, 0.0, energyMax) / de;
    const auto lower = std::min(static_cast<std::size_t>(position), n - 2);
    const double weight = position - static_cast<double>(lower);
    m[lower] += 1.0 - weight;
    m[lower + 1] += weight;
  }
  const double scale = 1.0 / (static_cast<double>(energies.size()) * de);
  for (double& v : m) v *= scale;
  return m;
}

void MfgSolver::bestResponse(const MfgProblem& problem, std::span<const double> meanPowerIn, MfgSolution& out) {
  const int y = problem.subslots();
  const auto n = static_cast<std::size_t>(problem.nodes());
  const double de = problem.energyStep();
  const double dtSub = problem.stepDuration / substeps_;
  const double others = std::max(0, problem.population - 2);
  const double gamma = problem.sinrThreshold;
  cost_.resize(n);
  bufferA_.resize(n);
  bufferB_.resize(n);
  std::fill_n(out.value.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * n), n, 0.0);  // u(Y) = 0
  for (int t = y - 1; t >= 0; --t) {
    const auto k = static_cast<std::size_t>(t);
    const double g = problem.linkGain[k];
    out.meanPowerAssumed[k] = meanPowerIn[k];
    const double interferenceUav = others * meanPowerIn[k] * problem.meanGainUav[k];
    out.interferenceUav[k] = interferenceUav;
    const double interference = interferenceUav + (problem.jammingAware ? out.jamming[k] : 0.0);
    const double need = gamma * (interference + problem.noisePower);  // γ(Ī + σ²)
    const double target = need / g;
    const double scale = 1.0 / (2.0 * problem.omega1 * g * g);
    const double base = problem.omega2 * interference * interference;
    const double* next = out.value.data() + (k + 1) * n;
    double* gradient = out.valueGradient.data() + k * n;
    double* policy = out.policy.data() + k * n;
    // eq. (21), clipped; no power without energy (node 0, whose ghost gradient is 0).
    gradient[0] = 0.0;
    policy[0] = 0.0;
    cost_[0] = problem.omega1 * need * need + base;
    const double inverseStep = 1.0 / de;
    const double pMax = problem.pMax;
    const double omega1 = problem.omega1;
    for (std::size_t z = 1; z < n; ++z) {
      const double ue = (next[z] - next[z - 1]) * inverseStep;
      gradient[z] = ue;
      const double p = std::min(std::max(target + ue * scale, 0.0), pMax);
      policy[z] = p;
      const double miss = p * g - need;
      cost_[z] = omega1 * miss * miss + base;
    }
    const std::span<const double> policyRow(policy, n);
    advanceSubslot({next, n}, {out.value.data() + k * n, n}, substeps_, bufferA_, bufferB_,
                   [&](std::span<const double> in, std::span<double> to) {
                     hjbStep(in, policyRow, cost_, dtSub, de, problem.energyNoise, to);
                   });
  }
}

void MfgSolver::forward(const MfgProblem& problem, std::span<const double> m0, bool instant, MfgSolution& out) {
  const int y = problem.subslots();
  const auto n = static_cast<std::size_t>(problem.nodes());
  const double de = problem.energyStep();
  const double dtSub = problem.stepDuration / substeps_;
  const double others = std::max(0, problem.population - 2);
  bufferA_.resize(n);
  bufferB_.resize(n);
  cost_.resize(n);
  std::copy_n(m0.begin(), n, out.density.begin());
  for (int t = 0; t < y; ++t) {
    const auto k = static_cast<std::size_t>(t);
    const double* m = out.density.data() + k * n;
    double* policy = out.policy.data() + k * n;
    if (instant) {
      // Rebuild this sub-slot's policy around its static equilibrium in p̄,
      // keeping the value gradient of the backward sweep.
      const double g = problem.linkGain[k];
      const double a = problem.sinrThreshold * others * problem.meanGainUav[k] / g;
      const double b = problem.sinrThreshold * ((problem.jammingAware ? out.jamming[k] : 0.0) + problem.noisePower) / g;
      const double scale = 1.0 / (2.0 * problem.omega1 * g * g);
      const double* gradient = out.valueGradient.data() + k * n;
      for (std::size_t z = 0; z < n; ++z) cost_[z] = b + gradient[z] * scale;
      const double x = staticEquilibrium({m, n}, cost_, a, problem.pMax, de, settings_.selection,
                                         out.meanPowerAssumed[k], workspace_);
      const double pMax = problem.pMax;
      policy[0] = 0.0;
      for (std::size_t z = 1; z < n; ++z) policy[z] = std::min(std::max(a * x + cost_[z], 0.0), pMax);
    }
    const std::span<const double> policyRow(policy, n);
    double mean = 0.0;
    for (std::size_t z = 0; z < n; ++z) mean += policyRow[z] * m[z];
    out.meanPower[k] = mean * de;
    advanceSubslot({m, n}, {out.density.data() + (k + 1) * n, n}, substeps_, bufferA_, bufferB_,
                   [&](std::span<const double> in, std::span<double> to) {
                     fpkStep(in, policyRow, dtSub, de, problem.energyNoise, to);
                   });
  }
}

std::vector<double> MfgSolver::policyValue(const MfgProblem& problem, std::span<const double> policy,
                                           std::span<const double> cost) {
  problem.validate();
  const auto y = static_cast<std::size_t>(problem.subslots());
  const auto n = static_cast<std::size_t>(problem.nodes());
  SWARMTRACK_CHECK(policy.size() == y * n && cost.size() == y * n, "policyValue: tables are Y x nodes");
  const int substeps = fpkSubsteps(problem.stepDuration, problem.energyStep(), problem.pMax, problem.energyNoise);
  const double dtSub = problem.stepDuration / substeps;
  std::vector<double> u((y + 1) * n, 0.0);
  std::vector<double> a(n);
  std::vector<double> b(n);
  for (std::size_t t = y; t-- > 0;) {
    advanceSubslot(std::span<const double>(u).subspan((t + 1) * n, n), std::span<double>(u).subspan(t * n, n), substeps,
                   a, b, [&](std::span<const double> in, std::span<double> to) {
                     hjbStep(in, policy.subspan(t * n, n), cost.subspan(t * n, n), dtSub, problem.energyStep(),
                             problem.energyNoise, to);
                   });
  }
  return u;
}

std::vector<double> MfgSolver::propagate(const MfgProblem& problem, std::span<const double> m0,
                                         std::span<const double> policy) {
  problem.validate();
  const auto y = static_cast<std::size_t>(problem.subslots());
  const auto n = static_cast<std::size_t>(problem.nodes());
  SWARMTRACK_CHECK(policy.size() == y * n && m0.size() == n, "propagate: sizes");
  const int substeps = fpkSubsteps(problem.stepDuration, problem.energyStep(), problem.pMax, problem.energyNoise);
  const double dtSub = problem.stepDuration / substeps;
  std::vector<double> m((y + 1) * n, 0.0);
  std::copy(m0.begin(), m0.end(), m.begin());
  std::vector<double> a(n);
  std::vector<double> b(n);
  for (std::size_t t = 0; t < y; ++t) {
    advanceSubslot(std::span<const double>(m).subspan(t * n, n), std::span<double>(m).subspan((t + 1) * n, n), substeps,
                   a, b, [&](std::span<const double> in, std::span<double> to) {
                     fpkStep(in, policy.subspan(t * n, n), dtSub, problem.energyStep(), problem.energyNoise, to);
                   });
  }
  return m;
}

}  // namespace swarmtrack
