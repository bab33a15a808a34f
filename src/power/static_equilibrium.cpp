// One sub-slot's static equilibrium (staticEquilibrium in mfg_solver.hpp): a
// root in [0, p_max] of the piecewise-linear
//   h(x) = Δe Σ_{z≥1} m_z clip(a x + c_z, 0, p_max) − x.
// On each piece h(x) = Δe (a S x + C + P) − x, with S, C the mass and Σ m c of
// the unclipped nodes and P the p_max-weighted mass of the saturated ones.
// Kinks move one node between the three classes; an event is (x, 2 z + kind),
// kind 0 where node z switches on (a x + c = 0), 1 where it saturates
// (a x + c = p_max). `highest` scans down from p_max (highestRoot); `lowest`
// and `nearest` scan up from 0, `nearest` through every piece. The sums are
// taken in the same node order as the one-function walk they replace, so
// every root is the same bit for bit (tests/power/test_static_equilibrium.cpp).
#include "swarmtrack/power/mfg_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmtrack {

namespace {

using Event = std::pair<double, int>;

// S, C and P of one piece.
struct Sums {
  double s = 0.0;
  double cSum = 0.0;
  double saturated = 0.0;
};

// The row a scan reads.
struct Curve {
  std::span<const double> m;
  std::span<const double> c;
  double a;
  double inverseA;
  double pMax;
  double energyStep;

  [[nodiscard]] std::size_t size() const { return m.size(); }
  // h at x on the piece with sums `sums`.
  [[nodiscard]] double h(const Sums& sums, double x) const {
    return energyStep * (a * sums.s * x + sums.cSum + sums.saturated) - x;
  }
  // The root on the piece from `from` to `to` (h takes hFrom and hTo there), clipped to [0, p_max].
  [[nodiscard]] double rootBetween(double from, double to, double hFrom, double hTo) const {
    if (hFrom == hTo) return std::clamp(from, 0.0, pMax);
    return std::clamp(from + (to - from) * hFrom / (hFrom - hTo), 0.0, pMax);
  }
};

// ---- κ Δe Σ m < 1: h strictly decreasing, one root ----

// h at x and its slope on the piece to the right of x.
double valueAndSlope(const Curve& curve, double x, double& slope) {
  double active = 0.0;
  double sum = 0.0;
  for (std::size_t z = 1; z < curve.size(); ++z) {
    const double p = curve.a * x + curve.c[z];
    if (p >= curve.pMax) {
      sum += curve.m[z] * curve.pMax;
    } else if (p > 0.0 || (p == 0.0 && curve.a > 0.0)) {
      sum += curve.m[z] * p;
      active += curve.m[z];
    }
  }
  slope = curve.energyStep * curve.a * active - 1.0;
  return curve.energyStep * sum - x;
}

// Newton on the piecewise-linear h, safeguarded by bisection, from the hint;
// exact once in the root's piece.
double uniqueRoot(const Curve& curve, double hint) {
  double lo = 0.0;
  double hi = curve.pMax;
  double x = std::clamp(hint, 0.0, curve.pMax);
  for (int step = 0; step < 100; ++step) {
    double slope = 0.0;
    const double value = valueAndSlope(curve, x, slope);
    if (value == 0.0) return x;
    if (value > 0.0) {
      lo = x;
    } else {
      hi = x;
    }
    double next = x - value / slope;  // slope < 0
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == x || hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * curve.pMax) return next;
    x = next;
  }
  return x;
}

// ---- highest: the scan down from p_max ----
//
// For `selection: highest` once h is known not to be monotone (the engine's
// case), with less work than a generic walk: every node's thresholds are
// computed once (one vectorised loop) and kept for all passes; the scan starts
// from the first piece's sums (its starting classes are the first piece's,
// summed in the same order), builds its event lists only when the walk fails,
// merges the two lists lazily when both are already in order (the merged list
// is sorted exactly then), and sorts the merged list when not.

