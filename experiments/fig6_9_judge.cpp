// F6-9, judge: the statements of the paper's §IV-C about Figs. 6-9, each
// measured on an equilibrium. Verdicts: holds, partly, does not hold, not
// testable here.
#include "fig6_9_internal.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace swarmtrack::experiments::fig6_9 {

namespace {

using report::yesNo;

std::string fmt(double v, int precision = 3) { return formatSignificant(v, precision); }

// Probability mass at energies >= `energy` at sub-slot t.
double massAbove(const MfgSolution& s, int t, double energy) {
  double mass = 0.0;
  for (int z = 0; z < s.nodes; ++z) {
    if (z * s.energyStep >= energy - 1e-12) mass += s.m(t, z) * s.energyStep;
  }
  return mass;
}

Check zeroLevelRises(const MfgSolution& s) {
  const double de = s.energyStep;
  const int y = s.subslots;
  double up = 0.0;
  double down = 0.0;
  int falls = 0;
  for (int t = 1; t <= y; ++t) {
    const double change = (s.m(t, 0) - s.m(t - 1, 0)) * de;
    if (change > 0.0) up += change;
    if (change < -1e-12) {
      down -= change;
      ++falls;
    }
  }
  const double start = s.m(0, 0) * de;
  const double end = s.m(y, 0) * de;
  const bool rises = end > start + 1e-6;
  return {"Fig. 6: the probability at the zero energy level increases over time",
          rises && down <= 0.05 * up ? "holds" : (rises ? "partly" : "does not hold"),
          "P(e = 0) goes from " + fmt(start) + " to " + fmt(end) + "; it falls in " + std::to_string(falls) + " of " +
              std::to_string(y) + " steps, by " + fmt(up > 0 ? 100.0 * down / up : 0.0) + " % of its total rise"};
}

Check higherLevelsFall(const MfgSolution& s) {
  const int y = s.subslots;
  const double start = massAbove(s, 0, 0.5);
  const double end = massAbove(s, y, 0.5);
  int increases = 0;
  for (int t = 1; t <= y; ++t) increases += massAbove(s, t, 0.5) > massAbove(s, t - 1, 0.5) + 1e-12 ? 1 : 0;
  return {"Fig. 6: the probability at higher energy levels decreases over time",
          end < start && increases == 0 ? "holds" : (end < start ? "partly" : "does not hold"),
          "P(e >= 0.5 J) goes from " + fmt(start) + " to " + fmt(end) + "; it rises in " + std::to_string(increases) +
              " steps"};
}

Check notAllRunOut(const MfgSolution& s) {
  const double left = massAbove(s, s.subslots, 0.1);
  const double empty = s.m(s.subslots, 0) * s.energyStep;
  return {"Fig. 6: higher (not full) levels do not drop to 0; not all UAVs run out of energy",
          left > 0.01 ? "holds" : "does not hold",
          "at t = T, P(e >= 0.1 J) = " + fmt(left) + ", P(e = 0) = " + fmt(empty)};
}

Check lowLevelRisesThenStays(const MfgSolution& s) {
  const double de = s.energyStep;
  const int y = s.subslots;
  const int z = nodeOf(0.05, de, s.nodes);
  const double start = s.m(0, z);
  double peak = start;
  for (int t = 0; t <= y; ++t) peak = std::max(peak, s.m(t, z));
  const double rise = peak - start;
  const std::string statement =
      "Fig. 7: the probability at 0.05 J rises rapidly at first, then remains almost unchanged";
  std::string evidence = "node " + fmt(z * de) + " J: P starts at " + fmt(start * de) + ", peaks at " + fmt(peak * de);
  if (rise <= 0.05 * start) return {statement, "does not hold", evidence + " (never rises by more than 5 %)"};
  int reach = 0;  // first time within 80 % of the full rise
  while (reach < y && s.m(reach, z) - start < 0.8 * rise) ++reach;
  double lo = s.m(reach, z);
  double hi = lo;
  for (int t = reach; t <= y; ++t) {
    lo = std::min(lo, s.m(t, z));
    hi = std::max(hi, s.m(t, z));
  }
  const double dt = s.stepDuration;
  const bool rapid = reach * dt <= 0.2 * y * dt;
  const bool flat = hi - lo <= 0.25 * peak;
  evidence += "; 80 % of the rise reached after " + fmt(reach * dt) + " s, then P stays in [" + fmt(lo * de) + ", " +
              fmt(hi * de) + "]";
  return {statement, rapid && flat ? "holds" : (rapid || flat ? "partly" : "does not hold"), evidence};
}

Check fullLevelEmpties(const MfgSolution& s) {
  const int y = s.subslots;
  const int top = s.nodes - 1;
  const double dt = s.stepDuration;
  int below = -1;
  for (int t = 0; t <= y; ++t) {
    if (s.m(t, top) < 0.01 * s.m(0, top)) {
      below = t;
      break;
    }
  }
  const bool holds = below >= 0 && below * dt <= 0.1 * y * dt;
  return {
      "Fig. 7: the probability at the full energy level immediately falls to zero", holds ? "holds" : "does not hold",
      below >= 0 ? "P(e = e0) falls below 1 % of its start after " + fmt(below * dt) + " s (T = " + fmt(y * dt) + " s)"
                 : "P(e = e0) never falls below 1 % of its start"};
}

Check higherEnergyHigherPower(const MfgSolution& s) {
  const int y = s.subslots;
  const int top = s.nodes - 1;
  int violations = 0;
  int rising = 0;
  for (int t = 0; t < y; ++t) {
    for (int z = 1; z + 1 < s.nodes; ++z) violations += s.p(t, z + 1) < s.p(t, z) - 1e-12 ? 1 : 0;
    rising += s.p(t, top) > s.p(t, 1) + 1e-9 ? 1 : 0;
  }
  return {"Fig. 8: UAVs with higher energy transmit with higher power",
          violations == 0 && rising > 0 ? "holds" : (violations == 0 ? "partly" : "does not hold"),
          "p(t, e) non-decreasing in e at every t: " + std::string(yesNo(violations == 0)) + " (" +
              std::to_string(violations) + " violations); p(e0) > p(Δe) in " + std::to_string(rising) + " of " +
              std::to_string(y) + " sub-slots"};
}

// How the policy at the cross-section levels moves over the slot.
struct LevelMotion {
  double worstRange = 0.0;  // largest range over time at one level, W
  double lateShare = 0.0;   // share of the variation in the second half of the slot, mean over levels
  int reversals = 0;        // direction changes, over the levels
};

LevelMotion levelMotion(const MfgSolution& s, double pMax) {
  LevelMotion motion;
  const int y = s.subslots;
  int counted = 0;
  for (double level : kLevels) {
    const int z = nodeOf(level, s.energyStep, s.nodes);
    if (z == 0) continue;  // p = 0 at e = 0
    double lo = s.p(0, z);
    double hi = lo;
    double total = 0.0;
    double late = 0.0;
    double previous = 0.0;
    for (int t = 1; t < y; ++t) {
      lo = std::min(lo, s.p(t, z));
      hi = std::max(hi, s.p(t, z));
      const double step = s.p(t, z) - s.p(t - 1, z);
      total += std::abs(step);
      if (2 * t >= y) late += std::abs(step);
      if (std::abs(step) > 1e-6 * pMax) {
        if (previous * step < 0.0) ++motion.reversals;
        previous = step;
      }
    }
    motion.worstRange = std::max(motion.worstRange, hi - lo);
    if (total > 0.0) {
      motion.lateShare += late / total;
      ++counted;
    }
  }
  motion.lateShare = counted > 0 ? motion.lateShare / counted : 0.0;
  return motion;
}

Check powerFluctuates(const MfgSolution& s, double pMax) {
  const LevelMotion m = levelMotion(s, pMax);
  const bool great = m.worstRange > 0.2 * pMax && m.reversals >= 2;
  const bool atEnd = m.lateShare > 0.5;
  return {"Fig. 9a: the optimal power fluctuates greatly with time, especially at the end",
          great && atEnd ? "holds" : (great || atEnd ? "partly" : "does not hold"),
          "largest range over time at one level: " + fmt(m.worstRange) + " W; " + std::to_string(m.reversals) +
              " reversals over the levels; share of the variation in the second half of the slot: " +
              fmt(100.0 * m.lateShare) + " % (mean over levels)"};
}

std::string correlationText(const std::optional<double>& r) { return r ? fmt(*r, 2) : "n/a"; }

std::string correlations(const std::vector<std::optional<double>>& r) {
  std::string text;
  for (std::size_t k = 0; k < 4; ++k) text += (k > 0 ? " / " : "") + correlationText(r[k]);
  return text;
}

std::string variesEvidence(const GeometryTest& g) {
  std::ostringstream vary;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& v = g.variations[k];
    vary << (k > 0 ? "; " : "") << g.names[k] << " " << fmt(v.start) << " -> " << fmt(v.end) << " (range "
         << fmt(100.0 * v.relativeRange, 2) << " % of its mean)";
  }
  vary << "; kappa " << fmt(g.variations[3].start) << " -> " << fmt(g.variations[3].end) << " (threshold: a range of "
       << fmt(100.0 * kVariesRelativeRange) << " %)";
  return vary.str();
}

