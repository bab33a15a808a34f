#include "swarmtrack/channel/tree_channel.hpp"

#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/core/check.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace swarmtrack {

struct TreeChannel::Receiver {
  double x = 0.0, y = 0.0, z = 0.0;
  int position = 0;      // the receiver's own position in its channel's tree
  double nearSum = 0.0;  // near field, every source but the receiver, with its fading, W
  double farMean = 0.0;  // Sum p g over the far nodes (no fading, no Omega)
  double farSum = 0.0;   // the far field with its fading, W
  double jamming = 0.0;  // I^J, W
};

namespace {

// Sum of the far nodes' terms (monopole and quadrupole) and Sum w^2 g^2,
// the second moment's geometric factor; the first clamped at 0.
void farMoments(const FarNodeBuffer& far, double rx, double ry, double rz, double alpha, double dRef, double& s1,
                double& s2) {
  sumFarTerms(far.columns(), rx, ry, rz, alpha, dRef, s1, s2);
  s1 = std::max(s1, 0.0);
}

// The largest nodes of at most groupSize sources (or leaves), in tree order.
void receiverGroups(const SourceTree& tree, int groupSize, std::vector<int>& groups) {
  groups.clear();
  if (tree.size() == 0) return;
  std::vector<int> stack(1, 0);
  while (!stack.empty()) {
    const int node = stack.back();
    stack.pop_back();
    const SourceRange r = tree.range(node);
    if (tree.isLeaf(node) || r.end - r.begin <= groupSize) {
      groups.push_back(node);
      continue;
    }
    for (int k = tree.childCount(node); k-- > 0;) stack.push_back(tree.firstChild(node) + k);
  }
}

// Sum over the gathered near sources of w h g at (rx, ry, rz) without entry
// `skip` (-1: none), whose weight counts as zero; h from `draws` (null: h = 1).
double sumNear(NearSourceBuffer& near, const double* draws, long skip, double rx, double ry, double rz,
               const ChannelParams& p) {
  double* w = near.w();
  const double kept = skip >= 0 ? w[skip] : 0.0;
  if (skip >= 0) w[skip] = 0.0;
  const double total =
      sumReceivedPower(near.x(), near.y(), near.z(), w, draws, near.size(), rx, ry, rz, p.alpha, p.dRef);
  if (skip >= 0) w[skip] = kept;
  return total;
}

// The faded far field: its mean Omega s1, or one Gamma with mean Omega s1 and
// variance Omega^2 s2 / m (the sum of independent Gamma(m, Omega/m) h_k w_k).
double fadedFar(double s1, double s2, bool fading, const ChannelParams& p, Rng& rng) {
  const double mean = p.nakagamiOmega * s1;
  if (!fading || !p.momentMatched || !(s1 > 0.0) || !(s2 > 0.0)) return mean;
  const double second = p.nakagamiOmega * p.nakagamiOmega * s2;
  return GammaSampler(p.nakagamiM * mean * mean / second, second / (p.nakagamiM * mean))(rng);
}

// The leaf's far list starts with its group's (gathered once per group): only the rest is gathered.
void gatherLeafFar(const SourceTree& tree, const GroupInteractions& group, const Interactions& leaf,
                   FarNodeBuffer& far) {
  const std::size_t shared = group.far.size();
  far.gather(tree, std::span<const int>(leaf.far).subspan(shared), shared);
}

// Where tree position `position` sits in the ranges' draw layout, or -1.
long offsetIn(const std::vector<SourceRange>& ranges, int position) {
  long offset = 0;
  for (const SourceRange& r : ranges) {
    if (position >= r.begin && position < r.end) return offset + (position - r.begin);
    offset += r.end - r.begin;
  }
  return -1;
}

}  // namespace

TreeChannel::TreeChannel(const ChannelParams& params)
    : params_(params),
      tree_{params.nearCells, params.theta, params.leafSize},
      jammerTree_{params.nearCells, params.theta, params.leafSize},
      fadingSampler_(params.nakagamiM, params.nakagamiOmega / params.nakagamiM) {}

