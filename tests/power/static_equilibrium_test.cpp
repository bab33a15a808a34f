// staticEquilibrium with `selection: highest` against the walk it replaced:
// the same root, bit for bit, on random rows (zero masses, ties, rows whose
// thresholds are out of order so the scan must sort).
#include "swarmtrack/power/mfg_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace swarmtrack {
namespace {

// The highest-root walk as it was (piece walk of up to 4 pieces, then the
// merged and, when needed, sorted scan), for κ Δe Σ m ≥ 1.
double referenceHighest(const std::vector<double>& m, const std::vector<double>& c, double a, double pMax,
                        double energyStep) {
  const std::size_t n = m.size();
  const double inverseA = 1.0 / a;
  double edge = pMax;
  for (int piece = 0; piece < 4; ++piece) {
    double s = 0.0;
    double cSum = 0.0;
    double saturated = 0.0;
    double next = 0.0;
    for (std::size_t z = 1; z < n; ++z) {
      if (m[z] == 0.0) continue;
      const double on = -c[z] * inverseA;
      const double full = (pMax - c[z]) * inverseA;
      if (full < edge) {
        saturated += m[z] * pMax;
        next = std::max(next, full);
      } else if (on < edge) {
        s += m[z];
        cSum += m[z] * c[z];
        next = std::max(next, on);
      }
    }
    const double hEdge = energyStep * (a * s * edge + cSum + saturated) - edge;
    const double hNext = energyStep * (a * s * next + cSum + saturated) - next;
    if (hNext >= 0.0) {
      if (hEdge == hNext) return std::clamp(edge, 0.0, pMax);
      return std::clamp(edge + (next - edge) * hEdge / (hEdge - hNext), 0.0, pMax);
    }
    if (next <= 0.0) break;
    edge = next;
  }
  std::vector<std::pair<double, int>> onEvents;
  std::vector<std::pair<double, int>> fullEvents;
  double s = 0.0;
  double cSum = 0.0;
  double saturated = 0.0;
  for (std::size_t z = 1; z < n; ++z) {
    if (m[z] == 0.0) continue;
    const double on = -c[z] * inverseA;
    const double full = (pMax - c[z]) * inverseA;
    const int node = static_cast<int>(z);
    if (full < pMax) {
      saturated += m[z] * pMax;
      if (full > 0.0) fullEvents.emplace_back(full, 2 * node + 1);
      if (on > 0.0) onEvents.emplace_back(on, 2 * node);
    } else if (on < pMax) {
      s += m[z];
      cSum += m[z] * c[z];
      if (on > 0.0) onEvents.emplace_back(on, 2 * node);
    }
  }
  const auto before = [](const std::pair<double, int>& l, const std::pair<double, int>& r) {
    return l.first > r.first;
  };
  std::vector<std::pair<double, int>> events(onEvents.size() + fullEvents.size());
  std::merge(onEvents.begin(), onEvents.end(), fullEvents.begin(), fullEvents.end(), events.begin(), before);
  if (!std::is_sorted(events.begin(), events.end(), before)) std::sort(events.begin(), events.end(), before);
  auto h = [&](double x) { return energyStep * (a * s * x + cSum + saturated) - x; };
  double from = pMax;
  for (std::size_t k = 0; k <= events.size(); ++k) {
    const double to = k < events.size() ? events[k].first : 0.0;
    const double hFrom = h(from);
    const double hTo = h(to);
    if (hTo >= 0.0) {
      if (hFrom == hTo) return std::clamp(from, 0.0, pMax);
      return std::clamp(from + (to - from) * hFrom / (hFrom - hTo), 0.0, pMax);
    }
    if (k == events.size()) break;
    const auto z = static_cast<std::size_t>(events[k].second / 2);
    if (events[k].second % 2 == 1) {
      saturated -= m[z] * pMax;
      s += m[z];
      cSum += m[z] * c[z];
    } else {
      s -= m[z];
      cSum -= m[z] * c[z];
    }
    from = to;
  }
  return 0.0;
}

TEST(StaticEquilibrium, HighestMatchesTheReferenceWalkBitForBit) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr std::size_t kNodes = 51;
  constexpr double kPMax = 0.1;
  constexpr double kStep = 0.02;
  EquilibriumWorkspace workspace;
  int compared = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int kind = trial % 5;
    std::vector<double> m(kNodes);
    double mass = 0.0;
    for (double& v : m) {
      v = (kind == 1 && unit(rng) < 0.3) ? 0.0 : unit(rng);
      mass += v;
    }
    for (double& v : m) v /= mass * kStep;
    const double a = 1.0 + 40.0 * unit(rng);
    const double offset = kPMax * (unit(rng) - 0.5) * 2.0 * a * kPMax;
    std::vector<double> c(kNodes);
    for (std::size_t z = 0; z < kNodes; ++z) {
      // Rising with energy, around the kinks' range; kinds 2-4 break the order or tie values.
      double v = -a * kPMax + 2.0 * a * kPMax * static_cast<double>(z) / kNodes + offset;
      if (kind == 2) v += a * kPMax * (unit(rng) - 0.5);
      if (kind == 3) v = std::round(v / (0.25 * kPMax)) * 0.25 * kPMax;
      if (kind == 4) v = -a * kPMax + 2.0 * a * kPMax * unit(rng);
      c[z] = v;
    }
    double nodeMass = 0.0;
    for (std::size_t z = 1; z < kNodes; ++z) nodeMass += m[z];
    if (kStep * a * nodeMass < 1.0) continue;  // Newton path: not the one rewritten
    const double got =
        staticEquilibrium(m, c, a, kPMax, kStep, MfgSolverSettings::Selection::kHighest, 0.5 * kPMax, workspace);
    const double want = referenceHighest(m, c, a, kPMax, kStep);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want))
        << "trial " << trial << ": " << got << " vs " << want;
    ++compared;
  }
  EXPECT_GT(compared, 15000);
}

}  // namespace
}  // namespace swarmtrack
