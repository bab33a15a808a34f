// Matching rules, associate() and the re-association trigger (SPEC §3).
#include "support.hpp"

#include "swarmtrack/association/clusterer.hpp"
#include "swarmtrack/association/matching.hpp"
#include "swarmtrack/core/check.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

namespace swarmtrack {
namespace {

// Brute force over all permutations: the optimal one-to-one cost.
double bruteForceOptimum(const Eigen::MatrixXd& cost) {
  std::vector<int> perm(static_cast<std::size_t>(cost.cols()));
  std::iota(perm.begin(), perm.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    double total = 0.0;
    for (Eigen::Index i = 0; i < cost.rows(); ++i) total += cost(i, perm[static_cast<std::size_t>(i)]);
    best = std::min(best, total);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST(Matching, HungarianIsOptimalOnSmallMatrices) {
  Rng rng(17);
  for (int m = 1; m <= 7; ++m) {
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::MatrixXd cost(m, m);
      for (Eigen::Index i = 0; i < cost.size(); ++i) cost.data()[i] = rng.uniform(0.0, 10.0);
      EXPECT_NEAR(hungarian(cost).cost, bruteForceOptimum(cost), 1e-9);
    }
  }
  EXPECT_THROW(hungarian(Eigen::MatrixXd::Zero(3, 2)), InternalError);
}

TEST(Matching, NearestRuleCanLeaveATargetUntracked) {
  // Two sub-swarms both nearest to target 0: the paper's literal rule.
  Points centroids(2, 3);
  centroids << 0, 0, 0, 1, 0, 0;
  Points targets(2, 3);
  targets << 0.5, 0, 0, 100, 0, 0;
  const Eigen::MatrixXd cost = distanceMatrix(centroids, targets);
  EXPECT_EQ(nearestColumns(cost).columnOfRow, (std::vector<int>{0, 0}));
  const std::vector<int> oneToOne = hungarian(cost).columnOfRow;
  EXPECT_NE(oneToOne[0], oneToOne[1]);
}

// Two sub-swarms at x = -10 and x = +10; targets at x = -50 and x = +50.
struct Crossing {
  Points uavs;
  Association association;
  Crossing() : uavs(6, 3) {
    uavs << -11, 0, 0, -10, 1, 0, -9, -1, 0, 9, 0, 0, 10, 1, 0, 11, -1, 0;
    association.subswarm = {0, 0, 0, 1, 1, 1};
    association.targetOfSubswarm = {0, 1};
    association.targetOfUav = {0, 0, 0, 1, 1, 1};
    association.centroids = centroidsOf(uavs, association.subswarm, 2);
  }
};

TEST(Trigger, FiresWhenCrossingTargetsMakeTheAssignmentNonOptimal) {
  const Crossing world;
  config::AssociationConfig config;
  // Target 0 flies from x = -50 to +50 and target 1 the other way, 1 m apart in y.
  int firstFire = -1;
  for (int step = 0; step <= 100; ++step) {
    const double x = -50.0 + step;
    Points targets(2, 3);
    targets << x, 0.5, 0, -x, -0.5, 0;
    const bool fired = reassociationNeeded(world.association, config, world.uavs, targets);
    const Eigen::MatrixXd cost = distanceMatrix(world.association.centroids, targets);
    const bool swapBetter = cost(0, 1) + cost(1, 0) < cost(0, 0) + cost(1, 1) - 1e-9;
    EXPECT_EQ(fired, swapBetter) << "step " << step;
    if (fired && firstFire < 0) firstFire = step;
  }
  EXPECT_EQ(firstFire, 51) << "fires once the targets have passed each other (x > 0)";
  // At the exact crossing (x = 0) both assignments cost the same: no trigger.
  Points tie(2, 3);
  tie << 0, 0.5, 0, 0, -0.5, 0;
  EXPECT_FALSE(reassociationNeeded(world.association, config, world.uavs, tie));
}

TEST(Trigger, SilentWhileTargetsMoveAway) {
  const Crossing world;
  config::AssociationConfig config;
  for (int step = 0; step < 200; ++step) {
    Points targets(2, 3);
    targets << -50.0 - step, 3.0 * step, 0, 50.0 + step, -2.0 * step, 5;
    EXPECT_FALSE(reassociationNeeded(world.association, config, world.uavs, targets)) << "step " << step;
  }
}

TEST(Trigger, NearestRuleUsesThePapersCriterion) {
  const Crossing world;
  config::AssociationConfig config;
  config.match = config::MatchRule::kNearest;
  Points targets(2, 3);
  targets << -50, 0, 0, 50, 0, 0;
  EXPECT_FALSE(reassociationNeeded(world.association, config, world.uavs, targets));
  // Target 1 moves next to sub-swarm 0: sub-swarm 0's target is no longer its nearest.
  targets << -50, 0, 0, -12, 5, 0;
  EXPECT_TRUE(reassociationNeeded(world.association, config, world.uavs, targets));
  // One-to-one: swapping costs 5.39 + 60 > 40 + 22.56, so the assignment stays optimal.
  config.match = config::MatchRule::kHungarian;
  EXPECT_FALSE(reassociationNeeded(world.association, config, world.uavs, targets));
}

TEST(Trigger, EveryStepAlwaysFires) {
  const Crossing world;
  config::AssociationConfig config;
  config.every_step = true;
  Points targets(2, 3);
  targets << -50, 0, 0, 50, 0, 0;
  EXPECT_TRUE(reassociationNeeded(world.association, config, world.uavs, targets));
}

TEST(Associate, MatchesSubswarmsToTargetsOneToOne) {
  Rng rng(1);
  const Points uavs = test::blobs(3, 20, 1.0, 50.0, rng);
  // Targets next to blob 2, blob 0, blob 1 (in that order).
  Points targets(3, 3);
  targets << 100, 50, 0, 0, 0, 5, 50, 25, 0;
  config::AssociationConfig config;
  const auto clusterer = makeClusterer(config);
  const Association a = associate(*clusterer, config, uavs, targets, rng);
  ASSERT_EQ(a.targetOfUav.size(), 60u);
  for (int i = 0; i < 60; ++i) {
    const int blob = i / 20;
    EXPECT_EQ(a.targetOfUav[static_cast<std::size_t>(i)], (blob + 1) % 3) << "uav " << i;
    EXPECT_EQ(a.targetOfUav[static_cast<std::size_t>(i)],
              a.targetOfSubswarm[static_cast<std::size_t>(a.subswarm[static_cast<std::size_t>(i)])]);
  }
  EXPECT_TRUE(a.centroids.isApprox(centroidsOf(uavs, a.subswarm, 3)));
  EXPECT_FALSE(reassociationNeeded(a, config, uavs, targets));
}

}  // namespace
}  // namespace swarmtrack
