// k-means and FCM baselines: monotone objectives, memberships, empty clusters.
#include "support.hpp"

#include "swarmtrack/association/fcm.hpp"
#include "swarmtrack/association/kmeans.hpp"
#include "swarmtrack/association/metrics.hpp"

#include <gtest/gtest.h>

namespace swarmtrack {
namespace {

TEST(Kmeans, ObjectiveNeverIncreases) {
  Rng rng(12);
  int multiStep = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Points p =
        trial % 2 == 0 ? test::uniformPoints(200, 50.0, rng) : test::paperDeployment(static_cast<std::uint64_t>(trial));
    const int groups = 2 + trial % 6;
    const Points start =
        trial % 3 == 0 ? randomCentres(p, groups, rng) : kmeansPlusPlusCentres(p, groups, rng, 1 + trial % 3);
    const LloydResult result = lloyd(p, start, 1000);
    ASSERT_TRUE(result.converged);
    for (std::size_t k = 1; k < result.objective.size(); ++k) {
      EXPECT_LE(result.objective[k], result.objective[k - 1] * (1.0 + 1e-12)) << "trial " << trial << " step " << k;
    }
    if (result.objective.size() > 3) ++multiStep;
    // At convergence the objective is the SSE of the final partition (centres = means).
    EXPECT_NEAR(result.objective.back(), sumSquaredErrors(p, result.clustering.labels, groups),
                1e-9 * result.objective.back());
  }
  EXPECT_GT(multiStep, 10) << "most cases should take several iterations";
}

TEST(Kmeans, EmptyClusterIsRelocated) {
  // Two tight pairs; a third initial centre far away gets no points at first.
  Points p(4, 3);
  p << 0, 0, 0, 1, 0, 0, 10, 0, 0, 11, 0, 0;
  Points start(3, 3);
  start << 0.5, 0, 0, 10.5, 0, 0, 1000, 0, 0;
  const LloydResult result = lloyd(p, start, 100);
  EXPECT_TRUE(result.converged);
  std::vector<int> sizes(3, 0);
  for (int label : result.clustering.labels) ++sizes[static_cast<std::size_t>(label)];
  EXPECT_EQ(std::count(sizes.begin(), sizes.end(), 0), 0);
}

TEST(Kmeans, PlusPlusSeedsAreDistinctPoints) {
  Rng rng(2);
  const Points p = test::paperDeployment(3);
  for (int trials : {0, 1, 5}) {
    const Points centres = kmeansPlusPlusCentres(p, 5, rng, trials);
    for (Eigen::Index c = 0; c < 5; ++c) {
      const Eigen::Index matches = ((p.rowwise() - centres.row(c)).rowwise().squaredNorm().array() == 0.0).count();
      EXPECT_EQ(matches, 1);
      for (Eigen::Index d = 0; d < c; ++d) EXPECT_GT((centres.row(c) - centres.row(d)).norm(), 0.0);
    }
  }
}

TEST(Kmeans, GreedySeedingLowersTheSeedPotential) {
  // Statistical: over 300 deployments the greedy seeds' potential sum D^2 is
  // lower on average than the plain seeds' (both from the same streams).
  double plain = 0.0;
  double greedy = 0.0;
  for (std::uint64_t run = 0; run < 300; ++run) {
    const Points p = test::paperDeployment(run);
    auto potential = [&p](const Points& c) {
      double total = 0.0;
      for (Eigen::Index i = 0; i < p.rows(); ++i) total += (c.rowwise() - p.row(i)).rowwise().squaredNorm().minCoeff();
      return total;
    };
    Rng a = Rng::stream(9, run, "seeds");
    Rng b = a;
    plain += potential(kmeansPlusPlusCentres(p, 5, a, 1));
    greedy += potential(kmeansPlusPlusCentres(p, 5, b, 0));
  }
  EXPECT_LT(greedy, 0.9 * plain);
}

TEST(Fcm, MembershipsSumToOneAndObjectiveDecreases) {
  Rng rng(8);
  for (int trial = 0; trial < 10; ++trial) {
    const Points p =
        trial % 2 == 0 ? test::paperDeployment(static_cast<std::uint64_t>(trial)) : test::uniformPoints(120, 20.0, rng);
    const int groups = 2 + trial % 5;
    const double fuzzifier = trial < 7 ? 2.0 : 1.5 + 0.5 * (trial - 7);
    const FuzzyResult result =
        fuzzyCmeans(p, randomMemberships(static_cast<int>(p.rows()), groups, rng), fuzzifier, 1e-5, 1000);
    EXPECT_TRUE(result.converged);
    EXPECT_GT(result.iterations, 1);
    for (Eigen::Index i = 0; i < p.rows(); ++i) {
      EXPECT_NEAR(result.memberships.row(i).sum(), 1.0, 1e-12);
      EXPECT_GE(result.memberships.row(i).minCoeff(), 0.0);
      EXPECT_LE(result.memberships.row(i).maxCoeff(), 1.0);
    }
    for (std::size_t k = 1; k < result.objective.size(); ++k) {
      EXPECT_LE(result.objective[k], result.objective[k - 1] * (1.0 + 1e-12)) << "trial " << trial;
    }
  }
}

TEST(Fcm, PointOnACentreBelongsToIt) {
  Points p(3, 3);
  p << 0, 0, 0, 2, 0, 0, 4, 0, 0;
  Eigen::MatrixXd u(3, 2);
  u << 1, 0, 0, 1, 0, 1;  // one update puts centre 0 on point 0 and centre 1 at x = 3
  const FuzzyResult result = fuzzyCmeans(p, u, 2.0, 1e-12, 1);
  EXPECT_EQ(result.memberships(0, 0), 1.0);
  EXPECT_EQ(result.memberships(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(result.memberships(1, 0), 0.2);  // (1/2^2) / (1/2^2 + 1/1^2)
}

TEST(Fcm, HardLabelsFillEveryGroup) {
  Eigen::MatrixXd u(4, 3);
  u << 0.6, 0.1, 0.3, 0.7, 0.1, 0.2, 0.5, 0.2, 0.3, 0.4, 0.35, 0.25;
  std::vector<int> labels;
  EXPECT_EQ(hardLabels(u, labels), 2);
  // Argmax puts everyone in group 0; group 1 takes its strongest member (row 3), group 2 then row 0 (0.3, first).
  EXPECT_EQ(labels, (std::vector<int>{2, 0, 0, 1}));
}

}  // namespace
}  // namespace swarmtrack