void TreeChannel::gather(const Points& uavs, std::span<const double> power, std::span<const int> channel) {
  const auto n = static_cast<std::size_t>(uavs.rows());
  const int count = n == 0 ? 0 : *std::max_element(channel.begin(), channel.end()) + 1;
  channels_.resize(static_cast<std::size_t>(count));
  // Each channel's members in index order: sizes first, then one pass filling them.
  memberCount_.assign(static_cast<std::size_t>(count), 0);
  for (std::size_t i = 0; i < n; ++i) ++memberCount_[static_cast<std::size_t>(channel[i])];
  for (std::size_t k = 0; k < channels_.size(); ++k) {
    auto& c = channels_[k];
    const auto size = static_cast<std::size_t>(memberCount_[k]);
    c.members.resize(size), c.x.resize(size), c.y.resize(size), c.z.resize(size), c.power.resize(size);
    memberCount_[k] = 0;
  }
  slotInChannel_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto label = static_cast<std::size_t>(channel[i]);
    auto& c = channels_[label];
    const auto slot = static_cast<std::size_t>(memberCount_[label]++);
    slotInChannel_[i] = static_cast<int>(slot);
    const auto row = static_cast<Eigen::Index>(i);
    c.members[slot] = static_cast<Index>(i);
    c.x[slot] = uavs(row, 0), c.y[slot] = uavs(row, 1), c.z[slot] = uavs(row, 2);
    c.power[slot] = power[i];
  }
  for (auto& c : channels_) {
    c.tree.build(c.x.data(), c.y.data(), c.z.data(), c.power.data(), c.x.size(), tree_.leafSize);
    receiverGroups(c.tree, tree_.groupSize, c.groups);
  }
}

void TreeChannel::buildJammers(const Points& jammers, double jammerPower) {
  const auto m = static_cast<std::size_t>(jammers.rows());
  jammerWeight_.assign(m, jammerPower);
  jammers_.build(jammers.col(0).data(), jammers.col(1).data(), jammers.col(2).data(), jammerWeight_.data(), m,
                 jammerTree_.leafSize);
}

void TreeChannel::evaluate(const Points& uavs, const Points& jammers, std::span<const double> power, double jammerPower,
                           std::span<const int> channel, const LinksByReceiver& grouped, bool fading,
                           std::uint64_t stepSeed, LinkState& links) {
  const auto n = static_cast<std::size_t>(uavs.rows());
  SWARMTRACK_CHECK(power.size() == n && channel.size() == n && links.receiver.size() == n,
                   "TreeChannel: one power, channel label and receiver per UAV needed");
  scratch_.resize(static_cast<std::size_t>(std::max(1, omp_get_max_threads())));
  gather(uavs, power, channel);
  buildJammers(jammers, jammerPower);
  links.interferenceNear.assign(n, 0.0);
  links.interferenceFar.assign(n, 0.0);
  links.tree = true;
  for (std::size_t i = 0; i < n; ++i) {
    links.power[i] = power[i];
    if (links.receiver[i] != kNoIndex) continue;
    links.distance[i] = links.meanGain[i] = links.gain[i] = 0.0;
    links.signal[i] = links.interferenceUav[i] = links.jamming[i] = links.sinr[i] = 0.0;
  }
  for (const ChannelSources& c : channels_) {
    const auto groups = static_cast<long>(c.groups.size());
#pragma omp parallel for schedule(dynamic, 2)
    for (long k = 0; k < groups; ++k) {
      Scratch& s = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
      evaluateGroup(c, c.groups[static_cast<std::size_t>(k)], grouped, uavs, fading, stepSeed, s, links);
    }
  }
}