// Per node, in the workspace: where a x + c reaches 0 (onAt) and p_max (fullAt).
void computeThresholds(const Curve& curve, EquilibriumWorkspace& workspace) {
  const std::size_t n = curve.size();
  if (workspace.onAt.size() < n) workspace.onAt.resize(n);
  if (workspace.fullAt.size() < n) workspace.fullAt.resize(n);
  if (workspace.on.size() < n) workspace.on.resize(n);
  if (workspace.full.size() < n) workspace.full.resize(n);
  double* onAt = workspace.onAt.data();
  double* fullAt = workspace.fullAt.data();
  const double* c = curve.c.data();
  for (std::size_t z = 1; z < n; ++z) {
    onAt[z] = -c[z] * curve.inverseA;                  // a x + c = 0
    fullAt[z] = (curve.pMax - c[z]) * curve.inverseA;  // a x + c = p_max
  }
}

// The classes of the nodes just below `edge`, summed in node order; `kink` the first kink below.
Sums classifyBelow(const Curve& curve, const EquilibriumWorkspace& workspace, double edge, double& kink) {
  const double* m = curve.m.data();
  const double* c = curve.c.data();
  const double* onAt = workspace.onAt.data();
  const double* fullAt = workspace.fullAt.data();
  const double pMax = curve.pMax;
  // Locals, not `kink` and a Sums: the compiler keeps them in registers (a
  // store through `kink` might alias the rows).
  double s = 0.0;
  double cSum = 0.0;
  double saturated = 0.0;
  double below = 0.0;
  for (std::size_t z = 1; z < curve.size(); ++z) {
    if (m[z] == 0.0) continue;
    if (fullAt[z] < edge) {
      saturated += m[z] * pMax;
      below = std::max(below, fullAt[z]);
    } else if (onAt[z] < edge) {
      s += m[z];
      cSum += m[z] * c[z];
      below = std::max(below, onAt[z]);
    }
  }
  kink = below;
  return {s, cSum, saturated};
}

// The first few pieces from p_max down, each summed afresh (`first` and
// `firstKink` are the first piece's); true, with `root`, when the root is in one.
bool highestInFirstPieces(const Curve& curve, const EquilibriumWorkspace& workspace, const Sums& first,
                          double firstKink, double& root) {
  double edge = curve.pMax;
  double next = firstKink;
  for (int piece = 0; piece < 4; ++piece) {
    const Sums sums = piece > 0 ? classifyBelow(curve, workspace, edge, next) : first;
    const double hEdge = curve.h(sums, edge);
    const double hNext = curve.h(sums, next);
    if (hNext >= 0.0) {
      root = curve.rootBetween(edge, next, hEdge, hNext);
      return true;
    }
    if (next <= 0.0) break;
    edge = next;
  }
  return false;
}

// The kinks in (0, p_max) into workspace.on and workspace.full, in node order
// (as the generic scan builds them for highest). True when both lists are descending.
bool collectDescendingEvents(const Curve& curve, EquilibriumWorkspace& workspace, std::size_t& onCount,
                             std::size_t& fullCount) {
  const double* m = curve.m.data();
  const double* onAt = workspace.onAt.data();
  const double* fullAt = workspace.fullAt.data();
  Event* onEvents = workspace.on.data();
  Event* fullEvents = workspace.full.data();
  const double pMax = curve.pMax;
  bool inOrder = true;
  double lastOn = std::numeric_limits<double>::infinity();
  double lastFull = std::numeric_limits<double>::infinity();
  onCount = 0;
  fullCount = 0;
  const auto addOn = [&](double on, int node) {
    inOrder = inOrder && !(on > lastOn);
    lastOn = on;
    onEvents[onCount++] = Event(on, 2 * node);
  };
  for (std::size_t z = 1; z < curve.size(); ++z) {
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
      if (on > 0.0) addOn(on, node);
    } else if (on < pMax && on > 0.0) {
      addOn(on, node);
    }
  }
  return inOrder;
}

// The scan down: the piece from `from` to the next event, then that event.
struct DownwardWalk {
  const Curve& curve;
  Sums sums;
  double from;

