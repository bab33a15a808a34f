#include "swarmtrack/channel/channel.hpp"

#include "swarmtrack/core/bounds.hpp"
#include "swarmtrack/core/check.hpp"
#include "swarmtrack/core/cpu_clones.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <omp.h>

namespace swarmtrack {

ChannelParams ChannelParams::fromConfig(const config::ChannelConfig& channel) {
  ChannelParams params;
  params.alpha = channel.path_loss_exponent;
  params.dRef = channel.d_ref;
  params.fading = channel.fading == config::Fading::kNakagami;
  params.nakagamiM = channel.nakagami_m;
  params.nakagamiOmega = channel.nakagami_omega;
  params.noise = channel.noise_power;
  params.sinrThreshold = channel.sinrThresholdLinear();
  params.pMax = channel.p_max;
  params.jammerPower = channel.jammer_power;
  params.perSubswarm = channel.plan != config::ChannelPlan::kShared;
  params.kChannels = channel.plan == config::ChannelPlan::kKChannels ? channel.channels : 0;
  params.spatialColouring = channel.colouring == config::ChannelColouring::kSpatial;
  params.interference = channel.interference;
  params.treeAbove = channel.tree_above;
  params.nearCells = channel.near_cells;
  params.theta = channel.theta;
  params.leafSize = channel.leaf_size;
  params.momentMatched = channel.far_fading == config::FarFading::kMomentMatched;
  return params;
}

void LinkState::resize(std::size_t n) {
  receiver.assign(n, kNoIndex);
  distance.assign(n, 0.0);
  meanGain.assign(n, 0.0);
  gain.assign(n, 0.0);
  power.assign(n, 0.0);
  signal.assign(n, 0.0);
  interferenceUav.assign(n, 0.0);
  jamming.assign(n, 0.0);
  sinr.assign(n, 0.0);
}

int channelCount(const ChannelParams& params, int subswarms) {
  if (!params.perSubswarm) return 1;
  return params.kChannels > 0 ? std::min(params.kChannels, subswarms) : subswarms;
}

std::vector<int> channelLabels(const ChannelParams& params, std::span<const int> subswarm, std::size_t uavCount,
                               const Points* uavs) {
  if (!params.perSubswarm) return std::vector<int>(uavCount, 0);
  SWARMTRACK_CHECK(subswarm.size() == uavCount, "a channel plan per sub-swarm needs a sub-swarm label for every UAV");
  std::vector<int> labels(subswarm.begin(), subswarm.end());
  if (params.kChannels <= 0) return labels;
  const int groups = labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
  const std::vector<int> colour = params.spatialColouring && uavs != nullptr
                                      ? spatialColours(*uavs, labels, groups, params.kChannels)
                                      : roundRobinColours(groups, params.kChannels);
  for (int& label : labels) label = colour[static_cast<std::size_t>(label)];
  return labels;
}

std::vector<int> roundRobinColours(int groups, int channels) {
  std::vector<int> colour(static_cast<std::size_t>(std::max(groups, 0)));
  for (int g = 0; g < groups; ++g) colour[static_cast<std::size_t>(g)] = g % channels;
  return colour;
}

std::vector<int> spatialColours(const Points& uavs, std::span<const int> group, int groups, int channels) {
  // Centroid of each group, then group by group (in label order): the channel
  // whose nearest already coloured centroid is farthest; an unused channel
  // first (lowest first), so K >= groups gives every group its own.
  Points centroid = Points::Zero(groups, 3);
  std::vector<int> members(static_cast<std::size_t>(groups), 0);
  for (std::size_t i = 0; i < group.size(); ++i) {
    centroid.row(group[i]) += uavs.row(static_cast<Eigen::Index>(i));
    ++members[static_cast<std::size_t>(group[i])];
  }
  for (int g = 0; g < groups; ++g)
    centroid.row(g) /= static_cast<double>(std::max(1, members[static_cast<std::size_t>(g)]));
  std::vector<int> colour(static_cast<std::size_t>(groups), 0);
  for (int g = 0; g < groups; ++g) {
    double best = -1.0;
    for (int c = 0; c < channels; ++c) {
      double nearest = std::numeric_limits<double>::infinity();
      for (int h = 0; h < g; ++h) {
        if (colour[static_cast<std::size_t>(h)] == c)
          nearest = std::min(nearest, (centroid.row(g) - centroid.row(h)).norm());
      }
      if (nearest > best) {
        best = nearest;
        colour[static_cast<std::size_t>(g)] = c;
      }
    }
  }
  return colour;
}

void MemberGrid::build(const double* x, const double* y, const double* z, std::size_t count) {
  const auto points = static_cast<std::ptrdiff_t>(count);
  const bool threaded = count >= kThreadedLoopsFrom;
  double hi[3];
  boundingBox(x, y, z, count, lo, hi);  // findReceivers has checked the points
  const double extent[3] = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
  // The smallest side (shrinking by 0.8 from the largest extent) with at most 2 count cells.
  auto cellsAt = [&](double h) {
    double total = 1.0;
    for (double e : extent) total *= std::floor(e / h) + 1.0;
    return total;
  };
  side = std::max({extent[0], extent[1], extent[2], 1e-9});
  while (cellsAt(0.8 * side) <= 2.0 * static_cast<double>(count) && side > 1e-9) side *= 0.8;
  for (int k = 0; k < 3; ++k) cells[k] = static_cast<long>(std::floor(extent[k] / side)) + 1;
  const auto total = static_cast<std::size_t>(cells[0] * cells[1] * cells[2]);
  cellOfSlot.resize(count);
#pragma omp parallel for schedule(static) if (threaded)
  for (std::ptrdiff_t a = 0; a < points; ++a) {
    cellOfSlot[static_cast<std::size_t>(a)] =
        static_cast<std::size_t>((cellOf(x[a], 0) * cells[1] + cellOf(y[a], 1)) * cells[2] + cellOf(z[a], 2));
  }
  start.assign(total + 1, 0);
  for (std::size_t a = 0; a < count; ++a) ++start[cellOfSlot[a] + 1];
  for (std::size_t k = 0; k < total; ++k) start[k + 1] += start[k];
  slot.resize(count);
  fill.assign(start.begin(), start.end() - 1);
  for (std::size_t a = 0; a < count; ++a) slot[static_cast<std::size_t>(fill[cellOfSlot[a]]++)] = static_cast<int>(a);
  px.resize(count), py.resize(count), pz.resize(count);
#pragma omp parallel for schedule(static) if (threaded)
  for (std::ptrdiff_t k = 0; k < points; ++k) {
    const auto q = static_cast<std::size_t>(k);
    const auto a = static_cast<std::size_t>(slot[q]);
    px[q] = x[a], py[q] = y[a], pz[q] = z[a];
  }
}

namespace {

// Below this many members a brute-force scan beats building a grid
// (N = 100: the scan was ~10x faster than building and querying a KD-tree).
constexpr std::size_t kTreeThreshold = 512;

// Whether the block of cells within Chebyshev distance s of p's cell c
// settles p's search, `best` being the least squared distance in it: the
// block is the whole grid, or every point beyond its open faces is farther.
bool blockSettles(const MemberGrid& g, const double p[3], const long c[3], long s, double best) {
  double open = std::numeric_limits<double>::infinity();  // distance to the block's faces with cells beyond
  bool whole = true;
  for (int k = 0; k < 3; ++k) {
    if (c[k] - s > 0) open = std::min(open, p[k] - (g.lo[k] + static_cast<double>(c[k] - s) * g.side)), whole = false;
    if (c[k] + s < g.cells[k] - 1)
      open = std::min(open, g.lo[k] + static_cast<double>(c[k] + s + 1) * g.side - p[k]), whole = false;
  }
  if (whole) return true;
  const double margin = std::max(0.0, open * (1.0 - 1e-9) - 1e-9 * g.side);  // rounding of the cell indices
  return best < margin * margin;
}

// The slot of a's nearest other member, the lowest slot on a tie: shells of
// cells at Chebyshev distance s = 0, 1, ... around a's cell, until no point
// outside the block of shells can be as near as the best (every such point is
// at least the distance from a to the block's open faces away).
// The point is the grid's entry `own` (queries run in grid order: neighbouring
// cells stay in cache); the answer does not depend on that order.
std::size_t nearestInGrid(const MemberGrid& g, std::size_t own) {
  const auto a = static_cast<std::size_t>(g.slot[own]);
  const double p[3] = {g.px[own], g.py[own], g.pz[own]};
  const long c[3] = {g.cellOf(p[0], 0), g.cellOf(p[1], 1), g.cellOf(p[2], 2)};
  double best = std::numeric_limits<double>::infinity();
  std::size_t bestSlot = a;
  auto visit = [&](long i, long j, long k) {
    const auto cell = static_cast<std::size_t>((i * g.cells[1] + j) * g.cells[2] + k);
    for (auto q = static_cast<std::size_t>(g.start[cell]); q < static_cast<std::size_t>(g.start[cell + 1]); ++q) {
      if (q == own) continue;
      const double dx = g.px[q] - p[0], dy = g.py[q] - p[1], dz = g.pz[q] - p[2];
      const double d2 = dx * dx + dy * dy + dz * dz;
      const auto b = static_cast<std::size_t>(g.slot[q]);
      if (d2 < best || (d2 == best && b < bestSlot)) best = d2, bestSlot = b;
    }
  };
  for (long s = 0;; ++s) {
    for (long i = std::max(0L, c[0] - s); i <= std::min(g.cells[0] - 1, c[0] + s); ++i) {
      for (long j = std::max(0L, c[1] - s); j <= std::min(g.cells[1] - 1, c[1] + s); ++j) {
        if (std::abs(i - c[0]) < s && std::abs(j - c[1]) < s) {  // inside the earlier block: its two k faces only
          if (c[2] - s >= 0) visit(i, j, c[2] - s);
          if (c[2] + s < g.cells[2]) visit(i, j, c[2] + s);
          continue;
        }
        for (long k = std::max(0L, c[2] - s); k <= std::min(g.cells[2] - 1, c[2] + s); ++k) visit(i, j, k);
      }
    }
    if (blockSettles(g, p, c, s, best)) return bestSlot;
  }
}

void gatherBlock(const MemberGrid& g, const long c[3], ReceiverBlock& block) {
  block.x.clear(), block.y.clear(), block.z.clear(), block.slot.clear();
  for (long i = std::max(0L, c[0] - 1); i <= std::min(g.cells[0] - 1, c[0] + 1); ++i) {
    for (long j = std::max(0L, c[1] - 1); j <= std::min(g.cells[1] - 1, c[1] + 1); ++j) {
      for (long k = std::max(0L, c[2] - 1); k <= std::min(g.cells[2] - 1, c[2] + 1); ++k) {
        const auto cell = static_cast<std::size_t>((i * g.cells[1] + j) * g.cells[2] + k);
        if (i == c[0] && j == c[1] && k == c[2]) block.ownFirst = block.x.size();
        for (auto q = static_cast<std::size_t>(g.start[cell]); q < static_cast<std::size_t>(g.start[cell + 1]); ++q) {
          block.x.push_back(g.px[q]), block.y.push_back(g.py[q]), block.z.push_back(g.pz[q]);
          block.slot.push_back(g.slot[q]);
        }
      }
    }
  }
  block.d2.resize(block.x.size());
}

// The nearest of the block's points to its point `self` (not itself), the
// lowest slot on a tie, and its squared distance; count when there is none.
std::size_t nearestInBlock(ReceiverBlock& b, std::size_t self, double& best) {
  const std::size_t n = b.x.size();
  const double px = b.x[self], py = b.y[self], pz = b.z[self];
  for (std::size_t t = 0; t < n; ++t) {
    const double dx = b.x[t] - px, dy = b.y[t] - py, dz = b.z[t] - pz;
    b.d2[t] = dx * dx + dy * dy + dz * dz;
  }
  b.d2[self] = std::numeric_limits<double>::infinity();
  constexpr std::size_t kLanes = 8;
  double lane[kLanes];
  for (double& v : lane) v = std::numeric_limits<double>::infinity();
  const std::size_t whole = n - n % kLanes;
  for (std::size_t t = 0; t < whole; t += kLanes) {
    for (std::size_t l = 0; l < kLanes; ++l) lane[l] = std::min(lane[l], b.d2[t + l]);
  }
  best = std::numeric_limits<double>::infinity();
  for (double v : lane) best = std::min(best, v);
  for (std::size_t t = whole; t < n; ++t) best = std::min(best, b.d2[t]);
  std::size_t slot = std::numeric_limits<std::size_t>::max();
  for (std::size_t t = 0; t < n; ++t) {
    if (b.d2[t] == best) slot = std::min(slot, static_cast<std::size_t>(b.slot[t]));
  }
  return slot;
}

// The receivers of one cell's members: the points of the 3 x 3 x 3 block
// around it are gathered once for all of them; a member whose block does not
// settle its search (a nearer point may lie beyond) takes the shell search.
// Either way the answer is the exact nearest, the lowest slot on a tie.
void nearestInCell(const MemberGrid& g, std::size_t cell, ReceiverBlock& block, const std::vector<Index>& members,
                   std::vector<Index>& receiver) {
  const auto first = static_cast<std::size_t>(g.start[cell]);
  const auto end = static_cast<std::size_t>(g.start[cell + 1]);
  if (first == end) return;
  const auto cellsJK = static_cast<std::size_t>(g.cells[1] * g.cells[2]);
  const long c[3] = {static_cast<long>(cell / cellsJK), static_cast<long>(cell % cellsJK) / g.cells[2],
                     static_cast<long>(cell % static_cast<std::size_t>(g.cells[2]))};
  gatherBlock(g, c, block);
  for (std::size_t own = first; own < end; ++own) {
    const auto a = static_cast<std::size_t>(g.slot[own]);
    const double p[3] = {g.px[own], g.py[own], g.pz[own]};
    double best = 0.0;
    std::size_t slot = nearestInBlock(block, block.ownFirst + (own - first), best);
    if (!blockSettles(g, p, c, 1, best)) slot = nearestInGrid(g, own);
    receiver[static_cast<std::size_t>(members[a])] = members[slot];
  }
}

// For each slot a of the count points (x, y, z), the slot of its nearest other
// point, the first minimum on ties (so the lower slot). Each pair is measured
// once: row a holds the distances to the slots b > a; it updates the running
// "column" minima of those b (candidates arrive in increasing a, so a strict
// < keeps the lowest), and its own minimum over b > a is compared with a's
// column minimum over b < a, which wins a tie. The loops are vectorised or
// short scans; the clones only widen the vectors: the same IEEE operations
// without contraction, so every clone gives the same slots.
SWARMTRACK_CPU_CLONES void nearestSlots(const double* x, const double* y, const double* z, std::size_t count,
                                        double* row, double* columnBest, std::size_t* columnSlot,
                                        std::size_t* nearest) {
  constexpr std::size_t kLanes = 8;
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < count; ++b) {
    columnBest[b] = kInfinity;
    columnSlot[b] = count;
  }
  for (std::size_t a = 0; a < count; ++a) {
    const double ax = x[a];
    const double ay = y[a];
    const double az = z[a];
    const std::size_t first = a + 1;
    const std::size_t rest = count - first;
    for (std::size_t k = 0; k < rest; ++k) {
      const double dx = x[first + k] - ax;
      const double dy = y[first + k] - ay;
      const double dz = z[first + k] - az;
      row[k] = dx * dx + dy * dy + dz * dz;
    }
    for (std::size_t k = 0; k < rest; ++k) {
      const bool better = row[k] < columnBest[first + k];
      columnBest[first + k] = better ? row[k] : columnBest[first + k];
      columnSlot[first + k] = better ? a : columnSlot[first + k];
    }
    const std::size_t whole = rest - rest % kLanes;
    double lane[kLanes];
    for (double& v : lane) v = kInfinity;
    for (std::size_t k = 0; k < whole; k += kLanes) {
      for (std::size_t l = 0; l < kLanes; ++l) lane[l] = std::min(lane[l], row[k + l]);
    }
    double best = kInfinity;
    for (double v : lane) best = std::min(best, v);
    for (std::size_t k = whole; k < rest; ++k) best = std::min(best, row[k]);
    if (columnBest[a] <= best) {
      nearest[a] = columnSlot[a];  // a lower slot; only a < count - 1 can have best finite and lose
    } else {
      std::size_t k = 0;
      while (row[k] != best) ++k;  // found: best is one of the row's values
      nearest[a] = first + k;
    }
  }
}

void nearestWithin(const Points& uavs, const std::vector<Index>& members, std::vector<Index>& receiver,
                   ReceiverScratch& scratch) {
  const std::size_t count = members.size();
  if (count < 2) {
    for (Index i : members) receiver[static_cast<std::size_t>(i)] = kNoIndex;
    return;
  }
  if (count < kTreeThreshold) {
    // Structure-of-arrays scan; the first minimum wins, so ties go to the lower index.
    std::vector<double> x(count), y(count), z(count);  // small allocations per call; the scan is O(count^2)
    for (std::size_t a = 0; a < count; ++a) {
      x[a] = uavs(members[a], 0);
      y[a] = uavs(members[a], 1);
      z[a] = uavs(members[a], 2);
    }
    std::vector<double> row(count), columnBest(count);
    std::vector<std::size_t> columnSlot(count), nearest(count);
    nearestSlots(x.data(), y.data(), z.data(), count, row.data(), columnBest.data(), columnSlot.data(), nearest.data());
    for (std::size_t a = 0; a < count; ++a) receiver[static_cast<std::size_t>(members[a])] = members[nearest[a]];
    return;
  }
  std::vector<double>& x = scratch.x;
  std::vector<double>& y = scratch.y;
  std::vector<double>& z = scratch.z;
  x.resize(count), y.resize(count), z.resize(count);
  const auto points = static_cast<std::ptrdiff_t>(count);
#pragma omp parallel for schedule(static) if (count >= kThreadedLoopsFrom)
  for (std::ptrdiff_t k = 0; k < points; ++k) {
    const auto a = static_cast<std::size_t>(k);
    x[a] = uavs(members[a], 0);
    y[a] = uavs(members[a], 1);
    z[a] = uavs(members[a], 2);
  }
  MemberGrid& grid = scratch.grid;
  grid.build(x.data(), y.data(), z.data(), count);
  // Each cell reads the grid and writes only its members' receivers: the same
  // receivers on any number of threads (test: FindReceivers.OneAndTwoThreads...).
  const auto cells = static_cast<std::ptrdiff_t>(grid.start.size() - 1);
  scratch.blocks.resize(static_cast<std::size_t>(std::max(1, omp_get_max_threads())));
#pragma omp parallel
  {
    ReceiverBlock& block = scratch.blocks[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 256)
    for (std::ptrdiff_t cell = 0; cell < cells; ++cell) {
      nearestInCell(grid, static_cast<std::size_t>(cell), block, members, receiver);
    }
  }
}

}  // namespace

