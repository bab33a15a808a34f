// `repro study`: each claim's verdict in a cell, from the cell's per-approach
// means and standard deviations (normal 95 % intervals, Welch standard errors).
#include "study.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmtrack::experiments::study {

namespace {

constexpr double kZ = 1.959963984540054;  // two-sided 95 %
constexpr double kSinrTargetDb = 3.0;
// H: dynamic against uniform (the paper's weakest baseline): interference, steps, switches, per cent.
constexpr double kPaperReductions[] = {28.0, 33.0, 48.0};

ClaimCell fromInterval(double effect, double se, bool holds, bool fails) {
  ClaimCell c;
  c.effect = effect;
  c.low = effect - kZ * se;
  c.high = effect + kZ * se;
  c.verdict = holds ? Verdict::kHolds : (fails ? Verdict::kFails : Verdict::kNotSignificant);
  return c;
}

double se(const Metric& m, std::size_t a) { return m.sd[a] / std::sqrt(static_cast<double>(std::max(m.n, 1))); }

// dynamic < coop06 < fpc < uniform: holds when every consecutive gap is
// significantly positive, fails when one is significantly negative. The
// effect is the weakest gap (smallest gap / its standard error).
ClaimCell ordering(const Metric& m) {
  bool holds = true;
  bool fails = false;
  double weakest = std::numeric_limits<double>::infinity();
  double effect = 0.0, effectSe = 0.0;
  for (std::size_t k = 0; k + 1 < m.mean.size(); ++k) {
    const double gap = m.mean[k + 1] - m.mean[k];
    const double s = std::hypot(se(m, k), se(m, k + 1));
    holds = holds && gap - kZ * s > 0.0;
    fails = fails || gap + kZ * s < 0.0;
    const double z = s > 0.0 ? gap / s : (gap > 0.0 ? 1e300 : (gap < 0.0 ? -1e300 : 0.0));
    if (z < weakest) {
      weakest = z;
      effect = gap;
      effectSe = s;
    }
  }
  return fromInterval(effect, effectSe, holds, fails);
}

// dynamic's and coop06's mean SINR at least 3 dB: the effect is the lower
// mean minus 3 dB.
ClaimCell sinr(const Metric& m) {
  const std::size_t low = m.mean[0] <= m.mean[1] ? 0 : 1;
  const bool holds = m.mean[0] - kZ * se(m, 0) >= kSinrTargetDb && m.mean[1] - kZ * se(m, 1) >= kSinrTargetDb;
  const bool fails = m.mean[0] + kZ * se(m, 0) < kSinrTargetDb || m.mean[1] + kZ * se(m, 1) < kSinrTargetDb;
  return fromInterval(m.mean[low] - kSinrTargetDb, se(m, low), holds, fails);
}

// 100 (1 - a/b) for dynamic (a) against uniform (b), with its delta-method standard error.
std::pair<double, double> reduction(const Metric& m) {
  const double a = m.mean[0];
  const double b = m.mean[3];
  if (b == 0.0) return {0.0, 0.0};
  const double ratio = a / b;
  const double relative = std::hypot(a != 0.0 ? se(m, 0) / a : 0.0, se(m, 3) / b);
  return {100.0 * (1.0 - ratio), 100.0 * std::abs(ratio) * relative};
}

// H: holds when every reduction is significantly positive and its interval
// reaches the paper's figure; fails when one interval lies below it. The
// effect is the margin (reduction minus the paper's, in points) of the metric
// that decides: when it fails, the one whose interval lies farthest below the
// paper's figure; otherwise the smallest margin. A metric uniform never shows
// (no switch in any run) has no reduction: it cannot hold, and that metric
// alone does not make it fail.
ClaimCell headline(const CellResult& cell) {
  const Metric* metrics[] = {&cell.interference, &cell.steps, &cell.switches};
  bool holds = true;
  double smallest = std::numeric_limits<double>::infinity(), smallestSe = 0.0;
  double lowestHigh = 0.0, failing = 0.0, failingSe = 0.0;  // the failing metric: margin + kZ s < 0
  for (std::size_t k = 0; k < 3; ++k) {
    if (metrics[k]->mean[3] == 0.0) {  // uniform has none of it (no switch): no reduction to measure
      holds = false;
      continue;
    }
    const auto [r, s] = reduction(*metrics[k]);
    const double margin = r - kPaperReductions[k];
    holds = holds && r - kZ * s > 0.0 && margin + kZ * s >= 0.0;
    if (margin + kZ * s < lowestHigh) {
      lowestHigh = margin + kZ * s;
      failing = margin;
      failingSe = s;
    }
    if (margin < smallest) {
      smallest = margin;
      smallestSe = s;
    }
  }
  const bool fails = lowestHigh < 0.0;
  if (fails) return fromInterval(failing, failingSe, false, true);
  if (!std::isfinite(smallest)) smallest = 0.0;  // nothing measurable
  return fromInterval(smallest, smallestSe, holds, false);
}

}  // namespace

std::vector<std::string> claimNames() {
  return {"steps: dynamic < coop06 < fpc < uniform", "switches: dynamic < coop06 < fpc < uniform",
          "interference: dynamic < coop06 < fpc < uniform", "SINR of dynamic and coop06 >= 3 dB",
          "H: dynamic reduces interference 28 %, steps 33 %, switches 48 % against uniform"};
}

std::vector<std::string> claimEffects() {
  return {"weakest consecutive gap, steps", "weakest consecutive gap, switches per UAV",
          "weakest consecutive gap, interference W", "lower of the two mean SINRs minus 3 dB, dB",
          "reduction minus the paper's, percentage points, of the deciding metric (the one farthest below when it "
          "fails, else the smallest)"};
}

ClaimCell judgeClaim(std::size_t claim, const CellResult& cell) {
  switch (claim) {
    case 0:
      return ordering(cell.steps);
    case 1:
      return ordering(cell.switches);
    case 2:
      return ordering(cell.interference);
    case 3:
      return sinr(cell.sinrDb);
    default:
      return headline(cell);
  }
}

std::vector<std::vector<ClaimCell>> judgeCells(const std::vector<CellResult>& cells) {
  std::vector<std::vector<ClaimCell>> verdicts(claimNames().size());
  for (std::size_t k = 0; k < verdicts.size(); ++k) {
    for (const CellResult& cell : cells) verdicts[k].push_back(judgeClaim(k, cell));
  }
  return verdicts;
}

}  // namespace swarmtrack::experiments::study