  // True, with `root`, when the root is in the piece ending at `to`.
  bool pieceTo(double to, double& root) const {
    const double hFrom = curve.h(sums, from);
    const double hTo = curve.h(sums, to);
    if (hTo >= 0.0) {
      root = curve.rootBetween(from, to, hFrom, hTo);
      return true;
    }
    return false;
  }
  void cross(const Event& event) {
    const auto z = static_cast<std::size_t>(event.second) >> 1U;
    const double mass = curve.m[z];
    if ((event.second & 1) != 0) {  // leaving saturation downwards
      sums.saturated -= mass * curve.pMax;
      sums.s += mass;
      sums.cSum += mass * curve.c[z];
    } else {
      sums.s -= mass;
      sums.cSum -= mass * curve.c[z];
    }
    from = event.first;
  }
};

// Sorted scan over every kink from p_max down, with running sums starting from the first piece's.
double scanDownwards(const Curve& curve, EquilibriumWorkspace& workspace, const Sums& first) {
  std::size_t onCount = 0;
  std::size_t fullCount = 0;
  const bool inOrder = collectDescendingEvents(curve, workspace, onCount, fullCount);
  const Event* onEvents = workspace.on.data();
  const Event* fullEvents = workspace.full.data();
  DownwardWalk walk{curve, first, curve.pMax};
  double root = 0.0;
  if (inOrder) {
    // std::merge's order: the full list's head first only when strictly greater.
    std::size_t i = 0;
    std::size_t j = 0;
    while (i < onCount || j < fullCount) {
      const Event& event =
          j < fullCount && (i == onCount || fullEvents[j].first > onEvents[i].first) ? fullEvents[j++] : onEvents[i++];
      if (walk.pieceTo(event.first, root)) return root;
      walk.cross(event);
    }
  } else {
    const auto before = [](const Event& l, const Event& r) { return l.first > r.first; };
    auto& events = workspace.events;
    events.resize(onCount + fullCount);
    std::merge(onEvents, onEvents + onCount, fullEvents, fullEvents + fullCount, events.begin(), before);
    std::sort(events.begin(), events.end(), before);
    for (const Event& event : events) {
      if (walk.pieceTo(event.first, root)) return root;
      walk.cross(event);
    }
  }
  if (walk.pieceTo(0.0, root)) return root;
  return 0.0;  // unreachable for h(0) ≥ 0 ≥ h(p_max), kept for rounding
}

double highestRoot(const Curve& curve, EquilibriumWorkspace& workspace) {
  computeThresholds(curve, workspace);
  double kink = 0.0;
  const Sums first = classifyBelow(curve, workspace, curve.pMax, kink);
  double root = 0.0;
  if (highestInFirstPieces(curve, workspace, first, kink, root)) return root;
  return scanDownwards(curve, workspace, first);
}

// ---- lowest and nearest: the scan up from 0 ----

// Walks the first few pieces from 0 with one O(n) pass each (class of every
// node just above the edge, and the next kink); the lowest root is almost
// always there. True, with `root`, when it is.
bool lowestInFirstPieces(const Curve& curve, double& root) {
  const std::span<const double> m = curve.m;
  const std::span<const double> c = curve.c;
  const double pMax = curve.pMax;
  double edge = 0.0;
  for (int piece = 0; piece < 4; ++piece) {
    Sums sums;
    double next = pMax;
    for (std::size_t z = 1; z < curve.size(); ++z) {
      if (m[z] == 0.0) continue;
      const double on = -c[z] * curve.inverseA;
      const double full = (pMax - c[z]) * curve.inverseA;
      if (full <= edge) {
        sums.saturated += m[z] * pMax;
      } else if (on <= edge) {
        sums.s += m[z];
        sums.cSum += m[z] * c[z];
        next = std::min(next, full);
      } else {
        next = std::min(next, on);
      }
    }
    const double hEdge = curve.h(sums, edge);
    const double hNext = curve.h(sums, next);
    if (hNext <= 0.0) {
      root = curve.rootBetween(edge, next, hEdge, hNext);
      return true;
    }
    if (next >= pMax) break;
    edge = next;
  }
  return false;
}

