#pragma once
// Mean-field channel gains (SPEC §2, §5; Proposition 1).

#include "swarmtrack/channel/channel.hpp"

#include <span>
#include <vector>

namespace swarmtrack {

/// Representative geometry of one channel at one instant.
struct MeanFieldGains {
  double meanGainUav = 0.0;     ///< g-bar^U: mean over links of the mean interferer gain at the receiver
  double meanGainJammer = 0.0;  ///< g-bar^J: mean over links of the mean jammer gain at the receiver
  double linkGain = 0.0;        ///< representative g: median (or mean) over links of the mean own-link gain
  double kappa = 0.0;           ///< feasibility number gamma_th (N_c - 2) g-bar^U / g (SPEC §5)
  int population = 0;           ///< N_c, UAVs sharing the channel
  int links = 0;                ///< links averaged over
};

/// Exact mean gains (no fading: Omega · path gain) over the links whose
/// transmitter has label `channelId` (all links when channelId < 0; then
/// N_c is the largest channel's population, i.e. N for a shared channel).
/// `receiver` comes from findReceivers.
MeanFieldGains exactMeanGains(const Points& uavs, const Points& jammers, std::span<const Index> receiver,
                              std::span<const int> channel, int channelId, const ChannelParams& params);

/// treeMeanGains averages at most about this many links (evenly spaced in index order).
inline constexpr std::size_t kMeanGainLinks = 4096;

/// Scratch of treeMeanGains, kept between calls.
struct MeanGainScratch {
  explicit MeanGainScratch(const ChannelParams& params) : tree(params) {}
  TreeChannel tree;
  LinkState links;
  std::vector<double> unitPower;
  std::vector<unsigned char> sampled;
  std::vector<int> start;
  std::vector<Index> byReceiver;
  std::vector<double> ownGains;
};

/// exactMeanGains with the receivers' sums from the interference tree (no
/// fading: Omega times the path gains), O(N log N) instead of O(N^2). Beyond
/// kMeanGainLinks links, the means and the median are over every k-th link
/// (k = ceil(links / kMeanGainLinks)): a statistical estimate of the link
/// averages, deterministic.
MeanFieldGains treeMeanGains(const Points& uavs, const Points& jammers, std::span<const Index> receiver,
                             std::span<const int> channel, int channelId, const ChannelParams& params,
                             MeanGainScratch& scratch);

/// treeMeanGains when the channel sums with the tree (params.useTree(N)), else exactMeanGains.
MeanFieldGains meanGains(const Points& uavs, const Points& jammers, std::span<const Index> receiver,
                         std::span<const int> channel, int channelId, const ChannelParams& params,
                         MeanGainScratch& scratch);

/// Result of the Proposition 1 two-probe estimator.
struct MeanGainEstimate {
  double meanGainUav = 0.0;          ///< estimated g-bar^U
  double meanGainJammer = 0.0;       ///< estimated g-bar^J
  double relativeErrorUav = 0.0;     ///< |estimate - exact| / exact
  double relativeErrorJammer = 0.0;  ///< |estimate - exact| / exact (0 when exact is 0)
  int probes = 0;                    ///< probe pairs averaged
};

/// Proposition 1 (eqs. 38-41): at each receiver, two probes with UAV powers
/// p1, p2 (jammers at their fixed power in both) give two received powers;
/// solving the 2x2 system yields (N_c-2) g-bar^U + g_own and M g-bar^J. The
/// known own-link power is subtracted before solving, and `probes` pairs (each
/// probe with fresh fading) are averaged. Averages over links as
/// exactMeanGains does, and reports the error against it.
MeanGainEstimate estimateMeanGains(const Points& uavs, const Points& jammers, std::span<const Index> receiver,
                                   std::span<const int> channel, int channelId, const ChannelParams& params,
                                   double probePower1, double probePower2, int probes, Rng& rng);

}  // namespace swarmtrack