std::string explainEvidence(const GeometryTest& g) {
  std::ostringstream explain;
  explain << "p = the policy at the Fig. 9a levels (mean over the levels). Fluctuation: r(increments of p, increments "
             "of d_link / g-bar^U / g-bar^J / kappa) = "
          << correlations(g.stepCorrelation) << " (p-bar: " << correlations(g.meanPowerStepCorrelation)
          << "). Course: r(p, the same) = " << correlations(g.levelCorrelation)
          << "; with the geometry frozen at t = 0, p differs by " << fmt(g.meanLevelGap) << " W on average (max "
          << fmt(g.maxLevelGap) << " W) and its total variation is " << fmt(g.variationLevelsFrozen) << " W against "
          << fmt(g.variationLevels) << " W. Fluctuation lines up: " << yesNo(g.aligned)
          << "; course tracks the geometry: " << yesNo(g.tracks)
          << " (thresholds: |r| of increments >= " << fmt(kAlignedCorrelation)
          << "; |r| of values >= " << fmt(kTrackCorrelation) << " and a mean gap >= " << fmt(kFrozenGap * g.pMax)
          << " W)";
  return explain.str();
}

Checks judgeGeometry(const GeometryTest& g) {
  const std::string varyStatement = "Fig. 9b: d(X_i, X_i'), g-bar^U and g-bar^J vary over time";
  const std::string explainStatement = "Fig. 9b: the geometry's variation explains the power's fluctuation (Fig. 9a)";
  if (!g.timeVarying) {
    const std::string why =
        "the geometry is held constant over this slot by construction, so any time variation of p comes from the "
        "horizon (u(T) = 0) and the mean field's evolution, not from the geometry";
    return {{varyStatement, "not testable here", why}, {explainStatement, "not testable here", why}};
  }
  const std::string explainVerdict = !g.varies               ? "does not hold"
                                     : g.aligned && g.tracks ? "holds"
                                     : g.aligned || g.tracks ? "partly"
                                                             : "does not hold";
  return {{varyStatement, g.varies ? "holds" : "does not hold", variesEvidence(g)},
          {explainStatement, explainVerdict, explainEvidence(g)}};
}

// The nine statements, in the order of the paper's §IV-C.
Checks judgeEquilibrium(const MfgSolution& s, double pMax, const GeometryTest& geometry) {
  Checks out = {zeroLevelRises(s),   higherLevelsFall(s),        notAllRunOut(s),         lowLevelRisesThenStays(s),
                fullLevelEmpties(s), higherEnergyHigherPower(s), powerFluctuates(s, pMax)};
  for (auto& check : judgeGeometry(geometry)) out.push_back(std::move(check));
  return out;
}

}  // namespace

std::vector<SlotVerdicts> judge(const Result& result) {
  std::vector<SlotVerdicts> verdicts;
  for (const SlotResult& r : result.slots) {
    verdicts.push_back({judgeEquilibrium(r.solution, r.problem.pMax, r.test),
                        judgeEquilibrium(r.alternative, r.problem.pMax, r.alternativeTest)});
  }
  return verdicts;
}

}  // namespace swarmtrack::experiments::fig6_9