// The classes just above x = 0 (returned) and the kinks in (0, p_max),
// ascending, into workspace.events. Nodes are visited so that each event list
// comes out in scan order when c is non-decreasing in z (the usual case: the
// policy rises with energy); otherwise the merged list is sorted.
Sums collectAscendingEvents(const Curve& curve, EquilibriumWorkspace& workspace) {
  const std::span<const double> m = curve.m;
  const std::span<const double> c = curve.c;
  const double pMax = curve.pMax;
  auto& onEvents = workspace.on;
  auto& fullEvents = workspace.full;
  onEvents.clear();
  fullEvents.clear();
  Sums sums;
  const std::size_t n = curve.size();
  for (std::size_t i = 1; i < n; ++i) {
    const std::size_t z = n - i;
    if (m[z] == 0.0) continue;
    const double on = -c[z] * curve.inverseA;            // a x + c = 0
    const double full = (pMax - c[z]) * curve.inverseA;  // a x + c = p_max
    const int node = static_cast<int>(z);
    if (full <= 0.0) {
      sums.saturated += m[z] * pMax;
    } else if (on <= 0.0) {
      sums.s += m[z];
      sums.cSum += m[z] * c[z];
      if (full < pMax) fullEvents.emplace_back(full, 2 * node + 1);
    } else if (on < pMax) {
      onEvents.emplace_back(on, 2 * node);
      if (full < pMax) fullEvents.emplace_back(full, 2 * node + 1);
    }
  }
  const auto before = [](const Event& l, const Event& r) { return l.first < r.first; };
  auto& events = workspace.events;
  events.resize(onEvents.size() + fullEvents.size());
  std::merge(onEvents.begin(), onEvents.end(), fullEvents.begin(), fullEvents.end(), events.begin(), before);
  if (!std::is_sorted(events.begin(), events.end(), before)) std::sort(events.begin(), events.end(), before);
  return sums;
}

// Sorted scan over every kink from 0 up: the first piece where h reaches ≤ 0
// (lowest), or among every root the one nearest to `hint` (nearest).
double scanUpwards(const Curve& curve, bool nearest, double hint, EquilibriumWorkspace& workspace) {
  Sums sums = collectAscendingEvents(curve, workspace);
  const auto& events = workspace.events;
  double best = 0.0;
  double bestDistance = std::numeric_limits<double>::infinity();
  const auto offer = [&](double root) {
    if (std::abs(root - hint) < bestDistance) {
      bestDistance = std::abs(root - hint);
      best = root;
    }
  };
  double from = 0.0;
  for (std::size_t k = 0; k <= events.size(); ++k) {
    const double to = k < events.size() ? events[k].first : curve.pMax;
    const double hFrom = curve.h(sums, from);
    const double hTo = curve.h(sums, to);
    if (nearest) {
      if (hFrom == 0.0) offer(from);
      if ((hFrom > 0.0 && hTo < 0.0) || (hFrom < 0.0 && hTo > 0.0)) offer(from + (to - from) * hFrom / (hFrom - hTo));
      if (k == events.size() && hTo == 0.0) offer(to);
    } else if (hTo <= 0.0) {
      return curve.rootBetween(from, to, hFrom, hTo);
    }
    if (k == events.size()) break;
    const auto z = static_cast<std::size_t>(events[k].second / 2);
    if (events[k].second % 2 == 1) {  // saturates
      sums.s -= curve.m[z];
      sums.cSum -= curve.m[z] * curve.c[z];
      sums.saturated += curve.m[z] * curve.pMax;
    } else {
      sums.s += curve.m[z];
      sums.cSum += curve.m[z] * curve.c[z];
    }
    from = to;
  }
  if (nearest && bestDistance < std::numeric_limits<double>::infinity()) return std::clamp(best, 0.0, curve.pMax);
  return curve.pMax;  // unreachable for h(0) ≥ 0 ≥ h(p_max), kept for rounding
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
  const Curve curve{m, c, a, 1.0 / a, pMax, energyStep};
  double mass = 0.0;
  for (std::size_t z = 1; z < n; ++z) mass += m[z];
  if (energyStep * a * mass < 1.0) return uniqueRoot(curve, hint);
  if (selection == MfgSolverSettings::Selection::kHighest) return highestRoot(curve, workspace);
  const bool nearest = selection == MfgSolverSettings::Selection::kNearest;
  double root = 0.0;
  if (!nearest && lowestInFirstPieces(curve, root)) return root;
  return scanUpwards(curve, nearest, hint, workspace);
}

}  // namespace swarmtrack
