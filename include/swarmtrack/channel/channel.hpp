#pragma once
// Links, SINR and swarm metrics of one step (SPEC §2, eq. 1).
//
// Each UAV i transmits to its nearest UAV i' on the same channel. The receiver
// hears every other transmitter on that channel (inter-UAV interference I^U)
// and every jammer (jamming I^J; jammers jam all channels).

#include "swarmtrack/channel/gain.hpp"
#include "swarmtrack/channel/tree_channel.hpp"
#include "swarmtrack/core/distributions.hpp"
#include "swarmtrack/core/rng.hpp"
#include "swarmtrack/core/types.hpp"

#include <optional>
#include <span>
#include <vector>

namespace swarmtrack {

/// Per-link quantities of one step; index = transmitter i.
struct LinkState {
  std::vector<Index> receiver;          ///< i' (kNoIndex: no UAV on i's channel)
  std::vector<double> distance;         ///< d(i, i'), m
  std::vector<double> meanGain;         ///< Omega · path gain of i → i' (no fading)
  std::vector<double> gain;             ///< g_{i,i'} with this step's fading
  std::vector<double> power;            ///< p_i, W
  std::vector<double> signal;           ///< p_i g_{i,i'}, W
  std::vector<double> interferenceUav;  ///< I^U at i' excluding i, W
  std::vector<double> jamming;          ///< I^J at i', W
  std::vector<double> sinr;             ///< linear SINR (0 when silent or without receiver)
  // The interference tree's split of I^U (filled only when `tree`).
  std::vector<double> interferenceNear;  ///< I^U summed source by source, W
  std::vector<double> interferenceFar;   ///< I^U from far cells, W
  bool tree = false;                     ///< I^U came from the interference tree

  [[nodiscard]] std::size_t size() const { return receiver.size(); }
  void resize(std::size_t n);
};

/// Swarm metrics of one step (SPEC §2).
struct SwarmMetrics {
  double meanInterference = 0.0;      ///< mean over links of I^U + I^J, W
  double meanInterferenceDbm = 0.0;   ///< the same in dBm
  double meanInterferenceUav = 0.0;   ///< mean I^U, W
  double meanJamming = 0.0;           ///< mean I^J, W
  double meanSinrDb = 0.0;            ///< mean over transmitting links of SINR in dB
  double meanSinrLinear = 0.0;        ///< mean over transmitting links of linear SINR
  double silentFraction = 0.0;        ///< UAVs with p = 0
  double outageFraction = 0.0;        ///< SINR < gamma_th (silent and receiver-less links count)
  int transmitting = 0;               ///< links with p > 0 and a receiver
  bool tree = false;                  ///< I^U from the interference tree (near and far below are set)
  double meanInterferenceNear = 0.0;  ///< tree: mean near-field I^U, W
  double meanInterferenceFar = 0.0;   ///< tree: mean far-field I^U, W
};

/// Channel label of each UAV under the configured plan: all 0 when shared,
/// the sub-swarm label when per_subswarm, the sub-swarm's colour when
/// k_channels (spatial colouring needs `uavs`; without them, round robin).
std::vector<int> channelLabels(const ChannelParams& params, std::span<const int> subswarm, std::size_t uavCount,
                               const Points* uavs = nullptr);

/// k_channels, round robin: group g on channel g mod `channels`.
std::vector<int> roundRobinColours(int groups, int channels);
/// k_channels, spatial: group by group in label order, the channel whose
/// nearest already coloured group centroid is farthest (an unused one first).
std::vector<int> spatialColours(const Points& uavs, std::span<const int> group, int groups, int channels);

/// How many channels the plan uses for M sub-swarms: 1 when shared, M when
/// per_subswarm, min(K, M) when k_channels.
int channelCount(const ChannelParams& params, int subswarms);

/// A uniform grid over a channel's members (slots in cell order, counting
/// sort: slot order kept inside a cell), with at most ~2 cells per member;
/// findReceivers' search structure, its buffers kept between builds.
struct MemberGrid {
  double lo[3] = {0.0, 0.0, 0.0};
  double side = 1.0;
  long cells[3] = {1, 1, 1};
  std::vector<int> start;  ///< CSR: cell k holds slot[start[k], start[k + 1])
  std::vector<int> slot;
  std::vector<double> px, py, pz;  ///< the points in the grid's order (cell by cell)
  std::vector<std::size_t> cellOfSlot;
  std::vector<int> fill;  ///< the counting sort's cursors