void findReceivers(const Points& uavs, std::span<const int> channel, std::vector<Index>& receiver) {
  ReceiverScratch scratch;
  findReceivers(uavs, channel, receiver, scratch);
}

void findReceivers(const Points& uavs, std::span<const int> channel, std::vector<Index>& receiver,
                   ReceiverScratch& scratch) {
  const auto n = static_cast<std::size_t>(uavs.rows());
  SWARMTRACK_CHECK(channel.size() == n, "findReceivers: one channel label per UAV needed");
  for (std::size_t i = 0; i < n; ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    SWARMTRACK_CHECK(std::isfinite(uavs(row, 0)) && std::isfinite(uavs(row, 1)) && std::isfinite(uavs(row, 2)),
                     "findReceivers: UAV " + std::to_string(i) + " is not at a finite position");
  }
  receiver.assign(n, kNoIndex);
  const int channels = n == 0 ? 0 : *std::max_element(channel.begin(), channel.end()) + 1;
  std::vector<std::vector<Index>>& members = scratch.members;
  members.resize(static_cast<std::size_t>(std::max(channels, 0)));
  for (auto& group : members) group.clear();
  for (std::size_t i = 0; i < n; ++i) {
    SWARMTRACK_CHECK(channel[i] >= 0, "findReceivers: negative channel label");
    members[static_cast<std::size_t>(channel[i])].push_back(static_cast<Index>(i));
  }
  for (const auto& group : members) nearestWithin(uavs, group, receiver, scratch);
}