// One traversal of each source tree for the group, then its leaves in tree order.
void TreeChannel::evaluateGroup(const ChannelSources& c, int group, const LinksByReceiver& grouped, const Points& uavs,
                                bool fading, std::uint64_t stepSeed, Scratch& s, LinkState& links) const {
  const SourceRange range = c.tree.range(group);
  bool any = false;
  double leafSide = 0.0;
  for (int p = range.begin; p < range.end; ++p) {
    const auto j = static_cast<std::size_t>(c.members[static_cast<std::size_t>(c.tree.sourceAt(p))]);
    any = any || grouped.start[j] != grouped.start[j + 1];
    leafSide = std::max(leafSide, c.tree.cube(c.tree.leafAt(p)).side);
  }
  if (!any) return;
  const Cube box = c.tree.cube(group);
  groupInteractions(box, leafSide, c.tree, tree_, s.uavGroup);
  s.uavFar.gather(c.tree, s.uavGroup.far, 0);
  if (jammers_.size() > kExactJammers) {
    groupInteractions(box, leafSide, jammers_, jammerTree_, s.jamGroup);
    s.jamFar.gather(jammers_, s.jamGroup.far, 0);
  } else {  // jammers summed one by one: the same lists for every leaf, no far nodes
    s.jam.clear();
    if (jammers_.size() > 0) s.jam.near.push_back({0, static_cast<int>(jammers_.size())});
    s.jamNear.gather(jammers_, s.jam.near);
    s.jamFar.gather(jammers_, {}, 0);
  }
  for (int p = range.begin; p < range.end;) {
    const int leaf = c.tree.leafAt(p);
    evaluateLeaf(c, leaf, grouped, uavs, fading, stepSeed, s, links);
    p = c.tree.range(leaf).end;
  }
}

void TreeChannel::prepareLeaf(const ChannelSources& c, int leaf, Scratch& s) const {
  const Cube box = c.tree.cube(leaf);
  interactions(box, c.tree, tree_, s.uavGroup, s.uav);
  gatherLeafFar(c.tree, s.uavGroup, s.uav, s.uavFar);
  s.uavNear.gather(c.tree, s.uav.near);
  if (jammers_.size() <= kExactJammers) return;  // the group's lists (evaluateGroup)
  interactions(box, jammers_, jammerTree_, s.jamGroup, s.jam);
  gatherLeafFar(jammers_, s.jamGroup, s.jam, s.jamFar);
  s.jamNear.gather(jammers_, s.jam.near);
}

void TreeChannel::evaluateLeaf(const ChannelSources& c, int leaf, const LinksByReceiver& grouped, const Points& uavs,
                               bool fading, std::uint64_t stepSeed, Scratch& s, LinkState& links) const {
  bool any = false;
  const SourceRange range = c.tree.range(leaf);
  for (int p = range.begin; p < range.end && !any; ++p) {
    const auto j = static_cast<std::size_t>(c.members[static_cast<std::size_t>(c.tree.sourceAt(p))]);
    any = grouped.start[j] != grouped.start[j + 1];
  }
  if (!any) return;
  prepareLeaf(c, leaf, s);
  const Rng base(stepSeed);
  for (int p = range.begin; p < range.end; ++p) {
    const Index j = c.members[static_cast<std::size_t>(c.tree.sourceAt(p))];
    const auto tj = static_cast<std::size_t>(j);
    if (grouped.start[tj] == grouped.start[tj + 1]) continue;
    Rng rng = base.derive(tj);  // the receiver's own stream
    Receiver r;
    r.x = uavs(j, 0), r.y = uavs(j, 1), r.z = uavs(j, 2), r.position = p;
    if (fading) {  // the near UAVs' draws, then the near jammers', in one fill
      s.draws.resize(s.uavNear.size() + s.jamNear.size());
      fadingSampler_.fillBulkPaired(rng, s.draws);
    }
    sumReceiver(p, fading, rng, s, r);
    sumJamming(r.x, r.y, r.z, fading, rng, s, r);
    for (int k = grouped.start[tj]; k < grouped.start[tj + 1]; ++k) {
      completeLink(c, grouped.byReceiver[static_cast<std::size_t>(k)], uavs, j, fading, rng, s, r, links);
    }
  }
}

