// The interference tree against the exact all-pairs sum (channel.interference: tree).
#include "swarmtrack/channel/interference_tree.hpp"
#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/channel/mean_field.hpp"

#include "sanitizers.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

using namespace swarmtrack;

namespace {

struct Swarm {
  Points uavs;
  Points jammers;
  std::vector<double> power;
  std::vector<int> channel;
};

Swarm randomSwarm(int n, int jammers, std::uint64_t seed) {
  Rng rng(seed);
  Swarm s;
  s.uavs.resize(n, 3);
  for (int i = 0; i < n; ++i) s.uavs.row(i) << rng.uniform(0, 800), rng.uniform(0, 800), rng.uniform(30, 60);
  s.jammers.resize(jammers, 3);
  for (int k = 0; k < jammers; ++k) s.jammers.row(k) << rng.uniform(0, 800), rng.uniform(0, 800), 33.0;
  s.power.resize(static_cast<std::size_t>(n));
  for (double& p : s.power) p = rng.uniform(0.0, 0.1);
  s.channel.assign(static_cast<std::size_t>(n), 0);
  return s;
}

// Groups of 20 around launch points, sigma 5.72 m (the paper's density).
Swarm clusteredSwarm(int groups, int jammers, std::uint64_t seed) {
  Swarm s = randomSwarm(groups * 20, jammers, seed);
  Rng rng(seed + 100);
  const double square = 121.1 * std::sqrt(groups / 5.0);
  for (int g = 0; g < groups; ++g) {
    const double cx = rng.uniform(0, square), cy = rng.uniform(0, square);
    for (int k = 0; k < 20; ++k)
      s.uavs.row(g * 20 + k) << cx + 5.72 * rng.normal(), cy + 5.72 * rng.normal(), 40.0 + 5.72 * rng.normal();
  }
  return s;
}

ChannelParams params(config::Interference mode, bool fading) {
  ChannelParams p;
  p.fading = fading;
  p.interference = mode;
  return p;
}

LinkState evaluate(const Swarm& s, const ChannelParams& p, std::uint64_t seed = 1) {
  ChannelModel model(p);
  Rng rng(seed);
  LinkState links;
  model.evaluate(s.uavs, s.jammers, s.power, s.channel, rng, links);
  return links;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// Without fading: every link's I^U within the tree's own error bound of the
// exact sum, and the default theta's errors within the goals.
void expectTreeMatchesExact(const Swarm& s) {
  const LinkState exact = evaluate(s, params(config::Interference::kExact, false));
  const ChannelParams treeParams = params(config::Interference::kTree, false);
  ChannelModel model(treeParams);
  Rng rng(1);
  LinkState tree;
  model.evaluate(s.uavs, s.jammers, s.power, s.channel, rng, tree);
  ASSERT_TRUE(tree.tree);
  // The bound per receiver from its leaf's far list (Omega = 1).
  TreeChannel probe(treeParams);
  std::vector<int> start(s.power.size() + 1, 0);
  std::vector<Index> by;
  LinkState scratch = tree;
  probe.evaluate(s.uavs, s.jammers, s.power, 0.4, s.channel, {start, by}, false, 0, scratch);  // no links: builds only
  const SourceTree& t = probe.uavTree(0);
  std::vector<double> relative;
  Interactions lists;
  for (std::size_t i = 0; i < s.power.size(); ++i) {
    const Index j = exact.receiver[i];
    ASSERT_EQ(j, tree.receiver[i]);
    EXPECT_DOUBLE_EQ(tree.signal[i], exact.signal[i]);
    // The far nodes of the receiver's leaf (its group pass gives the same sets, test above).
    const Cube leaf = t.cube(t.leafAt(t.positionOf(j)));
    // Jammers: exact up to kExactJammers, then a tree of their own, within its bound.
    double jamBound = 1e-12 * exact.jamming[i];
    if (s.jammers.rows() > static_cast<Index>(TreeChannel::kExactJammers)) {
      interactions(leaf, probe.jammerTree(), TreeParams{}, lists);
      jamBound = farErrorBound(probe.jammerTree(), lists.far, s.uavs(j, 0), s.uavs(j, 1), s.uavs(j, 2), 4.0, 1.0) +
                 1e-9 * exact.jamming[i];
    }
    EXPECT_NEAR(tree.jamming[i], exact.jamming[i], jamBound) << "link " << i;
    interactions(leaf, t, TreeParams{}, lists);
    const double bound = farErrorBound(t, lists.far, s.uavs(j, 0), s.uavs(j, 1), s.uavs(j, 2), 4.0, 1.0);
    const double error = std::abs(tree.interferenceUav[i] - exact.interferenceUav[i]);
    EXPECT_LE(error, bound + 1e-9 * exact.interferenceUav[i]) << "link " << i;
    EXPECT_NEAR(tree.interferenceNear[i] + tree.interferenceFar[i], tree.interferenceUav[i],
                1e-15 * tree.interferenceUav[i]);
    relative.push_back(error / exact.interferenceUav[i]);
  }
  EXPECT_LE(quantile(relative, 0.5), 1e-3);
  EXPECT_LE(quantile(relative, 0.99), 1e-2);
}

}  // namespace

TEST(InterferenceTree, AggregatesAreSumsOverTheirSources) {
  const Swarm s = randomSwarm(2000, 0, 5);
  SourceTree t;
  t.build(s.uavs.col(0).data(), s.uavs.col(1).data(), s.uavs.col(2).data(), s.power.data(), 2000, 8);
  double total = 0.0;
  for (double p : s.power) total += p;
  EXPECT_NEAR(t.sumW(0), total, 1e-12 * total);
  for (int leaf : t.leaves()) {
    const SourceRange r = t.range(leaf);
    EXPECT_LE(r.end - r.begin, 8);
    const Cube c = t.cube(leaf);
    for (int p = r.begin; p < r.end; ++p) {
      EXPECT_EQ(t.leafAt(p), leaf);
      EXPECT_EQ(t.positionOf(t.sourceAt(p)), p);
      EXPECT_GE(t.x()[p], c.x - 1e-9);
      EXPECT_LE(t.x()[p], c.x + c.side + 1e-9);
    }
  }
}

// The gathered far columns and the vectorised kernel give farTerm's sum, with
// a kept prefix (a group's part) followed by each leaf's own nodes.
TEST(InterferenceTree, GatheredFarTermsSumToTheNodesTerms) {
  const Swarm s = clusteredSwarm(20, 0, 9);
  const auto n = static_cast<std::size_t>(s.uavs.rows());
  SourceTree t;
  t.build(s.uavs.col(0).data(), s.uavs.col(1).data(), s.uavs.col(2).data(), s.power.data(), n, 8);
  ASSERT_GT(t.nodeCount(), 40U);
  std::vector<int> shared, own;
  for (int node = 1; node < 40; ++node) (node % 3 == 0 ? own : shared).push_back(node);
  FarNodeBuffer buffer;
  buffer.gather(t, shared, 0);
  buffer.gather(t, std::vector<int>{1, 2}, shared.size());  // another leaf's nodes, then replaced
  buffer.gather(t, own, shared.size());
  ASSERT_EQ(buffer.size(), shared.size() + own.size());
  for (const double alpha : {4.0, 3.0}) {
    const double rx = 900.0, ry = -300.0, rz = 45.0;
    double terms = 0.0, squares = 0.0;
    for (const auto* list : {&shared, &own}) {
      for (int node : *list) {
        const double dx = t.centroidX(node) - rx, dy = t.centroidY(node) - ry, dz = t.centroidZ(node) - rz;
        terms += farTerm(t.sumW(node), t.moment(node), dx, dy, dz, alpha, 1.0);
        const double g = pathGainFromSquared(dx * dx + dy * dy + dz * dz, alpha, 1.0);
        squares += t.sumW2(node) * g * g;
      }
    }
    double s1 = 0.0, s2 = 0.0;
    sumFarTerms(buffer.columns(), rx, ry, rz, alpha, 1.0, s1, s2);
    EXPECT_NEAR(s1, terms, 1e-12 * std::abs(terms)) << "alpha " << alpha;
    EXPECT_NEAR(s2, squares, 1e-12 * squares) << "alpha " << alpha;
  }
}

TEST(InterferenceTree, ListsCoverEverySourceOnce) {
  const Swarm s = clusteredSwarm(40, 0, 7);
  SourceTree t;
  t.build(s.uavs.col(0).data(), s.uavs.col(1).data(), s.uavs.col(2).data(), s.power.data(), s.power.size(), 8);
  Interactions lists;
  for (int leaf : t.leaves()) {
    interactions(t.cube(leaf), t, TreeParams{}, lists);
    std::vector<int> seen(s.power.size(), 0);
    for (const SourceRange& r : lists.near) {
      for (int p = r.begin; p < r.end; ++p) ++seen[static_cast<std::size_t>(p)];
    }
    for (int node : lists.far) {
      for (int p = t.range(node).begin; p < t.range(node).end; ++p) ++seen[static_cast<std::size_t>(p)];
    }
    for (int count : seen) ASSERT_EQ(count, 1);
  }
}

TEST(InterferenceTree, GroupPassGivesEachLeafItsOwnLists) {
  // The group traversal's lists are the leaf's traversal from the root: the
  // same near runs in the same order, the same far set.
  for (const Swarm& s : {clusteredSwarm(60, 0, 8), randomSwarm(1500, 0, 9)}) {
    SourceTree t;
    t.build(s.uavs.col(0).data(), s.uavs.col(1).data(), s.uavs.col(2).data(), s.power.data(), s.power.size(), 8);
    for (int groupSize : {8, 32, 64, 256}) {
      for (int nearCells : {0, 1, 2}) {
        const TreeParams params{nearCells, 0.5, 8, groupSize};
        Interactions direct;
        Interactions fromGroup;
        GroupInteractions group;
        int groupFar = 0;
        for (int leaf : t.leaves()) {
          // The group: the leaf's ancestor of at most groupSize sources (the leaf itself at worst).
          int node = 0;
          while (!t.isLeaf(node) && t.range(node).end - t.range(node).begin > groupSize) {
            int child = t.firstChild(node);
            while (t.range(child).end <= t.range(leaf).begin) ++child;
            node = child;
          }
          double leafSide = 0.0;
          for (int p = t.range(node).begin; p < t.range(node).end; ++p)
            leafSide = std::max(leafSide, t.cube(t.leafAt(p)).side);
          groupInteractions(t.cube(node), leafSide, t, params, group);
          groupFar += static_cast<int>(group.far.size());
          interactions(t.cube(leaf), t, params, direct);
          interactions(t.cube(leaf), t, params, group, fromGroup);
          ASSERT_EQ(direct.near.size(), fromGroup.near.size());
          for (std::size_t k = 0; k < direct.near.size(); ++k) {
            EXPECT_EQ(direct.near[k].begin, fromGroup.near[k].begin);
            EXPECT_EQ(direct.near[k].end, fromGroup.near[k].end);
          }
          std::vector<int> a = direct.far;
          std::vector<int> b = fromGroup.far;
          std::sort(a.begin(), a.end());
          std::sort(b.begin(), b.end());
          ASSERT_EQ(a, b) << "leaf " << leaf << " group size " << groupSize;
        }
        if (groupSize >= 32) {
          EXPECT_GT(groupFar, 0);  // the group pass does take nodes
        }
      }
    }
  }
}

TEST(InterferenceTree, NoFadingRandomSwarmWithinBoundOfExact) { expectTreeMatchesExact(randomSwarm(3000, 5, 11)); }

TEST(InterferenceTree, NoFadingClusteredSwarmWithinBoundOfExact) {
  expectTreeMatchesExact(clusteredSwarm(150, 150, 12));  // 150 jammers: the jammer tree
}

TEST(InterferenceTree, MeanGainsMatchExact) {
  const Swarm s = clusteredSwarm(100, 100, 13);
  const ChannelParams p = params(config::Interference::kTree, false);
  std::vector<Index> receiver;
  findReceivers(s.uavs, s.channel, receiver);
  const MeanFieldGains exact = exactMeanGains(s.uavs, s.jammers, receiver, s.channel, -1, p);
  MeanGainScratch scratch(p);
  const MeanFieldGains tree = treeMeanGains(s.uavs, s.jammers, receiver, s.channel, -1, p, scratch);
  EXPECT_NEAR(tree.meanGainUav, exact.meanGainUav, 1e-3 * exact.meanGainUav);
  EXPECT_NEAR(tree.meanGainJammer, exact.meanGainJammer, 1e-3 * exact.meanGainJammer);
  EXPECT_DOUBLE_EQ(tree.linkGain, exact.linkGain);
  EXPECT_EQ(tree.links, exact.links);
  EXPECT_EQ(tree.population, exact.population);
}

// moment_matched: over many steps, the far field at a receiver has the mean
// and variance of the faded sum of its far sources (Nakagami m = 2).
TEST(InterferenceTree, MomentMatchedFarFieldHasTheFadedSumsTwoMoments) {
  // A statistical test of 2500 channel evaluations (about 50 s without
  // optimisation); the same code runs sanitized in the other tree tests.
  SKIP_UNDER_SANITIZERS("2500 channel draws: a statistical test, Release only");
  const Swarm s = randomSwarm(600, 0, 21);
  ChannelParams p = params(config::Interference::kTree, true);
  p.nearCells = 0;
  const Index j = 17;
  ChannelModel model(p);
  LinkState links;
  Rng rng(3);
  model.evaluate(s.uavs, s.jammers, s.power, s.channel, rng, links);
  const Index i =
      static_cast<Index>(std::find(links.receiver.begin(), links.receiver.end(), j) - links.receiver.begin());
  ASSERT_LT(i, 600);
  // The far sources of j's leaf: exact moments of Sum p g h, h ~ Gamma(m, Omega/m).
  TreeChannel probe(p);
  std::vector<int> start(601, 0);
  std::vector<Index> by;
  LinkState scratch = links;
  probe.evaluate(s.uavs, s.jammers, s.power, 0.4, s.channel, {start, by}, false, 0, scratch);
  const SourceTree& t = probe.uavTree(0);
  Interactions lists;
  interactions(t.cube(t.leafAt(t.positionOf(j))), t, TreeParams{0, p.theta, 8}, lists);
  // The tree's far sum has mean Sum_c farTerm_c (one term per node at its
  // centroid with its quadrupole) and variance Sum_c W2_c g_c^2 / m; the
  // exact far sources' mean is within the opening criterion's error of it.
  double mean = 0.0;
  double variance = 0.0;
  double sourceMean = 0.0;
  for (int node : lists.far) {
    const double dx = t.centroidX(node) - s.uavs(j, 0), dy = t.centroidY(node) - s.uavs(j, 1),
                 dz = t.centroidZ(node) - s.uavs(j, 2);
    const double g = pathGainFromSquared(dx * dx + dy * dy + dz * dz, 4.0, 1.0);
    mean += farTerm(t.sumW(node), t.moment(node), dx, dy, dz, 4.0, 1.0);
    variance += t.sumW2(node) * g * g / 2.0;  // Var h = Omega^2 / m, m = 2
    for (int q = t.range(node).begin; q < t.range(node).end; ++q) {
      const double ex = t.x()[q] - s.uavs(j, 0), ey = t.y()[q] - s.uavs(j, 1), ez = t.z()[q] - s.uavs(j, 2);
      sourceMean += t.w()[q] * pathGainFromSquared(ex * ex + ey * ey + ez * ez, 4.0, 1.0);
    }
  }
  EXPECT_NEAR(mean, sourceMean, 0.01 * sourceMean);
  ASSERT_GT(lists.far.size(), 10U);
  const int draws = 2500;
  double sum = 0.0;
  double sum2 = 0.0;
  for (int k = 0; k < draws; ++k) {
    model.evaluateWithReceivers(s.uavs, s.jammers, s.power, s.channel, rng, links);
    sum += links.interferenceFar[static_cast<std::size_t>(i)];
    sum2 += links.interferenceFar[static_cast<std::size_t>(i)] * links.interferenceFar[static_cast<std::size_t>(i)];
  }
  const double sampleMean = sum / draws;
  const double sampleVariance = sum2 / draws - sampleMean * sampleMean;
  EXPECT_NEAR(sampleMean, mean, 5.0 * std::sqrt(variance / draws));
  EXPECT_NEAR(sampleVariance / variance, 1.0, 0.15);
}

TEST(InterferenceTree, MeanFarFadingIsTheMean) {
  const Swarm s = randomSwarm(600, 0, 22);
  ChannelParams p = params(config::Interference::kTree, true);
  p.momentMatched = false;
  const LinkState faded = evaluate(s, p, 4);
  const LinkState plain = evaluate(s, params(config::Interference::kTree, false));
  for (std::size_t i = 0; i < s.power.size(); ++i) {
    EXPECT_NEAR(faded.interferenceFar[i], plain.interferenceFar[i], 1e-12 * plain.interferenceFar[i] + 1e-30);
  }
}

TEST(InterferenceTree, OneAndTwoThreadsGiveTheSameBits) {
  const Swarm s = clusteredSwarm(200, 200, 31);
  const ChannelParams p = params(config::Interference::kTree, true);
  omp_set_num_threads(1);
  const LinkState one = evaluate(s, p, 9);
  omp_set_num_threads(2);
  const LinkState two = evaluate(s, p, 9);
  for (const auto member : {&LinkState::interferenceUav, &LinkState::interferenceNear, &LinkState::interferenceFar,
                            &LinkState::jamming, &LinkState::gain, &LinkState::sinr}) {
    const std::vector<double>& a = one.*member;
    const std::vector<double>& b = two.*member;
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  }
}

// Above the build's parallel limit (16384 sources) the sort, the sums and
// the moments run on the threads: the same tree bit for bit. Sources at equal
// positions (equal codes) keep their index order.
TEST(InterferenceTree, BuildOnTwoThreadsIsTheBuildOnOne) {
  Swarm s = clusteredSwarm(1500, 0, 41);
  for (int i = 0; i < 300; ++i) s.uavs.row(29000 + i) = s.uavs.row(3 * i);
  const auto build = [&s](int threads) {
    omp_set_num_threads(threads);
    SourceTree t;
    t.build(s.uavs.col(0).data(), s.uavs.col(1).data(), s.uavs.col(2).data(), s.power.data(), s.power.size(), 16);
    return t;
  };
  const SourceTree one = build(1);
  const SourceTree two = build(2);
  ASSERT_EQ(one.nodeCount(), two.nodeCount());
  for (int p = 0; p < static_cast<int>(one.size()); ++p) ASSERT_EQ(one.sourceAt(p), two.sourceAt(p));
  for (int q = 0; q < static_cast<int>(one.nodeCount()); ++q) {
    ASSERT_EQ(one.range(q).begin, two.range(q).begin);
    ASSERT_EQ(one.range(q).end, two.range(q).end);
    const double a[] = {one.sumW(q), one.sumW2(q), one.centroidX(q), one.centroidY(q), one.centroidZ(q)};
    const double b[] = {two.sumW(q), two.sumW2(q), two.centroidX(q), two.centroidY(q), two.centroidZ(q)};
    ASSERT_EQ(std::memcmp(a, b, sizeof a), 0) << "node " << q;
    ASSERT_EQ(std::memcmp(one.moment(q), two.moment(q), 6 * sizeof(double)), 0) << "node " << q;
  }
  for (int i = 0; i < 300; ++i) EXPECT_LT(one.positionOf(3 * i), one.positionOf(29000 + i));
}

TEST(FindReceivers, OneAndTwoThreadsGiveTheNearestOther) {
  // Above the scan limit the receivers come from a grid queried in
  // parallel (and built on the threads from 16384 members): the same
  // receivers on 1 and 2 threads, each the nearest other UAV on its channel
  // (lowest index on a tie), as a full scan finds it.
  const Swarm s = clusteredSwarm(1000, 0, 41);  // 20000 UAVs: 17000 on one channel, 3000 on the other
  const auto n = static_cast<std::size_t>(s.uavs.rows());
  std::vector<int> channel(n);
  for (std::size_t i = 0; i < n; ++i) channel[i] = i % 20 < 17 ? 0 : 1;
  std::vector<Index> one;
  std::vector<Index> two;
  omp_set_num_threads(1);
  findReceivers(s.uavs, channel, one);
  omp_set_num_threads(2);
  findReceivers(s.uavs, channel, two);
  EXPECT_EQ(one, two);
  for (std::size_t i = 0; i < n; i += 37) {
    Index best = kNoIndex;
    double bestD2 = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || channel[j] != channel[i]) continue;
      const double d2 =
          (s.uavs.row(static_cast<Eigen::Index>(i)) - s.uavs.row(static_cast<Eigen::Index>(j))).squaredNorm();
      if (d2 < bestD2) {
        bestD2 = d2;
        best = static_cast<Index>(j);
      }
    }
    EXPECT_EQ(one[i], best) << "UAV " << i;
  }
}

TEST(InterferenceTree, AutoIsExactBelowTheThreshold) {
  ChannelParams p;
  p.interference = config::Interference::kAuto;
  EXPECT_FALSE(p.useTree(100));
  EXPECT_FALSE(p.useTree(4999));
  EXPECT_TRUE(p.useTree(5000));
  const Swarm s = randomSwarm(100, 5, 3);
  ChannelParams exact;
  EXPECT_FALSE(evaluate(s, p).tree);
  const LinkState a = evaluate(s, p);
  const LinkState b = evaluate(s, exact);
  EXPECT_EQ(std::memcmp(a.interferenceUav.data(), b.interferenceUav.data(), 100 * sizeof(double)), 0);
}
