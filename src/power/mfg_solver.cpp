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

namespace {

// staticEquilibrium for `selection: highest` once h is known not to be
// monotone (the engine's case). It returns bit for bit what the generic walk
// below returns for highest, with less work: every node's thresholds are
// computed once (one vectorised loop) and kept for all passes; the scan
// starts from the first piece's sums (its starting classes are the first
// piece's, summed in the same order), builds its event lists only when the
// walk fails, merges the two lists lazily when both are already in order
// (the merged list is sorted exactly then), and sorts the merged list, as
// before, when not.
double highestRoot(std::span<const double> m, std::span<const double> c, double a, double pMax, double energyStep,
                   EquilibriumWorkspace& workspace) {
  using Event = std::pair<double, int>;
  const std::size_t n = m.size();
  const double inverseA = 1.0 / a;
  if (workspace.onAt.size() < n) workspace.onAt.resize(n);
  if (workspace.fullAt.size() < n) workspace.fullAt.resize(n);
  if (workspace.on.size() < n) workspace.on.resize(n);
  if (workspace.full.size() < n) workspace.full.resize(n);
  double* onAt = workspace.onAt.data();
  double* fullAt = workspace.fullAt.data();
  Event* onEvents = workspace.on.data();
  Event* fullEvents = workspace.full.data();
  std::size_t onCount = 0;
  std::size_t fullCount = 0;
  bool inOrder = true;  // both lists descending
  double lastOn = std::numeric_limits<double>::infinity();
  double lastFull = std::numeric_limits<double>::infinity();
  for (std::size_t z = 1; z < n; ++z) {
    onAt[z] = -c[z] * inverseA;            // a x + c = 0
    fullAt[z] = (pMax - c[z]) * inverseA;  // a x + c = p_max
  }
  // The classes of the nodes just below `edge`, summed in node order: `mass`,
  // `weighted` the mass and Σ m c of the unclipped nodes, `full` the
  // p_max-weighted mass of the saturated ones, `kink` the first kink below.
  auto classify = [&](double edge, double& mass, double& weighted, double& full, double& kink) {
    mass = 0.0;
    weighted = 0.0;
    full = 0.0;
    kink = 0.0;
    for (std::size_t z = 1; z < n; ++z) {
      if (m[z] == 0.0) continue;
      if (fullAt[z] < edge) {
        full += m[z] * pMax;
        kink = std::max(kink, fullAt[z]);
      } else if (onAt[z] < edge) {
        mass += m[z];
        weighted += m[z] * c[z];
        kink = std::max(kink, onAt[z]);
      }
    }
  };
  double s = 0.0;
  double cSum = 0.0;
  double saturated = 0.0;
  double next = 0.0;
  classify(pMax, s, cSum, saturated, next);
  // Fast path: the first few pieces from p_max down, each summed afresh.
  double edge = pMax;
  for (int piece = 0; piece < 4; ++piece) {
    double pieceS = s;
    double pieceC = cSum;
    double pieceSaturated = saturated;
    if (piece > 0) classify(edge, pieceS, pieceC, pieceSaturated, next);
    const double hEdge = energyStep * (a * pieceS * edge + pieceC + pieceSaturated) - edge;
    const double hNext = energyStep * (a * pieceS * next + pieceC + pieceSaturated) - next;
    if (hNext >= 0.0) {
      if (hEdge == hNext) return std::clamp(edge, 0.0, pMax);
      return std::clamp(edge + (next - edge) * hEdge / (hEdge - hNext), 0.0, pMax);
    }
    if (next <= 0.0) break;
    edge = next;
  }
  // Sorted scan over every kink from p_max down, with running sums starting
  // from the first piece's. Event lists in node order, as the generic scan
  // builds them for highest.
  for (std::size_t z = 1; z < n; ++z) {
    if (m[z] == 0.0) continue;
    const double on = onAt[z];
    const double full = fullAt[z];
    const int node = static_cast<int>(z);
    if (full < pMax) {
      if (full > 0.0) {
        inOrder = inOrder && !(full > lastFull);
        lastFull = full;
        fullEvents[fullCount++] = Event(full, 2 * node + 1);
      }
      if (on > 0.0) {
        inOrder = inOrder && !(on > lastOn);
        lastOn = on;
        onEvents[onCount++] = Event(on, 2 * node);
      }
    } else if (on < pMax && on > 0.0) {
      inOrder = inOrder && !(on > lastOn);
      lastOn = on;
      onEvents[onCount++] = Event(on, 2 * node);
    }
  }
  auto h = [&](double x) { return energyStep * (a * s * x + cSum + saturated) - x; };
  double from = pMax;
  // One piece ending at `to` (0 after the last event); true when the root is in it.
  auto piece = [&](double to, double& root) {
    const double hFrom = h(from);
    const double hTo = h(to);
    if (hTo >= 0.0) {
      root = hFrom == hTo ? std::clamp(from, 0.0, pMax)
                          : std::clamp(from + (to - from) * hFrom / (hFrom - hTo), 0.0, pMax);
      return true;
    }
    return false;
  };
  auto cross = [&](const Event& event) {
    const auto z = static_cast<std::size_t>(event.second) >> 1U;
    if ((event.second & 1) != 0) {  // leaving saturation downwards
      saturated -= m[z] * pMax;
      s += m[z];
      cSum += m[z] * c[z];
    } else {
      s -= m[z];
      cSum -= m[z] * c[z];
    }
    from = event.first;
  };
  double root = 0.0;
  if (inOrder) {
    // std::merge's order: the full list's head first only when strictly greater.
    std::size_t i = 0;
    std::size_t j = 0;
    while (i < onCount || j < fullCount) {
      const Event& event =
          j < fullCount && (i == onCount || fullEvents[j].first > onEvents[i].first) ? fullEvents[j++] : onEvents[i++];
      if (piece(event.first, root)) return root;
      cross(event);
    }
  } else {
    const auto before = [](const Event& l, const Event& r) { return l.first > r.first; };
    auto& events = workspace.events;
    events.resize(onCount + fullCount);
    std::merge(onEvents, onEvents + onCount, fullEvents, fullEvents + fullCount, events.begin(), before);
    std::sort(events.begin(), events.end(), before);
    for (const Event& event : events) {
      if (piece(event.first, root)) return root;
      cross(event);
    }
  }
  if (piece(0.0, root)) return root;
  return 0.0;  // unreachable for h(0) ≥ 0 ≥ h(p_max), kept for rounding
}

}  // namespace