void TreeChannel::sumReceiver(int position, bool fading, Rng& rng, Scratch& s, Receiver& r) const {
  const double* draws = fading ? s.draws.data() : nullptr;
  r.nearSum = sumNear(s.uavNear, draws, offsetIn(s.uav.near, position), r.x, r.y, r.z, params_);
  if (!fading) r.nearSum *= params_.nakagamiOmega;
  double s2 = 0.0;
  farMoments(s.uavFar, r.x, r.y, r.z, params_.alpha, params_.dRef, r.farMean, s2);
  r.farSum = fadedFar(r.farMean, s2, fading, params_, rng);
}

void TreeChannel::sumJamming(double rx, double ry, double rz, bool fading, Rng& rng, Scratch& s, Receiver& r) const {
  const double* draws = fading ? s.draws.data() + s.uavNear.size() : nullptr;
  double jam = sumNear(s.jamNear, draws, -1, rx, ry, rz, params_);
  if (!fading) jam *= params_.nakagamiOmega;
  double s1 = 0.0;
  double s2 = 0.0;
  farMoments(s.jamFar, rx, ry, rz, params_.alpha, params_.dRef, s1, s2);
  r.jamming = jam + fadedFar(s1, s2, fading, params_, rng);
}

// Link i -> j: its own gain, and I^U without its own term. A transmitter in
// the near field reuses its draw there; one inside a far node (an isolated
// pair) gets a draw of its own and its share of that node's term is removed.
void TreeChannel::completeLink(const ChannelSources& c, Index i, const Points& uavs, Index j, bool fading, Rng& rng,
                               const Scratch& s, const Receiver& r, LinkState& links) const {
  const auto ti = static_cast<std::size_t>(i);
  const int position = c.tree.positionOf(slotInChannel_[ti]);
  const double d2 = (uavs.row(i) - uavs.row(j)).squaredNorm();
  const double g = pathGainFromSquared(d2, params_.alpha, params_.dRef);
  const long offset = offsetIn(s.uav.near, position);
  double row = params_.nakagamiOmega;  // h with Omega: the exact path's row value
  double nearPart = r.nearSum;
  double farPart = r.farSum;
  if (offset >= 0) {
    if (fading) row = s.draws[static_cast<std::size_t>(offset)];
    nearPart = std::max(0.0, nearPart - c.power[static_cast<std::size_t>(slotInChannel_[ti])] * g * row);
  } else {
    if (fading) row = fadingSampler_(rng);
    for (int node : s.uav.far) {
      const SourceRange nr = c.tree.range(node);
      if (position < nr.begin || position >= nr.end || !(r.farMean > 0.0)) continue;
      const double dx = c.tree.centroidX(node) - r.x, dy = c.tree.centroidY(node) - r.y,
                   dz = c.tree.centroidZ(node) - r.z;
      const double share = c.power[static_cast<std::size_t>(slotInChannel_[ti])] *
                           pathGainFromSquared(dx * dx + dy * dy + dz * dz, params_.alpha, params_.dRef);
      farPart = std::max(0.0, farPart - share * r.farSum / r.farMean);
    }
  }
  links.distance[ti] = std::sqrt(d2);
  links.meanGain[ti] = params_.nakagamiOmega * g;
  links.gain[ti] = g * row;
  links.signal[ti] = links.power[ti] * links.gain[ti];
  links.interferenceNear[ti] = nearPart;
  links.interferenceFar[ti] = farPart;
  links.interferenceUav[ti] = nearPart + farPart;
  links.jamming[ti] = r.jamming;
  links.sinr[ti] = links.signal[ti] / (links.interferenceUav[ti] + links.jamming[ti] + params_.noise);
}

}  // namespace swarmtrack
