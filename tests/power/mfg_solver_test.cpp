// The MFG discretisation (SPEC §5) and its fixed point.
#include "swarmtrack/core/rng.hpp"
#include "swarmtrack/power/mfg_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace swarmtrack {
namespace {

// A problem with constant geometry; κ = γ (N − 2) ḡ^U / g is set directly.
MfgProblem constantProblem(double kappa, double meanGainJammer = 1e-4, int subslots = 100) {
  MfgProblem problem;
  const double g = 3.7e-3;
  problem.population = 100;
  problem.jammers = 5;
  problem.linkGain.assign(static_cast<std::size_t>(subslots), g);
  problem.meanGainUav.assign(static_cast<std::size_t>(subslots), kappa * g / (problem.sinrThreshold * 98.0));
  problem.meanGainJammer.assign(static_cast<std::size_t>(subslots), meanGainJammer);
  return problem;
}

double mass(std::span<const double> m, double de) { return std::accumulate(m.begin(), m.end(), 0.0) * de; }

struct Moments {
  double mean = 0.0;
  double variance = 0.0;
};

Moments moments(std::span<const double> m, double de) {
  Moments result;
  double total = 0.0;
  for (std::size_t z = 0; z < m.size(); ++z) {
    total += m[z];
    result.mean += m[z] * static_cast<double>(z) * de;
  }
  result.mean /= total;
  for (std::size_t z = 0; z < m.size(); ++z) {
    const double d = static_cast<double>(z) * de - result.mean;
    result.variance += m[z] * d * d;
  }
  result.variance /= total;
  return result;
}

// Row t of a row-major table.
std::span<const double> row(const std::vector<double>& table, int t, int nodes) {
  return {table.data() + static_cast<std::size_t>(t) * static_cast<std::size_t>(nodes),
          static_cast<std::size_t>(nodes)};
}

TEST(Fpk, ConservesMassAndPositivityUnderRandomPolicies) {
  // Both the default grid and a fine one that needs sub-steps in time.
  for (int intervals : {50, 200}) {
    MfgProblem problem = constantProblem(0.5);
    problem.energyIntervals = intervals;
    problem.energyNoise = 0.03;
    const int nodes = problem.nodes();
    const double de = problem.energyStep();
    Rng rng(7 + static_cast<std::uint64_t>(intervals));
    std::vector<double> m0(static_cast<std::size_t>(nodes));
    for (double& v : m0) v = rng.uniform01();
    const double scale = 1.0 / mass(m0, de);
    for (double& v : m0) v *= scale;
    std::vector<double> policy(static_cast<std::size_t>(problem.subslots() * nodes));
    for (std::size_t i = 0; i < policy.size(); ++i)
      policy[i] = i % static_cast<std::size_t>(nodes) == 0 ? 0.0 : problem.pMax * rng.uniform01();
    const std::vector<double> density = MfgSolver::propagate(problem, m0, policy);
    for (int t = 0; t <= problem.subslots(); ++t) {
      const auto m = row(density, t, nodes);
      EXPECT_NEAR(mass(m, de), 1.0, 1e-12) << "Z " << intervals << " t " << t;
      EXPECT_GE(*std::min_element(m.begin(), m.end()), 0.0) << "Z " << intervals << " t " << t;
    }
  }
  EXPECT_EQ(fpkSubsteps(0.1, 1.0 / 50, 0.1, 0.01), 1);
  EXPECT_EQ(fpkSubsteps(0.2, 1.0 / 50, 0.1, 0.0), 1);    // Courant exactly 1 (up to rounding): no split
  EXPECT_EQ(fpkSubsteps(0.1, 1.0 / 200, 0.1, 0.03), 6);  // 2 + 3.6 → 6
}

TEST(Fpk, SubstepCountKeepsTheSchemeMonotone) {
  // δt (p_max/Δe + ν²/Δe²) ≤ 1 after splitting, and not split when already ≤ 1.
  for (double de : {0.02, 0.005, 0.001}) {
    for (double nu : {0.0, 0.01, 0.05}) {
      const int n = fpkSubsteps(0.1, de, 0.1, nu);
      const double courant = 0.1 * (0.1 / de + nu * nu / (de * de));
      EXPECT_LE(courant / n, 1.0 + 1e-12);
      if (courant <= 1.0) {
        EXPECT_EQ(n, 1);
      }
      if (n > 1) {
        EXPECT_GT(courant / (n - 1), 1.0 - 1e-12);
      }
    }
  }
}

TEST(Fpk, ConstantPowerTranslatesDownInEnergyAtSpeedP) {
  MfgProblem problem = constantProblem(0.5, 1e-4, 60);
  problem.energyNoise = 0.0;
  const int nodes = problem.nodes();
  const double de = problem.energyStep();
  const double p = 0.05;
  std::vector<double> m0(static_cast<std::size_t>(nodes), 0.0);
  m0[40] = 1.0 / de;  // all mass at 0.8 J
  std::vector<double> policy(static_cast<std::size_t>(problem.subslots() * nodes), p);
  for (int t = 0; t < problem.subslots(); ++t) policy[static_cast<std::size_t>(t * nodes)] = 0.0;
  const std::vector<double> density = MfgSolver::propagate(problem, m0, policy);
  // Upwind moves each parcel one node down with probability c = p Δt/Δe per
  // step: the mean falls by exactly p Δt, the variance grows by c(1 − c) Δe².
  const double c = p * problem.stepDuration / de;
  for (int t = 0; t <= problem.subslots(); ++t) {
    const Moments mo = moments(row(density, t, nodes), de);
    const double time = t * problem.stepDuration;
    EXPECT_NEAR(mo.mean, 0.8 - p * time, 1e-12) << "t " << t;
    EXPECT_NEAR(mo.variance, t * c * (1.0 - c) * de * de, 1e-12) << "t " << t;
  }
  const auto last = row(density, problem.subslots(), nodes);
  const auto peak = std::max_element(last.begin(), last.end()) - last.begin();
  EXPECT_NEAR(static_cast<double>(peak) * de, 0.8 - p * 6.0, de);
}

TEST(Fpk, PureDiffusionVarianceGrowsAsNuSquaredT) {
  for (double nu : {0.01, 0.05}) {
    MfgProblem problem = constantProblem(0.5);
    problem.energyNoise = nu;
    const int nodes = problem.nodes();
    const double de = problem.energyStep();
    std::vector<double> m0(static_cast<std::size_t>(nodes), 0.0);
    m0[25] = 1.0 / de;  // 0.5 J, far from both walls
    const std::vector<double> policy(static_cast<std::size_t>(problem.subslots() * nodes), 0.0);
    const std::vector<double> density = MfgSolver::propagate(problem, m0, policy);
    for (int t = 1; t <= problem.subslots(); ++t) {
      const Moments mo = moments(row(density, t, nodes), de);
      const double expected = nu * nu * t * problem.stepDuration;
      EXPECT_NEAR(mo.mean, 0.5, 1e-12);
      // Exact for the random walk away from the walls; the walls are > 10 σ away for ν = 0.01
      // and ~3 σ for ν = 0.05 at the end, which the 1 % bound covers.
      EXPECT_NEAR(mo.variance, expected, 1e-2 * expected) << "nu " << nu << " t " << t;
    }
  }
}

TEST(Hjb, FixedPolicyConstantCostIsLinearInTimeToGo) {
  MfgProblem problem = constantProblem(0.5);
  const int nodes = problem.nodes();
  const auto cells = static_cast<std::size_t>(problem.subslots() * nodes);
  Rng rng(3);
  std::vector<double> policy(cells);
  for (double& v : policy) v = problem.pMax * rng.uniform01();
  const double c0 = 2.5e-6;
  const std::vector<double> cost(cells, c0);
  const std::vector<double> u = MfgSolver::policyValue(problem, policy, cost);
  // u(t, e) = c0 (T − t) for every policy and ν: no gradient, no curvature.
  for (int t = 0; t <= problem.subslots(); ++t) {
    for (int z = 0; z < nodes; ++z) {
      const double expected = c0 * (problem.subslots() - t) * problem.stepDuration;
      EXPECT_NEAR(u[static_cast<std::size_t>(t * nodes + z)], expected, 1e-12 * c0 * 10.0) << t << "," << z;
    }
  }
}

TEST(Hjb, FixedPolicyLinearCostMatchesClosedFormToFirstOrder) {
  // u_t − p u_e + a e = 0, u(T) = 0  ⇒  u = a e τ − a p τ²/2 (τ = T − t).
  // The explicit scheme is exact in e and carries a first-order time error
  // a p τ Δt / 2, at nodes the e = 0 boundary has not reached (z > n).
  const double a = 1e-5;
  const double p = 0.05;
  double previousError = 0.0;
  for (int subslots : {50, 100}) {
    MfgProblem problem = constantProblem(0.5, 1e-4, subslots);
    problem.stepDuration = 10.0 / subslots;
    problem.energyNoise = 0.0;
    const int nodes = problem.nodes();
    const double de = problem.energyStep();
    const auto cells = static_cast<std::size_t>(subslots * nodes);
    std::vector<double> policy(cells, p);
    std::vector<double> cost(cells);
    for (std::size_t i = 0; i < cells; ++i) {
      const auto z = static_cast<int>(i % static_cast<std::size_t>(nodes));
      cost[i] = a * z * de;
      if (z == 0) policy[i] = 0.0;
    }
    const std::vector<double> u = MfgSolver::policyValue(problem, policy, cost);
    for (int t = 0; t < subslots; ++t) {
      const int steps = subslots - t;
      const double tau = steps * problem.stepDuration;
      for (int z = 0; z < nodes; ++z) {
        const double e = z * de;
        const double closed = a * e * tau - a * p * tau * tau / 2.0;
        const double value = u[static_cast<std::size_t>(t * nodes + z)];
        // Only nodes the boundary has not influenced: backward differences reach one node per step
        // and p Δt / Δe < 1, so after `steps` steps node z depends on nodes ≥ z − steps.
        if (z - steps < 1) continue;
        EXPECT_NEAR(value, closed + a * p * tau * problem.stepDuration / 2.0, 1e-15) << t << "," << z;
      }
    }
    // The error at a fixed point (τ = 4 s, e = e0) halves with Δt: first order.
    const int t4 = subslots - static_cast<int>(std::lround(4.0 / problem.stepDuration));
    const double tau4 = 4.0;
    const double error =
        std::abs(u[static_cast<std::size_t>(t4 * nodes + nodes - 1)] - (a * 1.0 * tau4 - a * p * tau4 * tau4 / 2.0));
    EXPECT_GT(error, 0.0);
    if (previousError > 0.0) {
      EXPECT_NEAR(error / previousError, 0.5, 1e-9);
    }
    previousError = error;
  }
}

TEST(Hjb, DiffusionTermUsesDeltaESquared) {
  // p = 0, c = e²: u_t + ν²/2 u_ee + e² = 0, u(T) = 0  ⇒  u = e² τ + ν² τ²/2. The
  // second difference is exact for quadratics; the explicit time step leaves
  // −ν² τ δt/2 (δt = Δt / sub-steps). Checked where the Neumann walls have not
  // reached: the stencil spreads one node per time step.
  MfgProblem problem = constantProblem(0.5);
  problem.energyNoise = 0.05;  // Courant 0.5 + 0.625: two sub-steps per sub-slot
  const int substeps = fpkSubsteps(problem.stepDuration, problem.energyStep(), problem.pMax, problem.energyNoise);
  ASSERT_EQ(substeps, 2);
  const double dt = problem.stepDuration / substeps;
  const int nodes = problem.nodes();
  const double de = problem.energyStep();
  const auto cells = static_cast<std::size_t>(problem.subslots() * nodes);
  const std::vector<double> policy(cells, 0.0);
  std::vector<double> cost(cells);
  for (std::size_t i = 0; i < cells; ++i) {
    const double e = static_cast<double>(i % static_cast<std::size_t>(nodes)) * de;
    cost[i] = e * e;
  }
  const std::vector<double> u = MfgSolver::policyValue(problem, policy, cost);
  const double nu2 = problem.energyNoise * problem.energyNoise;
  int checked = 0;
  for (int t = 0; t < problem.subslots(); ++t) {
    const int steps = (problem.subslots() - t) * substeps;
    const double tau = (problem.subslots() - t) * problem.stepDuration;
    for (int z = steps; z <= nodes - 1 - steps; ++z) {
      const double e = z * de;
      const double expected = e * e * tau + nu2 * tau * tau / 2.0 - nu2 * tau * dt / 2.0;
      EXPECT_NEAR(u[static_cast<std::size_t>(t * nodes + z)], expected, 1e-14 * (1.0 + expected)) << t << "," << z;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);  // up to 12 sub-slots back at the centre
}

// A converged solution satisfies every equilibrium condition.
void expectEquilibrium(const MfgProblem& problem, const MfgSolution& s, double kappa) {
  const MfgStats& st = s.stats;
  EXPECT_TRUE(st.converged) << st.note;
  EXPECT_LE(st.residual, 1e-9);
  EXPECT_LE(st.massError, 1e-12);
  EXPECT_GE(st.minDensity, 0.0);
  EXPECT_NEAR(st.kappaMean, kappa, 1e-9 * kappa);
  // The converged policy is non-decreasing in energy at every sub-slot.
  for (int t = 0; t < s.subslots; ++t) {
    for (int z = 0; z + 1 < s.nodes; ++z) EXPECT_GE(s.p(t, z + 1), s.p(t, z) - 1e-12) << "t " << t << " z " << z;
  }
  // Independent check with the plain map (no static-equilibrium step): the
  // best response to the returned mean field is the returned policy.
  MfgSolverSettings plain;
  plain.instantEquilibrium = false;
  MfgSolver checker(plain);
  MfgSolution again;
  checker.evaluate(problem, std::span<const double>(s.density.data(), static_cast<std::size_t>(s.nodes)), s.meanPower,
                   again);
  double policyChange = 0.0;
  for (std::size_t i = 0; i < s.policy.size(); ++i)
    policyChange = std::max(policyChange, std::abs(again.policy[i] - s.policy[i]));
  EXPECT_LE(policyChange, 1e-9);
  double meanPowerChange = 0.0;
  for (int t = 0; t < s.subslots; ++t) {
    meanPowerChange = std::max(meanPowerChange, std::abs(again.meanPower[static_cast<std::size_t>(t)] -
                                                         s.meanPower[static_cast<std::size_t>(t)]));
  }
  EXPECT_LE(meanPowerChange, 1e-9);
}

TEST(FixedPoint, ConvergesBelowAndAboveTheFeasibilityLimit) {
  for (double kappa : {0.5, 2.0}) {
    const MfgProblem problem = constantProblem(kappa);
    const std::vector<double> m0 = uniformDensity(problem.energyMax, problem.energyIntervals);
    for (auto selection : {MfgSolverSettings::Selection::kHighest, MfgSolverSettings::Selection::kLowest,
                           MfgSolverSettings::Selection::kNearest}) {
      MfgSolverSettings settings;
      settings.selection = selection;
      MfgSolver solver(settings);
      const MfgSolution s = solver.solve(problem, m0);
      SCOPED_TRACE("kappa " + std::to_string(kappa) + " selection " + std::to_string(static_cast<int>(selection)));
      expectEquilibrium(problem, s, kappa);
      EXPECT_EQ(s.stats.note.find("no interior equilibrium") != std::string::npos, kappa >= 1.0);
    }
  }
}

TEST(FixedPoint, FeasibleSlotHasOneEquilibriumWhateverTheMethod) {
  // κ < 1: every method and both selections reach the same equilibrium.
  const MfgProblem problem = constantProblem(0.5);
  const std::vector<double> m0 = uniformDensity(problem.energyMax, problem.energyIntervals);
  MfgSolver reference;
  const MfgSolution expected = reference.solve(problem, m0);
  ASSERT_TRUE(expected.stats.converged);
  // The energy term matters here: some UAVs run short (not the trivial p = target everywhere).
  EXPECT_GT(expected.stats.kappaMean, 0.0);
  for (auto method : {MfgSolverSettings::Method::kDamped, MfgSolverSettings::Method::kAnderson,
                      MfgSolverSettings::Method::kFictitious}) {
    for (bool instant : {true, false}) {
      MfgSolverSettings settings;
      settings.method = method;
      settings.instantEquilibrium = instant;
      settings.maxIterations = 5000;
      MfgSolver solver(settings);
      const MfgSolution s = solver.solve(problem, m0);
      if (method == MfgSolverSettings::Method::kFictitious && !s.stats.converged) {
        // Fictitious play converges like 1/k; it need not reach 1e-9, but it must approach.
        EXPECT_LT(s.stats.meanPowerResidual, 1e-4);
        continue;
      }
      ASSERT_TRUE(s.stats.converged) << static_cast<int>(method) << " instant " << instant;
      for (std::size_t i = 0; i < s.policy.size(); ++i) ASSERT_NEAR(s.policy[i], expected.policy[i], 1e-8);
    }
  }
}

TEST(FixedPoint, WarmStartFromOwnSolutionConvergesAtOnce) {
  const MfgProblem problem = constantProblem(2.0);
  const std::vector<double> m0 = uniformDensity(problem.energyMax, problem.energyIntervals);
  MfgSolver solver;
  const MfgSolution cold = solver.solve(problem, m0);
  ASSERT_TRUE(cold.stats.converged);
  EXPECT_FALSE(cold.stats.warmStarted);
  const MfgSolution warm = solver.solve(problem, m0, cold.meanPowerAssumed);
  EXPECT_TRUE(warm.stats.warmStarted);
  EXPECT_TRUE(warm.stats.converged);
  EXPECT_LE(warm.stats.iterations, 2);
  EXPECT_LT(warm.stats.iterations, cold.stats.iterations);
}

TEST(FixedPoint, WeightsDoNotChangeThePolicy) {
  // c = ω1 (p g − γ(Ī+σ²))² + ω2 Ī²: ω2's term does not depend on the own
  // power, and u_e scales with ω1, so p depends only on u_e/ω1 — neither weight moves it.
  const MfgProblem base = constantProblem(0.5);
  const std::vector<double> m0 = uniformDensity(base.energyMax, base.energyIntervals);
  MfgSolver solver;
  const MfgSolution reference = solver.solve(base, m0);
  for (auto [omega1, omega2] : {std::pair{1.0, 0.0}, std::pair{1.0, 7.0}, std::pair{4.0, 1.0}}) {
    MfgProblem problem = base;
    problem.omega1 = omega1;
    problem.omega2 = omega2;
    const MfgSolution s = solver.solve(problem, m0);
    ASSERT_TRUE(s.stats.converged);
    for (std::size_t i = 0; i < s.policy.size(); ++i) ASSERT_NEAR(s.policy[i], reference.policy[i], 1e-10);
    if (omega2 != 1.0 || omega1 != 1.0) {
      EXPECT_NE(s.u(0, 25), reference.u(0, 25));  // the value does change
    }
  }
}

TEST(FixedPoint, JammingOnlyEntersThroughTheJammingAwareGame) {
  // With Ī^J dropped the policy ignores ḡ^J entirely.
  MfgProblem aware = constantProblem(0.5, 1e-4);
  MfgProblem unaware = aware;
  unaware.jammingAware = false;
  MfgProblem unawareMoreJamming = unaware;
  for (double& v : unawareMoreJamming.meanGainJammer) v *= 10.0;
  const std::vector<double> m0 = uniformDensity(aware.energyMax, aware.energyIntervals);
  MfgSolver solver;
  const MfgSolution a = solver.solve(aware, m0);
  const MfgSolution b = solver.solve(unaware, m0);
  const MfgSolution c = solver.solve(unawareMoreJamming, m0);
  ASSERT_TRUE(a.stats.converged && b.stats.converged && c.stats.converged);
  for (std::size_t i = 0; i < b.policy.size(); ++i) ASSERT_EQ(b.policy[i], c.policy[i]);
  // Jamming-aware UAVs spend more to hold the SINR against the jamming.
  EXPECT_GT(a.meanPower[0], b.meanPower[0] * 1.5);
}

TEST(Density, CloudInCellKeepsMassAndMean) {
  const std::vector<double> energies = {0.0, 0.013, 0.5, 0.777, 1.0, 1.2, -0.1};
  const std::vector<double> m = densityFromEnergies(energies, 1.0, 50);
  const double de = 0.02;
  EXPECT_NEAR(mass(m, de), 1.0, 1e-14);
  double mean = 0.0;
  for (std::size_t z = 0; z < m.size(); ++z) mean += m[z] * static_cast<double>(z) * de * de;
  const double clamped = (0.0 + 0.013 + 0.5 + 0.777 + 1.0 + 1.0 + 0.0) / 7.0;
  EXPECT_NEAR(mean, clamped, 1e-14);
  const std::vector<double> uniform = uniformDensity(1.0, 50);
  EXPECT_NEAR(mass(uniform, de), 1.0, 1e-14);
  EXPECT_EQ(densityFromEnergies({}, 1.0, 50), uniform);
}

}  // namespace
}  // namespace swarmtrack