ChannelModel::ChannelModel(const ChannelParams& params)
    : params_(params), fadingSampler_(params.nakagamiM, params.nakagamiOmega / params.nakagamiM) {}

void ChannelModel::gather(const Points& uavs, std::span<const double> power, std::span<const int> channel) {
  const auto n = static_cast<std::size_t>(uavs.rows());
  const int count = n == 0 ? 0 : *std::max_element(channel.begin(), channel.end()) + 1;
  channels_.resize(static_cast<std::size_t>(count));
  for (auto& c : channels_) {
    c.members.clear();
    c.x.clear();
    c.y.clear();
    c.z.clear();
    c.power.clear();
  }
  slotInChannel_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& c = channels_[static_cast<std::size_t>(channel[i])];
    slotInChannel_[i] = static_cast<int>(c.members.size());
    c.members.push_back(static_cast<Index>(i));
    c.x.push_back(uavs(static_cast<Eigen::Index>(i), 0));
    c.y.push_back(uavs(static_cast<Eigen::Index>(i), 1));
    c.z.push_back(uavs(static_cast<Eigen::Index>(i), 2));
    c.power.push_back(power[i]);
  }
}

void ChannelModel::evaluate(const Points& uavs, const Points& jammers, std::span<const double> power,
                            std::span<const int> channel, Rng& rng, LinkState& links) {
  const auto n = static_cast<std::size_t>(uavs.rows());
  if (links.size() != n) links.resize(n);
  findReceivers(uavs, channel, links.receiver, receiverScratch_);
  evaluateWithReceivers(uavs, jammers, power, channel, rng, links);
}