  [[nodiscard]] long cellOf(double v, int axis) const {
    const double c = std::floor((v - lo[axis]) / side);
    return std::clamp(static_cast<long>(c > 0.0 ? c : 0.0), 0L, cells[axis] - 1);
  }
  /// The build's per-member loops run on the threads from kThreadedLoopsFrom members.
  void build(const double* x, const double* y, const double* z, std::size_t count);
};

/// The points of the block of cells within Chebyshev distance 1 of a grid
/// cell, in cell order (one thread's scratch of findReceivers; a cache line
/// of its own, since its vectors' ends change at every push).
struct alignas(64) ReceiverBlock {
  std::vector<double> x, y, z, d2;
  std::vector<int> slot;
  std::size_t ownFirst = 0;  ///< where the centre cell's points start
};

/// findReceivers' buffers: kept between calls, no allocation once sizes are stable.
struct ReceiverScratch {
  std::vector<std::vector<Index>> members;  ///< per channel, ascending
  std::vector<double> x, y, z;              ///< one channel's members
  MemberGrid grid;
  std::vector<ReceiverBlock> blocks;  ///< one per OpenMP thread
};

/// The nearest UAV on the same channel for every UAV, the lower index on a tie
/// (an all-pairs scan below 512 members, a uniform grid searched in shells above).
void findReceivers(const Points& uavs, std::span<const int> channel, std::vector<Index>& receiver);
/// The same with buffers kept by the caller (the engine's step).
void findReceivers(const Points& uavs, std::span<const int> channel, std::vector<Index>& receiver,
                   ReceiverScratch& scratch);

/// Evaluates every link. Keeps its buffers between calls: no allocation once
/// sizes are stable.
class ChannelModel {
 public:
  explicit ChannelModel(const ChannelParams& params);

  [[nodiscard]] const ChannelParams& params() const { return params_; }

  /// Computes receivers, gains (fading drawn from `rng` when on), I^U, I^J and
  /// SINR for powers `power` (W). `channel` is the label per UAV (see
  /// channelLabels). Fading is drawn per receiver row in index order, so the
  /// numbers depend only on the stream.
  void evaluate(const Points& uavs, const Points& jammers, std::span<const double> power, std::span<const int> channel,
                Rng& rng, LinkState& links);

  /// Same, with receivers already known (e.g. fixed for a probe sequence).
  void evaluateWithReceivers(const Points& uavs, const Points& jammers, std::span<const double> power,
                             std::span<const int> channel, Rng& rng, LinkState& links);

 private:
  struct ChannelMembers {
    std::vector<Index> members;          // UAV indices on this channel, ascending
    std::vector<double> x, y, z, power;  // their positions and powers (SoA)
  };
  void gather(const Points& uavs, std::span<const double> power, std::span<const int> channel);
  // The stages of evaluateWithReceivers, in order.
  void groupLinksByReceiver(const std::vector<Index>& receiver);
  void drawFading(std::span<const int> channel, std::size_t jammerCount, Rng& rng);
  /// R_j, the jamming at j and the gains of the links ending at j; advances
  /// `nextDraw` past row j's fading.
  void evaluateReceiverRow(const Points& uavs, std::size_t j, const ChannelMembers& c, std::size_t jammerCount,
                           std::size_t& nextDraw, LinkState& links);
  void completeLinks(std::span<const double> power, LinkState& links) const;

  ChannelParams params_;
  std::optional<TreeChannel> tree_;  // channel.interference: tree (or auto above tree_above)
  ReceiverScratch receiverScratch_;
  GammaSampler fadingSampler_;
  std::vector<ChannelMembers> channels_;
  std::vector<int> slotInChannel_;  // position of UAV i in its channel's arrays
  std::vector<double> fadingRow_;   // the step's h: per receiver row, its channel members then the jammers
  std::vector<double> jammerX_, jammerY_, jammerZ_, jammerPower_;
  std::vector<double> receivedTotal_;  // R_j: power from all on j's channel but j
  std::vector<double> receivedJamming_;
  std::vector<int> linksStart_;  // CSR: links ending at j are linksByReceiver_[start[j], start[j+1])
  std::vector<Index> linksByReceiver_;
  std::vector<int> fillCursor_;
};

/// Swarm metrics from a LinkState.
SwarmMetrics summarize(const LinkState& links, double sinrThreshold);

/// Watts to dBm; zero power maps to the floor of 1e-30 W (-270 dBm), so
/// outputs never hold an infinity.
inline double wattsToDbm(double watts) { return 10.0 * std::log10(std::fmax(watts, 1e-30)) + 30.0; }
/// Linear ratio to dB.
inline double toDb(double ratio) { return 10.0 * std::log10(ratio); }

}  // namespace swarmtrack
