#pragma once
// eq. (1)'s interference sums through the interference tree
// (channel.interference: tree; docs/model.md, "Interference tree").
//
// Per receiver j: near field source by source with its own Nakagami draw per
// link; far field one term per accepted cell, faded by its mean or by one
// Gamma whose first two moments are the faded far sum's (moment_matched:
// shape m (Sum w)^2 / Sum w^2, scale Sum w^2 / (m Sum w), w = Omega p g).
// Jammers are summed exactly (each with its draw) up to kExactJammers of them;
// beyond, through a tree of their own with the same criterion.
// Fading comes from a stream per receiver, derived from one value of the
// step's fading stream and the receiver's index, and every sum has a fixed
// order: the numbers do not depend on the thread count.

#include "swarmtrack/channel/gain.hpp"
#include "swarmtrack/channel/interference_tree.hpp"
#include "swarmtrack/core/distributions.hpp"
#include "swarmtrack/core/rng.hpp"

#include <span>
#include <vector>

namespace swarmtrack {

struct LinkState;

/// Links grouped by receiver: those ending at j are byReceiver[start[j], start[j + 1]).
struct LinksByReceiver {
  std::span<const int> start;
  std::span<const Index> byReceiver;
};

class TreeChannel {
 public:
  /// Jammers summed one by one up to this many.
  static constexpr std::size_t kExactJammers = 64;

  explicit TreeChannel(const ChannelParams& params);

  /// Fills links (distance, gains, I^U split into near and far, I^J, SINR)
  /// for every link of `grouped`, UAVs on the channels `channel`, powers
  /// `power` (W), jammers at `jammerPower` W each. With `fading`, draws come
  /// from streams derived from `stepSeed`; without, h = Omega everywhere.
  void evaluate(const Points& uavs, const Points& jammers, std::span<const double> power, double jammerPower,
                std::span<const int> channel, const LinksByReceiver& grouped, bool fading, std::uint64_t stepSeed,
                LinkState& links);

  /// The UAV tree of channel c from the last evaluate (tests, diagnostics).
  [[nodiscard]] const SourceTree& uavTree(int c) const { return channels_[static_cast<std::size_t>(c)].tree; }
  /// The jammers' tree from the last evaluate (weights: the jammer power).
  [[nodiscard]] const SourceTree& jammerTree() const { return jammers_; }

 private:
  struct ChannelSources {
    std::vector<Index> members;
    std::vector<double> x, y, z, power;
    SourceTree tree;
    std::vector<int> groups;  // receiver groups (TreeParams::groupSize), tree order
  };
  struct Scratch {
    GroupInteractions uavGroup, jamGroup;
    Interactions uav, jam;
    FarNodeBuffer uavFar, jamFar;       // the leaf's far lists, gathered
    NearSourceBuffer uavNear, jamNear;  // the leaf's near sources, gathered
    std::vector<double> draws;          // one receiver's near draws: its UAVs', then its jammers'
  };
  struct Receiver;  // one receiver's sums (tree_channel.cpp)

  void gather(const Points& uavs, std::span<const double> power, std::span<const int> channel);
  void buildJammers(const Points& jammers, double jammerPower);
  void evaluateGroup(const ChannelSources& c, int group, const LinksByReceiver& grouped, const Points& uavs,
                     bool fading, std::uint64_t stepSeed, Scratch& s, LinkState& links) const;
  void evaluateLeaf(const ChannelSources& c, int leaf, const LinksByReceiver& grouped, const Points& uavs, bool fading,
                    std::uint64_t stepSeed, Scratch& s, LinkState& links) const;
  void prepareLeaf(const ChannelSources& c, int leaf, Scratch& s) const;

  void sumReceiver(int position, bool fading, Rng& rng, Scratch& s, Receiver& r) const;
  void sumJamming(double rx, double ry, double rz, bool fading, Rng& rng, Scratch& s, Receiver& r) const;
  void completeLink(const ChannelSources& c, Index i, const Points& uavs, Index j, bool fading, Rng& rng,
                    const Scratch& s, const Receiver& r, LinkState& links) const;

  ChannelParams params_;
  TreeParams tree_;
  // The jammers' tree (same criterion as the UAVs').
  TreeParams jammerTree_;
  GammaSampler fadingSampler_;
  std::vector<ChannelSources> channels_;
  std::vector<int> memberCount_;  // per channel: members, then the fill's cursor
  std::vector<int> slotInChannel_;
  SourceTree jammers_;
  std::vector<double> jammerWeight_;
  std::vector<Scratch> scratch_;  // one per thread
};

}  // namespace swarmtrack