void ChannelModel::evaluateWithReceivers(const Points& uavs, const Points& jammers, std::span<const double> power,
                                         std::span<const int> channel, Rng& rng, LinkState& links) {
  const auto n = static_cast<std::size_t>(uavs.rows());
  SWARMTRACK_CHECK(power.size() == n && channel.size() == n,
                   "ChannelModel: one power and one channel label per UAV needed");
  SWARMTRACK_CHECK(links.receiver.size() == n, "ChannelModel: receivers not set");
  if (links.distance.size() != n) {  // allocate only when N changes; keep the receivers
    std::vector<Index> receivers = std::move(links.receiver);
    links.resize(n);
    links.receiver = std::move(receivers);
  }
  if (params_.useTree(n)) {
    groupLinksByReceiver(links.receiver);
    if (!tree_) tree_.emplace(params_);
    // The tree path's own streams: one value of the step's fading stream seeds them.
    const std::uint64_t stepSeed = params_.fading ? rng() : 0;
    tree_->evaluate(uavs, jammers, power, params_.jammerPower, channel, {linksStart_, linksByReceiver_}, params_.fading,
                    stepSeed, links);
    return;
  }
  links.tree = false;
  gather(uavs, power, channel);

  const auto m = static_cast<std::size_t>(jammers.rows());
  jammerX_.assign(jammers.col(0).data(), jammers.col(0).data() + m);
  jammerY_.assign(jammers.col(1).data(), jammers.col(1).data() + m);
  jammerZ_.assign(jammers.col(2).data(), jammers.col(2).data() + m);
  jammerPower_.assign(m, params_.jammerPower);

  groupLinksByReceiver(links.receiver);
  receivedTotal_.assign(n, 0.0);
  receivedJamming_.assign(n, 0.0);
  if (params_.fading) drawFading(channel, m, rng);
  std::size_t nextDraw = 0;
  for (std::size_t j = 0; j < n; ++j) {
    if (linksStart_[j] == linksStart_[j + 1]) continue;
    evaluateReceiverRow(uavs, j, channels_[static_cast<std::size_t>(channel[j])], m, nextDraw, links);
  }
  completeLinks(power, links);
}

