#include "fig6_9_measures.hpp"

#include <algorithm>
#include <cmath>

namespace swarmtrack::experiments::fig6_9 {

int nodeOf(double energy, double de, int nodes) {
  return std::clamp(static_cast<int>(std::lround(energy / de)), 0, nodes - 1);
}

double linkDistance(double gain, const ChannelParams& params) {
  return std::pow(gain / params.nakagamiOmega, -1.0 / params.alpha);
}

std::vector<double> levelPower(const MfgSolution& s) {
  std::vector<double> out(static_cast<std::size_t>(s.subslots), 0.0);
  int levels = 0;
  for (double level : kLevels) {
    const int z = nodeOf(level, s.energyStep, s.nodes);
    if (z == 0) continue;
    ++levels;
    for (int t = 0; t < s.subslots; ++t) out[static_cast<std::size_t>(t)] += s.p(t, z);
  }
  for (double& v : out) v /= std::max(levels, 1);
  return out;
}

SeriesVariation variation(const std::vector<double>& x) {
  SeriesVariation v;
  if (x.empty()) return v;
  v.start = x.front();
  v.end = x.back();
  v.min = *std::min_element(x.begin(), x.end());
  v.max = *std::max_element(x.begin(), x.end());
  double sum = 0.0;
  for (double e : x) sum += e;
  v.mean = sum / static_cast<double>(x.size());
  v.relativeRange = v.mean != 0.0 ? (v.max - v.min) / std::abs(v.mean) : 0.0;
  return v;
}

double seriesMean(const std::vector<double>& x) {
  double sum = 0.0;
  for (double v : x) sum += v;
  return x.empty() ? 0.0 : sum / static_cast<double>(x.size());
}

namespace {

// Pearson correlation; nullopt when either series is constant (to rounding).
std::optional<double> correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n < 3) return std::nullopt;
  double ma = 0.0;
  double mb = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    ma += a[k];
    mb += b[k];
  }
  ma /= static_cast<double>(n);
  mb /= static_cast<double>(n);
  double sab = 0.0;
  double saa = 0.0;
  double sbb = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    sab += (a[k] - ma) * (b[k] - mb);
    saa += (a[k] - ma) * (a[k] - ma);
    sbb += (b[k] - mb) * (b[k] - mb);
  }
  const double scaleA = std::max(std::abs(ma), 1e-300);
  const double scaleB = std::max(std::abs(mb), 1e-300);
  if (std::sqrt(saa / static_cast<double>(n)) <= 1e-12 * scaleA ||
      std::sqrt(sbb / static_cast<double>(n)) <= 1e-12 * scaleB || saa <= 0.0 || sbb <= 0.0) {
    return std::nullopt;
  }
  return sab / std::sqrt(saa * sbb);
}

std::vector<double> increments(const std::vector<double>& x) {
  std::vector<double> out;
  for (std::size_t k = 1; k < x.size(); ++k) out.push_back(x[k] - x[k - 1]);
  return out;
}

double totalVariation(const std::vector<double>& x) {
  double tv = 0.0;
  for (std::size_t k = 1; k < x.size(); ++k) tv += std::abs(x[k] - x[k - 1]);
  return tv;
}

// Over the three geometric series of Fig. 9b (kappa, their combination, is reported only).
void pickStrongest(GeometryTest& g) {
  for (std::size_t k = 0; k < 3; ++k) g.varies = g.varies || g.variations[k].relativeRange >= kVariesRelativeRange;
  for (std::size_t k = 0; k < 3; ++k) {
    if (g.stepCorrelation[k] && std::abs(*g.stepCorrelation[k]) > std::abs(g.bestStep)) {
      g.bestStep = *g.stepCorrelation[k];
      g.bestStepName = g.names[k];
    }
    if (g.levelCorrelation[k] && std::abs(*g.levelCorrelation[k]) > std::abs(g.bestLevel)) {
      g.bestLevel = *g.levelCorrelation[k];
      g.bestLevelName = g.names[k];
    }
  }
  g.aligned = std::abs(g.bestStep) >= kAlignedCorrelation;
  g.tracks = std::abs(g.bestLevel) >= kTrackCorrelation && g.meanLevelGap >= kFrozenGap * g.pMax;
}

}  // namespace

GeometryTest testGeometry(const MfgProblem& p, const MfgSolution& s, const MfgSolution& frozen,
                          const ChannelParams& params, bool timeVarying) {
  GeometryTest g;
  g.timeVarying = timeVarying;
  std::vector<double> dLink;
  for (double gain : p.linkGain) dLink.push_back(linkDistance(gain, params));
  const std::vector<std::vector<double>> series = {dLink, p.meanGainUav, p.meanGainJammer, s.kappa};
  g.names = {"d_link", "g-bar^U", "g-bar^J", "kappa"};
  const std::vector<double> levels = levelPower(s);
  const std::vector<double> levelsFrozen = levelPower(frozen);
  const std::vector<double> dLevels = increments(levels);
  const std::vector<double> dMean = increments(s.meanPower);
  for (std::size_t k = 0; k < series.size(); ++k) {
    g.variations.push_back(variation(series[k]));
    g.levelCorrelation.push_back(correlation(levels, series[k]));
    g.stepCorrelation.push_back(correlation(dLevels, increments(series[k])));
    g.meanPowerStepCorrelation.push_back(correlation(dMean, increments(series[k])));
  }
  g.variationLevels = totalVariation(levels);
  g.variationLevelsFrozen = totalVariation(levelsFrozen);
  g.variationMean = totalVariation(s.meanPower);
  g.variationMeanFrozen = totalVariation(frozen.meanPower);
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const double gap = std::abs(levels[k] - levelsFrozen[k]);
    g.maxLevelGap = std::max(g.maxLevelGap, gap);
    g.meanLevelGap += gap / static_cast<double>(levels.size());
  }
  g.pMax = p.pMax;
  pickStrongest(g);
  return g;
}

}  // namespace swarmtrack::experiments::fig6_9
