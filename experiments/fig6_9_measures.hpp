#pragma once
// F6-9: the measures behind the §IV-C verdicts. Cross-section levels (Figs. 7
// and 9a), series statistics, and Fig. 9b's test: does the slot's geometry
// vary, and does the power follow it?

#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/power/mfg_solver.hpp"

#include <optional>
#include <string>
#include <vector>

namespace swarmtrack::experiments::fig6_9 {

// Energy levels of the cross-sections (Figs. 7 and 9a), J; each is taken at
// the nearest grid node (0.05 J, the paper's level, falls between nodes at Z = 50).
inline constexpr double kLevels[] = {0.0, 0.05, 0.2, 0.4, 0.6, 0.8, 1.0};

// Fig. 9b thresholds (docs/model.md §5, "F6-9 on an engine slot").
inline constexpr double kVariesRelativeRange = 0.05;  // geometry "varies": (max - min)/mean of a series >= 5 %
inline constexpr double kAlignedCorrelation = 0.5;    // the fluctuation "lines up": |r| of the increments >= 0.5
inline constexpr double kTrackCorrelation = 0.5;      // the course "tracks" the geometry: |r| of the values >= 0.5 ...
inline constexpr double kFrozenGap = 0.1;  // ... and freezing the geometry moves p by >= 10 % of p_max on average

/// The grid node nearest `energy`.
int nodeOf(double energy, double de, int nodes);

/// Representative link distance: the g of the median link inverted through
/// eq. (1) without fading, d = (g/Ω)^(-1/α) (d_ref where the link is shorter).
double linkDistance(double gain, const ChannelParams& params);

/// Fig. 9a's curves in one series: the policy at the cross-section levels
/// above e = 0 (p = 0 there), averaged over the levels, per sub-slot.
std::vector<double> levelPower(const MfgSolution& s);

struct SeriesVariation {
  double start = 0.0, end = 0.0, min = 0.0, max = 0.0, mean = 0.0;
  double relativeRange = 0.0;  ///< (max - min) / mean
};

SeriesVariation variation(const std::vector<double>& x);
double seriesMean(const std::vector<double>& x);

/// Fig. 9b on one equilibrium, against the same slot with the geometry frozen at t = 0.
struct GeometryTest {
  bool timeVarying = false;
  std::vector<std::string> names;                               ///< d_link, g-bar^U, g-bar^J, kappa
  std::vector<SeriesVariation> variations;                      ///< per series
  std::vector<std::optional<double>> levelCorrelation;          ///< r(p_levels, series)
  std::vector<std::optional<double>> stepCorrelation;           ///< r(Δp_levels, Δseries)
  std::vector<std::optional<double>> meanPowerStepCorrelation;  ///< r(Δp-bar, Δseries)
  double variationLevels = 0.0;                                 ///< total variation of p_levels over the slot, W
  double variationLevelsFrozen = 0.0;                           ///< the same on the frozen geometry, W
  double variationMean = 0.0;                                   ///< total variation of p-bar, W
  double variationMeanFrozen = 0.0;
  double maxLevelGap = 0.0;   ///< max_t |p_levels - p_levels frozen|, W
  double meanLevelGap = 0.0;  ///< mean_t of the same, W
  double pMax = 0.0;
  bool varies = false;
  bool aligned = false;   ///< the fluctuation (increments) lines up with the geometry's
  bool tracks = false;    ///< the slow course follows the geometry, and the geometry changes it
  double bestStep = 0.0;  ///< the r of the increments with the largest magnitude (d_link, g-bar^U, g-bar^J)
  std::string bestStepName;
  double bestLevel = 0.0;  ///< the r of the values with the largest magnitude
  std::string bestLevelName;
};

GeometryTest testGeometry(const MfgProblem& p, const MfgSolution& s, const MfgSolution& frozen,
                          const ChannelParams& params, bool timeVarying);

}  // namespace swarmtrack::experiments::fig6_9