void ChannelModel::groupLinksByReceiver(const std::vector<Index>& receiver) {
  // Links grouped by receiver (counting sort), so each receiver row is visited once.
  const std::size_t n = receiver.size();
  linksStart_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (receiver[i] != kNoIndex) ++linksStart_[static_cast<std::size_t>(receiver[i]) + 1];
  }
  for (std::size_t j = 0; j < n; ++j) linksStart_[j + 1] += linksStart_[j];
  linksByReceiver_.resize(static_cast<std::size_t>(linksStart_[n]));
  fillCursor_.assign(linksStart_.begin(), linksStart_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (receiver[i] == kNoIndex) continue;
    linksByReceiver_[static_cast<std::size_t>(fillCursor_[static_cast<std::size_t>(receiver[i])]++)] =
        static_cast<Index>(i);
  }
}

void ChannelModel::drawFading(std::span<const int> channel, std::size_t jammerCount, Rng& rng) {
  // The step's fading in one bulk draw: for each receiver row in order, one
  // gain per channel member, then one per jammer. Signal gains need the
  // receiver row's fading: link i's h is row[slot of i] while row j is current.
  std::size_t draws = 0;
  for (std::size_t j = 0; j < channel.size(); ++j) {
    if (linksStart_[j] != linksStart_[j + 1])
      draws += channels_[static_cast<std::size_t>(channel[j])].members.size() + jammerCount;
  }
  fadingRow_.resize(draws);
  fadingSampler_.fillBulk(rng, fadingRow_);
}

