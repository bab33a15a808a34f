// CETA (Algorithm 1): d_c, rho, delta, tie rules, blob recovery.
#include "support.hpp"

#include "swarmtrack/association/ceta.hpp"
#include "swarmtrack/core/check.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace swarmtrack {
namespace {

config::CetaConfig cetaConfig(TieRule ties, double quantile = 0.02) {
  config::CetaConfig c;
  c.ties = ties;
  c.dc_quantile = quantile;
  return c;
}

TEST(Ceta, CutoffIsTheRankedPairwiseDistance) {
  // Points on a line at 0, 1, 3, 6, 10: pairwise distances sorted
  // 1 2 3 3 4 5 6 7 9 10 (P = 10); d_c = the k-th with k = max(1, round(qP)).
  Points p = Points::Zero(5, 3);
  p.col(0) << 0, 1, 3, 6, 10;
  Rng rng(1);
  EXPECT_DOUBLE_EQ(cutoffDistance(p, 0.02, 3000, 1000, rng), 1.0);  // round(0.2) = 0 -> k = 1
  EXPECT_DOUBLE_EQ(cutoffDistance(p, 0.2, 3000, 1000, rng), 2.0);
  EXPECT_DOUBLE_EQ(cutoffDistance(p, 0.3, 3000, 1000, rng), 3.0);
  EXPECT_DOUBLE_EQ(cutoffDistance(p, 0.4, 3000, 1000, rng), 3.0);
  EXPECT_DOUBLE_EQ(cutoffDistance(p, 0.5, 3000, 1000, rng), 4.0);
  EXPECT_DOUBLE_EQ(cutoffDistance(p, 0.94, 3000, 1000, rng), 9.0);
  EXPECT_DOUBLE_EQ(cutoffDistance(p, 1.0, 3000, 1000, rng), 10.0);
}

TEST(Ceta, RhoCountsStrictlyCloserThanCutoff) {
  Points p = Points::Zero(5, 3);
  p.col(0) << 0, 1, 3, 6, 10;
  const DensityPeaks peaks = densityPeaks(p, 3.0, TieRule::kIndex);
  // Distances < 3: (0,1)=1, (1,3)=2; the pairs at exactly 3 do not count (eq. 2).
  EXPECT_EQ(peaks.rho, (std::vector<int>{1, 2, 1, 0, 0}));
}

double pairDistance(const Points& p, Eigen::Index i, Eigen::Index j) {
  const double dx = p(i, 0) - p(j, 0);
  const double dy = p(i, 1) - p(j, 1);
  const double dz = p(i, 2) - p(j, 2);
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

TEST(Ceta, SampledCutoffRankWithinStatedError) {
  // N above the exact limit: the sampled d_c's rank in the full distribution
  // must be within 5 standard deviations sqrt(q(1-q)/S) of q.
  Rng rng(7);
  const Points p = test::uniformPoints(4000, 100.0, rng);
  const double q = 0.02;
  const int samples = 200000;
  const double sd = std::sqrt(q * (1 - q) / samples);
  for (int trial = 0; trial < 2; ++trial) {
    const double dc = cutoffDistance(p, q, 3000, samples, rng);
    std::size_t below = 0;
    std::size_t pairs = 0;
    for (Eigen::Index i = 0; i < p.rows(); ++i) {
      for (Eigen::Index j = i + 1; j < p.rows(); ++j, ++pairs) {
        if (pairDistance(p, i, j) <= dc) ++below;
      }
    }
    const double rank = static_cast<double>(below) / static_cast<double>(pairs);
    EXPECT_NEAR(rank, q, 5 * sd) << "trial " << trial;
  }
  // The exact path at the same N gives the exact rank.
  Rng unused(0);
  const double exact = cutoffDistance(p, q, 5000, samples, unused);
  std::size_t below = 0;
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    for (Eigen::Index j = i + 1; j < p.rows(); ++j) below += pairDistance(p, i, j) <= exact ? 1 : 0;
  }
  EXPECT_EQ(below, static_cast<std::size_t>(std::llround(q * 4000.0 * 3999.0 / 2.0)));
}

TEST(Ceta, DensestPointDeltaIsItsMaximumDistance) {
  Rng rng(3);
  const Points p = test::blobs(3, 30, 2.0, 25.0, rng);
  for (TieRule ties : {TieRule::kIndex, TieRule::kStrict}) {
    const DensityPeaks peaks = densityPeaks(p, 2.0, ties);
    const int top = *std::max_element(peaks.rho.begin(), peaks.rho.end());
    bool first = true;
    for (Eigen::Index i = 0; i < p.rows(); ++i) {
      if (peaks.rho[static_cast<std::size_t>(i)] != top) continue;
      const double maxDistance = (p.rowwise() - p.row(i)).rowwise().norm().maxCoeff();
      // index rule: only the first top-density point has no denser point; strict: all of them.
      if (first || ties == TieRule::kStrict) {
        EXPECT_DOUBLE_EQ(peaks.delta[static_cast<std::size_t>(i)], maxDistance);
      } else {
        EXPECT_LT(peaks.delta[static_cast<std::size_t>(i)], maxDistance);
      }
      first = false;
    }
  }
}

TEST(Ceta, DeltaIsDistanceToNearestDenserPoint) {
  // Brute-force restatement of eq. (3) with both tie rules.
  Rng rng(9);
  const Points p = test::uniformPoints(150, 10.0, rng);
  for (TieRule ties : {TieRule::kIndex, TieRule::kStrict}) {
    const DensityPeaks peaks = densityPeaks(p, 1.5, ties);
    for (Eigen::Index i = 0; i < p.rows(); ++i) {
      double best = std::numeric_limits<double>::infinity();
      double far = 0.0;
      for (Eigen::Index j = 0; j < p.rows(); ++j) {
        if (j == i) continue;
        const double d = (p.row(i) - p.row(j)).norm();
        far = std::max(far, d);
        const int ri = peaks.rho[static_cast<std::size_t>(i)];
        const int rj = peaks.rho[static_cast<std::size_t>(j)];
        const bool denser = rj > ri || (ties == TieRule::kIndex && rj == ri && j < i);
        if (denser) best = std::min(best, d);
      }
      const double expected = std::isfinite(best) ? best : far;
      EXPECT_NEAR(peaks.delta[static_cast<std::size_t>(i)], expected, 1e-12 * expected) << "point " << i;
      EXPECT_DOUBLE_EQ(peaks.eta[static_cast<std::size_t>(i)],
                       peaks.rho[static_cast<std::size_t>(i)] * peaks.delta[static_cast<std::size_t>(i)]);
    }
  }
}

TEST(Ceta, KnnCutoffWithEveryUavIsTheExactQuantile) {
  // samples >= N: the ordered pairs (i, j != i) are every pair twice, so the
  // rank round(k N) among them is the exact rule's rank round(q P) for
  // q = k / (N - 1) (N = 400, k = 3: rank 1200 = round(q * 79800 * 2 / 2)).
  Rng rng(3);
  const Points p = test::blobs(20, 20, 2.0, 30.0, rng);
  const double k = 3.0;
  Rng unused(0);
  const double knn = knnCutoffDistance(p, k, 1000, unused);
  // Ordered rank 1200 = unordered rank 600, q = 600 / 79800.
  const double exact = cutoffDistance(p, 600.0 / 79800.0, 3000, 1000, unused);
  EXPECT_DOUBLE_EQ(knn, exact);
}

TEST(Ceta, KnnCutoffGivesTheRequestedMeanNeighbourCount) {
  // Sampled: the mean rho is k within sampling error, whatever N, while the
  // 2 % quantile's mean rho grows as 0.02 (N - 1).
  Rng rng(5);
  const Points p = test::blobs(300, 20, 2.0, 40.0, rng);  // N = 6000, the large scenarios' groups of 20
  for (double k : {2.0, 8.0}) {
    const double dc = knnCutoffDistance(p, k, 4096, rng);
    const DensityPeaks peaks = densityPeaks(p, dc, TieRule::kIndex);
    const double mean = std::accumulate(peaks.rho.begin(), peaks.rho.end(), 0.0) / static_cast<double>(p.rows());
    EXPECT_NEAR(mean, k, 0.15 * k) << "k " << k;
  }
  config::CetaConfig c;
  EXPECT_FALSE(usesKnnCutoff(c, 4999));
  EXPECT_TRUE(usesKnnCutoff(c, 5000));
  c.density = config::CetaDensity::kExact;
  EXPECT_FALSE(usesKnnCutoff(c, 1000000));
  c.density = config::CetaDensity::kKnn;
  EXPECT_TRUE(usesKnnCutoff(c, 10));
}

TEST(Ceta, KnnCutoffRecoversTheGroupsOfALargeSwarm) {
  // 400 groups of 20 at the large scenarios' spacing: knn's density peaks
  // are the groups, one centre each (the exact 2 % rule's d_c spans groups).
  Rng rng(9);
  const int groups = 400;
  const Points p = test::blobs(groups, 20, 2.0, 60.0, rng);
  config::CetaConfig c;
  c.density = config::CetaDensity::kKnn;
  const CetaClusterer ceta(c);
  Rng clusterRng(1);
  const Clustering result = ceta.cluster(p, groups, clusterRng);
  int pure = 0;
  for (int g = 0; g < groups; ++g) {
    const int label = result.labels[static_cast<std::size_t>(g * 20)];
    bool same = true;
    for (int u = 1; u < 20; ++u) same = same && result.labels[static_cast<std::size_t>(g * 20 + u)] == label;
    pure += same ? 1 : 0;
  }
  EXPECT_GE(pure, groups * 95 / 100);
}

TEST(Ceta, CellListEqualsBruteForce) {
  Rng rng(21);
  std::vector<Points> sets;
  sets.push_back(test::uniformPoints(2500, 50.0, rng));
  sets.push_back(test::blobs(5, 600, 3.0, 40.0, rng));
  Points flat = test::uniformPoints(1500, 30.0, rng);
  flat.col(2).setConstant(40.0);  // a plane: one cell thick
  sets.push_back(flat);
  // Many small far-apart groups (the large scenarios' layout): one local
  // maximum per group whose nearest denser point lies several cells away.
  sets.push_back(test::blobs(200, 10, 1.0, 60.0, rng));
  for (std::size_t s = 0; s < sets.size(); ++s) {
    Rng quantileRng(1);
    const double dc = cutoffDistance(sets[s], 0.02, 3000, 200000, quantileRng);
    for (TieRule ties : {TieRule::kIndex, TieRule::kStrict}) {
      const DensityPeaks brute = densityPeaks(sets[s], dc, ties, PeakSearch::kBruteForce);
      const DensityPeaks cells = densityPeaks(sets[s], dc, ties, PeakSearch::kCellList);
      EXPECT_EQ(brute.rho, cells.rho) << "set " << s;
      EXPECT_EQ(brute.delta, cells.delta) << "set " << s;
    }
  }
}

TEST(Ceta, RecoversWellSeparatedBlobsInAnyOrder) {
  Rng rng(4);
  const CetaClusterer ceta(cetaConfig(TieRule::kIndex));
  for (int trial = 0; trial < 5; ++trial) {
    const Points p = test::blobs(5, 30, 1.0, 40.0, rng);
    std::vector<int> truth(150);
    for (int i = 0; i < 150; ++i) truth[static_cast<std::size_t>(i)] = i / 30;
    Rng unused(0);
    const Clustering result = ceta.cluster(p, 5, unused);
    EXPECT_TRUE(test::samePartition(result.labels, truth)) << "trial " << trial;
    EXPECT_EQ(result.iterations, 1);
    // Shuffle the rows: the same partition, up to relabelling.
    std::vector<int> order(150);
    std::iota(order.begin(), order.end(), 0);
    for (std::size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[rng.uniformIndex(i + 1)]);
    Points shuffled(150, 3);
    std::vector<int> shuffledTruth(150);
    for (int i = 0; i < 150; ++i) {
      shuffled.row(i) = p.row(order[static_cast<std::size_t>(i)]);
      shuffledTruth[static_cast<std::size_t>(i)] = truth[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
    }
    const Clustering again = ceta.cluster(shuffled, 5, unused);
    EXPECT_TRUE(test::samePartition(again.labels, shuffledTruth)) << "trial " << trial;
  }
}

// Group A: two cores p1 = (0,0,0), p2 = (0.875,0,0), each with 4 satellites at
// 0.5 in +-y, +-z (all coordinates dyadic, so every distance is exact).
// Group B, 50 m away: core q with 3 satellites. With d_c = sqrt(0.5) (the
// satellite-satellite distance) rho(p1) = rho(p2) = 4 > rho(q) = 3 > rho(satellite) = 1.
Points tiedGroups() {
  std::vector<Eigen::RowVector3d> rows;
  for (double cx : {0.0, 0.875}) {
    rows.emplace_back(cx, 0, 0);
    rows.emplace_back(cx, 0.5, 0);
    rows.emplace_back(cx, -0.5, 0);
    rows.emplace_back(cx, 0, 0.5);
    rows.emplace_back(cx, 0, -0.5);
  }
  rows.emplace_back(50, 0, 0);
  rows.emplace_back(50, 0.5, 0);
  rows.emplace_back(50, -0.5, 0);
  rows.emplace_back(50, 0, 0.5);
  Points p(static_cast<Eigen::Index>(rows.size()), 3);
  for (std::size_t i = 0; i < rows.size(); ++i) p.row(static_cast<Eigen::Index>(i)) = rows[i];
  return p;
}

TEST(Ceta, StrictTiesPutTwoCentresInOneGroupIndexDoesNot) {
  const Points p = tiedGroups();  // 14 points, 91 pairs
  // Sorted distances: 11 at 0.5, then 10 at sqrt(0.5); quantile 0.18 -> k = 16.
  Rng rng(0);
  const double dc = cutoffDistance(p, 0.18, 3000, 1000, rng);
  EXPECT_DOUBLE_EQ(dc, std::sqrt(0.5));
  const DensityPeaks peaks = densityPeaks(p, dc, TieRule::kStrict);
  EXPECT_EQ(peaks.rho[0], 4);
  EXPECT_EQ(peaks.rho[5], 4);
  EXPECT_EQ(peaks.rho[10], 3);
  EXPECT_EQ(peaks.rho[1], 1);

  std::vector<int> groupOf(14, 0);
  std::fill(groupOf.begin() + 10, groupOf.end(), 1);
  std::vector<int> centres;
  DensityPeaks unusedPeaks;
  const CetaClusterer strict(cetaConfig(TieRule::kStrict, 0.18));
  (void)strict.cluster(p, 2, rng, unusedPeaks, centres);
  EXPECT_EQ((std::vector<int>{0, 5}), centres) << "literal eq. (3): both tied cores become centres";
  EXPECT_EQ(groupOf[static_cast<std::size_t>(centres[0])], groupOf[static_cast<std::size_t>(centres[1])]);

  const CetaClusterer index(cetaConfig(TieRule::kIndex, 0.18));
  const Clustering split = index.cluster(p, 2, rng, unusedPeaks, centres);
  EXPECT_EQ((std::vector<int>{0, 10}), centres) << "index rule: p2 counts p1 as denser";
  EXPECT_TRUE(test::samePartition(split.labels, groupOf));
}

TEST(Ceta, RejectsBadGroupCounts) {
  const CetaClusterer ceta(cetaConfig(TieRule::kIndex));
  Rng rng(0);
  const Points p = Points::Random(4, 3);
  EXPECT_THROW((void)ceta.cluster(p, 0, rng), InternalError);
  EXPECT_THROW((void)ceta.cluster(p, 5, rng), InternalError);
  // An unknown tie rule never reaches the clusterer: the reader refuses it.
  EXPECT_THROW((void)config::loadString<config::CetaConfig>("ties: sometimes"), config::ConfigError);
}

}  // namespace
}  // namespace swarmtrack