double staticEquilibrium(std::span<const double> m, std::span<const double> c, double a, double pMax, double energyStep,
                         MfgSolverSettings::Selection selection, double hint, EquilibriumWorkspace& workspace) {
  const std::size_t n = m.size();
  if (!(a > 0.0)) {  // no coupling: p̄ is what the fixed row gives
    double sum = 0.0;
    for (std::size_t z = 1; z < n; ++z) sum += m[z] * std::clamp(c[z], 0.0, pMax);
    return std::clamp(sum * energyStep, 0.0, pMax);
  }
  // On each piece, ψ(x) = Δe (a S x + C + P): S, C the mass and Σ m c of the
  // unclipped nodes, P the p_max-weighted mass of the saturated ones. Events
  // move a node between the three classes; kinds: 0 off→on, 1 on→saturated.
  // `highest` has its own scan (highestRoot); `lowest` and `nearest` scan
  // upwards from 0, `nearest` through every piece.
  const bool nearest = selection == MfgSolverSettings::Selection::kNearest;
  const double inverseA = 1.0 / a;
  // Value and slope of h at x (the slope of the piece to the right of x).
  auto evaluateAt = [&](double x, double& slope) {
    double active = 0.0;
    double sum = 0.0;
    for (std::size_t z = 1; z < n; ++z) {
      const double p = a * x + c[z];
      if (p >= pMax) {
        sum += m[z] * pMax;
      } else if (p > 0.0 || (p == 0.0 && a > 0.0)) {
        sum += m[z] * p;
        active += m[z];
      }
    }
    slope = energyStep * a * active - 1.0;
    return energyStep * sum - x;
  };
  double mass = 0.0;
  for (std::size_t z = 1; z < n; ++z) mass += m[z];
  if (energyStep * a * mass < 1.0) {
    // h is strictly decreasing: one root. Newton on the piecewise-linear h,
    // safeguarded by bisection, from the hint; exact once in the root's piece.
    double lo = 0.0;
    double hi = pMax;
    double x = std::clamp(hint, 0.0, pMax);
    for (int step = 0; step < 100; ++step) {
      double slope = 0.0;
      const double value = evaluateAt(x, slope);
      if (value == 0.0) return x;
      if (value > 0.0) {
        lo = x;
      } else {
        hi = x;
      }
      double next = x - value / slope;  // slope < 0
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (next == x || hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * pMax) return next;
      x = next;
    }
    return x;
  }
  if (selection == MfgSolverSettings::Selection::kHighest) return highestRoot(m, c, a, pMax, energyStep, workspace);
  // From here on the scan goes upwards from 0 (`lowest`; `nearest` through every piece).
  if (!nearest) {
    // Fast path: walk the first few pieces from 0 with one O(n) pass each
    // (class of every node just above the edge, and the next kink); the root
    // is almost always there. Otherwise the sorted scan below.
    double edge = 0.0;
    for (int piece = 0; piece < 4; ++piece) {
      double s = 0.0;
      double cSum = 0.0;
      double saturated = 0.0;
      double next = pMax;
      for (std::size_t z = 1; z < n; ++z) {
        if (m[z] == 0.0) continue;
        const double on = -c[z] * inverseA;
        const double full = (pMax - c[z]) * inverseA;
        if (full <= edge) {
          saturated += m[z] * pMax;
        } else if (on <= edge) {
          s += m[z];
          cSum += m[z] * c[z];
          next = std::min(next, full);
        } else {
          next = std::min(next, on);
        }
      }
      const double hEdge = energyStep * (a * s * edge + cSum + saturated) - edge;
      const double hNext = energyStep * (a * s * next + cSum + saturated) - next;
      if (hNext <= 0.0) {
        if (hEdge == hNext) return std::clamp(edge, 0.0, pMax);
        return std::clamp(edge + (next - edge) * hEdge / (hEdge - hNext), 0.0, pMax);
      }
      if (next >= pMax) break;
      edge = next;
    }
  }
  double best = 0.0;
  double bestDistance = std::numeric_limits<double>::infinity();
  auto offer = [&](double root) {
    if (std::abs(root - hint) < bestDistance) {
      bestDistance = std::abs(root - hint);
      best = root;
    }
  };
  auto& onEvents = workspace.on;
  auto& fullEvents = workspace.full;
  auto& events = workspace.events;
  onEvents.clear();
  fullEvents.clear();
  double s = 0.0;
  double cSum = 0.0;
  double saturated = 0.0;
  // Nodes are visited so that each event list comes out in scan order when c
  // is non-decreasing in z (the usual case: the policy rises with energy);
  // otherwise the merged list is sorted below.
  for (std::size_t i = 1; i < n; ++i) {
    const std::size_t z = n - i;
    if (m[z] == 0.0) continue;
    const double on = -c[z] * inverseA;            // a x + c = 0
    const double full = (pMax - c[z]) * inverseA;  // a x + c = p_max
    const int node = static_cast<int>(z);
    // Class just above x = 0; events in (0, p_max), ascending.
    if (full <= 0.0) {
      saturated += m[z] * pMax;
    } else if (on <= 0.0) {
      s += m[z];
      cSum += m[z] * c[z];
      if (full < pMax) fullEvents.emplace_back(full, 2 * node + 1);
    } else if (on < pMax) {
      onEvents.emplace_back(on, 2 * node);
      if (full < pMax) fullEvents.emplace_back(full, 2 * node + 1);
    }
  }
  const auto before = [](const std::pair<double, int>& l, const std::pair<double, int>& r) {
    return l.first < r.first;
  };
  events.resize(onEvents.size() + fullEvents.size());
  std::merge(onEvents.begin(), onEvents.end(), fullEvents.begin(), fullEvents.end(), events.begin(), before);
  if (!std::is_sorted(events.begin(), events.end(), before)) std::sort(events.begin(), events.end(), before);
  auto h = [&](double x) { return energyStep * (a * s * x + cSum + saturated) - x; };
  double from = 0.0;
  for (std::size_t k = 0; k <= events.size(); ++k) {
    const double to = k < events.size() ? events[k].first : pMax;
    const double hFrom = h(from);
    const double hTo = h(to);
    // Lowest: the first piece where h reaches ≤ 0.
    if (nearest) {
      if (hFrom == 0.0) offer(from);
      if ((hFrom > 0.0 && hTo < 0.0) || (hFrom < 0.0 && hTo > 0.0)) offer(from + (to - from) * hFrom / (hFrom - hTo));
      if (k == events.size() && hTo == 0.0) offer(to);
    } else if (hTo <= 0.0) {
      if (hFrom == hTo) return std::clamp(from, 0.0, pMax);
      return std::clamp(from + (to - from) * hFrom / (hFrom - hTo), 0.0, pMax);
    }
    if (k == events.size()) break;
    const auto z = static_cast<std::size_t>(events[k].second / 2);
    const bool toSaturation = events[k].second % 2 == 1;
    if (toSaturation) {
      s -= m[z];
      cSum -= m[z] * c[z];
      saturated += m[z] * pMax;
    } else {
      s += m[z];
      cSum += m[z] * c[z];
    }
    from = to;
  }
  if (nearest && bestDistance < std::numeric_limits<double>::infinity()) return std::clamp(best, 0.0, pMax);
  return pMax;  // unreachable for h(0) ≥ 0 ≥ h(p_max), kept for rounding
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