void ChannelModel::evaluateReceiverRow(const Points& uavs, std::size_t j, const ChannelMembers& c,
                                       std::size_t jammerCount, std::size_t& nextDraw, LinkState& links) {
  const std::size_t m = jammerCount;
  const std::size_t count = c.members.size();
  const auto self = static_cast<std::size_t>(slotInChannel_[j]);
  const double rx = uavs(static_cast<Eigen::Index>(j), 0);
  const double ry = uavs(static_cast<Eigen::Index>(j), 1);
  const double rz = uavs(static_cast<Eigen::Index>(j), 2);
  const double* fading = nullptr;
  const double* jammerFading = nullptr;
  if (params_.fading) {
    fading = fadingRow_.data() + nextDraw;
    jammerFading = fading + count;
    nextDraw += count + m;
  }
  const double* row = fading;
  // Everyone on the channel but j itself: the ranges before and after j.
  double total = sumReceivedPower(c.x.data(), c.y.data(), c.z.data(), c.power.data(), fading, self, rx, ry, rz,
                                  params_.alpha, params_.dRef);
  total += sumReceivedPower(c.x.data() + self + 1, c.y.data() + self + 1, c.z.data() + self + 1,
                            c.power.data() + self + 1, fading == nullptr ? nullptr : fading + self + 1,
                            count - self - 1, rx, ry, rz, params_.alpha, params_.dRef);
  receivedTotal_[j] = total * (params_.fading ? 1.0 : params_.nakagamiOmega);
  const double jam = sumReceivedPower(jammerX_.data(), jammerY_.data(), jammerZ_.data(), jammerPower_.data(),
                                      jammerFading, m, rx, ry, rz, params_.alpha, params_.dRef);
  receivedJamming_[j] = jam * (params_.fading ? 1.0 : params_.nakagamiOmega);
  // Links ending at j: their own gain uses this row's fading.
  for (int k = linksStart_[j]; k < linksStart_[j + 1]; ++k) {
    const Index i = linksByReceiver_[static_cast<std::size_t>(k)];
    const auto ti = static_cast<std::size_t>(i);
    const double d2 = (uavs.row(i) - uavs.row(static_cast<Eigen::Index>(j))).squaredNorm();
    const double d = std::sqrt(d2);
    const double mean = params_.nakagamiOmega * pathGainFromSquared(d2, params_.alpha, params_.dRef);
    const double h = params_.fading ? row[static_cast<std::size_t>(slotInChannel_[ti])] / params_.nakagamiOmega : 1.0;
    links.distance[ti] = d;
    links.meanGain[ti] = mean;
    links.gain[ti] = mean * h;
  }
}

void ChannelModel::completeLinks(std::span<const double> power, LinkState& links) const {
  for (std::size_t i = 0; i < power.size(); ++i) {
    links.power[i] = power[i];
    const Index j = links.receiver[i];
    if (j == kNoIndex) {
      links.distance[i] = links.meanGain[i] = links.gain[i] = 0.0;
      links.signal[i] = links.interferenceUav[i] = links.jamming[i] = links.sinr[i] = 0.0;
      continue;
    }
    const auto tj = static_cast<std::size_t>(j);
    links.signal[i] = power[i] * links.gain[i];
    links.interferenceUav[i] = std::max(0.0, receivedTotal_[tj] - links.signal[i]);
    links.jamming[i] = receivedJamming_[tj];
    links.sinr[i] = links.signal[i] / (links.interferenceUav[i] + links.jamming[i] + params_.noise);
  }
}

SwarmMetrics summarize(const LinkState& links, double sinrThreshold) {
  SwarmMetrics metrics;
  const std::size_t n = links.size();
  if (n == 0) return metrics;
  int withReceiver = 0;
  int silent = 0;
  int outage = 0;
  double sumNear = 0.0;
  double sumFar = 0.0;
  double sumInterference = 0.0;
  double sumUav = 0.0;
  double sumJam = 0.0;
  double sumSinrDb = 0.0;
  double sumSinr = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool isSilent = !(links.power[i] > 0.0);
    if (isSilent) ++silent;
    if (links.receiver[i] == kNoIndex) {
      ++outage;
      continue;
    }
    ++withReceiver;
    sumUav += links.interferenceUav[i];
    if (links.tree) {
      sumNear += links.interferenceNear[i];
      sumFar += links.interferenceFar[i];
    }
    sumJam += links.jamming[i];
    sumInterference += links.interferenceUav[i] + links.jamming[i];
    if (isSilent || links.sinr[i] < sinrThreshold) ++outage;
    if (!isSilent) {
      ++metrics.transmitting;
      sumSinr += links.sinr[i];
      sumSinrDb += toDb(links.sinr[i]);
    }
  }
  if (withReceiver > 0) {
    metrics.meanInterference = sumInterference / withReceiver;
    metrics.meanInterferenceUav = sumUav / withReceiver;
    metrics.meanJamming = sumJam / withReceiver;
    metrics.meanInterferenceNear = sumNear / withReceiver;
    metrics.meanInterferenceFar = sumFar / withReceiver;
  }
  metrics.tree = links.tree;
  metrics.meanInterferenceDbm = wattsToDbm(metrics.meanInterference);
  if (metrics.transmitting > 0) {
    metrics.meanSinrDb = sumSinrDb / metrics.transmitting;
    metrics.meanSinrLinear = sumSinr / metrics.transmitting;
  }
  metrics.silentFraction = static_cast<double>(silent) / static_cast<double>(n);
  metrics.outageFraction = static_cast<double>(outage) / static_cast<double>(n);
  return metrics;
}

}  // namespace swarmtrack
