// What a firing of the re-association trigger redoes (`association.refresh`):
// recluster (the paper) or rematch (the sub-swarms kept, only the matching
// redone), and the sparse matching's swap improvement it uses for many
// targets (docs/model.md §2, "Large swarms: what else scales").
#include "sanitizers.hpp"
#include "support.hpp"

#include "swarmtrack/association/clusterer.hpp"
#include "swarmtrack/association/matching.hpp"
#include "swarmtrack/association/sparse_matching.hpp"
#include "swarmtrack/engine/engine.hpp"
#include "swarmtrack/engine/scenario.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>
#include <string>

namespace swarmtrack {
namespace {

// `groups` sub-swarms of `size` UAVs each around random centres, matched to targets
// near those centres in a shuffled order (so the trigger has swaps to find).
struct Case {
  Points uavs;
  Points targets;
  Association current;
};

Case makeCase(int groups, int size, std::uint64_t seed) {
  Rng rng(seed);
  Case c;
  c.uavs.resize(groups * size, 3);
  c.targets.resize(groups, 3);
  c.current.subswarm.resize(static_cast<std::size_t>(groups * size));
  for (int m = 0; m < groups; ++m) {
    const Eigen::RowVector3d centre(rng.uniform(0.0, 2000.0), rng.uniform(0.0, 2000.0), rng.uniform(0.0, 100.0));
    for (int k = 0; k < size; ++k) {
      const int i = m * size + k;
      c.uavs.row(i) = centre + Eigen::RowVector3d(rng.normal(), rng.normal(), rng.normal()) * 5.0;
      c.current.subswarm[static_cast<std::size_t>(i)] = m;
    }
    c.targets.row(m) = centre + Eigen::RowVector3d(rng.normal(), rng.normal(), 0.0) * 3.0;
  }
  c.current.targetOfSubswarm.resize(static_cast<std::size_t>(groups));
  std::iota(c.current.targetOfSubswarm.begin(), c.current.targetOfSubswarm.end(), 0);
  // Swap the targets of a tenth of the sub-swarms' pairs.
  for (int m = 0; m + 1 < groups; m += 20) std::swap(c.current.targetOfSubswarm[m], c.current.targetOfSubswarm[m + 1]);
  c.current.targetOfUav.resize(c.current.subswarm.size());
  for (std::size_t i = 0; i < c.current.subswarm.size(); ++i) {
    c.current.targetOfUav[i] = c.current.targetOfSubswarm[static_cast<std::size_t>(c.current.subswarm[i])];
  }
  c.current.centroids = centroidsOf(c.uavs, c.current.subswarm, groups);
  return c;
}

double totalDistance(const Points& centroids, const Points& targets, const std::vector<int>& targetOf) {
  double total = 0.0;
  for (std::size_t m = 0; m < targetOf.size(); ++m) {
    total += (centroids.row(static_cast<Eigen::Index>(m)) - targets.row(targetOf[m])).norm();
  }
  return total;
}

TEST(AssociationRefresh, AutoReclustersBelowTheThresholdAndRematchesFromIt) {
  config::AssociationConfig config;
  EXPECT_FALSE(rematchesOnly(config, 100));
  EXPECT_FALSE(rematchesOnly(config, 4999));
  EXPECT_TRUE(rematchesOnly(config, 5000));
  config.refresh = config::Refresh::kRecluster;
  EXPECT_FALSE(rematchesOnly(config, 1000000));
  config.refresh = config::Refresh::kRematch;
  EXPECT_TRUE(rematchesOnly(config, 2));
}

TEST(AssociationRefresh, ReclusterIsAssociateAfresh) {
  const Case c = makeCase(300, 4, 3);
  config::AssociationConfig config;
  config.refresh = config::Refresh::kRecluster;
  const auto clusterer = makeClusterer(config);
  Rng a(7);
  Rng b(7);
  const Association fresh = associate(*clusterer, config, c.uavs, c.targets, a);
  const Association refreshed = refreshAssociation(c.current, *clusterer, config, c.uavs, c.targets, b);
  EXPECT_EQ(refreshed.subswarm, fresh.subswarm);
  EXPECT_EQ(refreshed.targetOfSubswarm, fresh.targetOfSubswarm);
  EXPECT_EQ(refreshed.targetOfUav, fresh.targetOfUav);
  EXPECT_EQ(a.uniformIndex(1u << 30), b.uniformIndex(1u << 30));  // the same draws
}

// M = 300 > kDenseMatchLimit: the sparse path, swaps from the current matching.
TEST(AssociationRefresh, SparseRematchKeepsTheSubswarmsAndSilencesTheTrigger) {
  const Case c = makeCase(300, 4, 5);
  ASSERT_GT(300, kDenseMatchLimit);
  config::AssociationConfig config;
  config.refresh = config::Refresh::kRematch;
  ASSERT_TRUE(reassociationNeeded(c.current, config, c.uavs, c.targets));
  const auto clusterer = makeClusterer(config);
  Rng rng(1);
  const Rng before = rng;
  const Association next = refreshAssociation(c.current, *clusterer, config, c.uavs, c.targets, rng);
  EXPECT_EQ(next.subswarm, c.current.subswarm);
  EXPECT_EQ(std::set<int>(next.targetOfSubswarm.begin(), next.targetOfSubswarm.end()).size(), 300u);  // one-to-one
  EXPECT_FALSE(reassociationNeeded(next, config, c.uavs, c.targets));
  EXPECT_LT(totalDistance(next.centroids, c.targets, next.targetOfSubswarm),
            totalDistance(next.centroids, c.targets, c.current.targetOfSubswarm));
  for (std::size_t i = 0; i < next.subswarm.size(); ++i) {
    EXPECT_EQ(next.targetOfUav[i], next.targetOfSubswarm[static_cast<std::size_t>(next.subswarm[i])]);
  }
  // The swaps start from the current matching: with targets 3 m from their
  // own groups, only the 15 exchanged pairs change target (30 sub-swarms).
  std::vector<int> expected = c.current.targetOfSubswarm;
  sparseImprove(next.centroids, c.targets, expected);
  EXPECT_EQ(next.targetOfSubswarm, expected);
  int changed = 0;
  for (std::size_t m = 0; m < 300; ++m) changed += next.targetOfSubswarm[m] != c.current.targetOfSubswarm[m] ? 1 : 0;
  EXPECT_EQ(changed, 30);
  Rng untouched = before;
  EXPECT_EQ(rng.uniformIndex(1u << 30), untouched.uniformIndex(1u << 30));  // rematch draws nothing
}

TEST(AssociationRefresh, DenseRematchIsTheHungarianOptimumOfTheKeptSubswarms) {
  const Case c = makeCase(40, 5, 9);
  config::AssociationConfig config;
  config.refresh = config::Refresh::kRematch;
  const auto clusterer = makeClusterer(config);
  Rng rng(1);
  const Association next = refreshAssociation(c.current, *clusterer, config, c.uavs, c.targets, rng);
  EXPECT_EQ(next.subswarm, c.current.subswarm);
  const Matching best = hungarian(distanceMatrix(next.centroids, c.targets));
  EXPECT_EQ(next.targetOfSubswarm, best.columnOfRow);
  EXPECT_FALSE(reassociationNeeded(next, config, c.uavs, c.targets));
}

TEST(AssociationRefresh, SparseImproveReachesNoImprovingSwap) {
  const Case c = makeCase(400, 1, 11);
  std::vector<int> targetOf = c.current.targetOfSubswarm;
  EXPECT_TRUE(sparseImprovable(c.current.centroids, c.targets, targetOf));
  EXPECT_TRUE(sparseImprove(c.current.centroids, c.targets, targetOf));
  EXPECT_FALSE(sparseImprovable(c.current.centroids, c.targets, targetOf));
  EXPECT_FALSE(sparseImprove(c.current.centroids, c.targets, targetOf));
}

// The engine takes the choice: with rematch the sub-swarms of the first
// association are those of every step, with recluster they are re-divided
// (every_step: the trigger fires after every step).
TEST(AssociationRefresh, EngineRunKeepsTheSubswarmsUnderRematch) {
  SKIP_UNDER_SANITIZERS("two 100-step engine runs: 0.6 s in Release, 39 s under ASan");
  config::ScenarioConfig cfg;
  cfg.world.uavs = 400;  // 20 groups at the paper's density
  cfg.world.scale.per_group = 20;
  cfg.time.max_steps = 100;
  cfg.association.every_step = true;
  std::vector<int> first;
  int changedSteps = 0;
  RunOptions options;
  options.recordTrajectories = false;
  options.onStep = [&](const StepView& view) {
    if (first.empty()) first = *view.subswarm;
    changedSteps += *view.subswarm != first ? 1 : 0;
  };
  cfg.association.refresh = config::Refresh::kRematch;
  const RunResult rematch = Engine{Scenario(cfg)}.run(options);
  EXPECT_EQ(rematch.summary.reassociations, 100);
  EXPECT_EQ(changedSteps, 0);
  first.clear();
  cfg.association.refresh = config::Refresh::kAuto;  // recluster at N = 400
  const RunResult recluster = Engine{Scenario(cfg)}.run(options);
  EXPECT_EQ(recluster.summary.reassociations, 100);
  EXPECT_GT(changedSteps, 0);
}

TEST(AssociationRefresh, TriggerIsCheckedEveryStepBelowTheThresholdAndEveryTenthFromIt) {
  config::AssociationConfig config;
  EXPECT_EQ(triggerInterval(config, 100), 1);
  EXPECT_EQ(triggerInterval(config, 4999), 1);
  EXPECT_EQ(triggerInterval(config, 5000), 10);
  EXPECT_TRUE(reassociationDue(config, 100, 3));
  EXPECT_TRUE(reassociationDue(config, 10000, 20));
  EXPECT_FALSE(reassociationDue(config, 10000, 21));
  config.check_every = 3;
  EXPECT_EQ(triggerInterval(config, 100), 3);
  EXPECT_EQ(triggerInterval(config, 1000000), 3);
  EXPECT_FALSE(reassociationDue(config, 100, 4));
  config.every_step = true;
  EXPECT_TRUE(reassociationDue(config, 100, 4));
}

// The paper's scenario with fast targets (20 m/s) re-associates within 300
// steps; checked every 7th step, it re-associates only on those steps.
TEST(AssociationRefresh, EngineChecksTheTriggerOnlyEveryCheckEverySteps) {
  SKIP_UNDER_SANITIZERS("three 300-step engine runs: 0.2 s in Release, 32 s under ASan");
  config::ScenarioConfig cfg = config::loadScenario(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/paper.yaml");
  cfg.world.target.speed = 20.0;
  cfg.time.max_steps = 300;
  RunOptions options;
  options.recordTrajectories = false;
  const RunResult everyStep = Engine{Scenario(cfg)}.run(options);
  cfg.association.check_every = 1;  // what auto is at N = 100
  const RunResult one = Engine{Scenario(cfg)}.run(options);
  EXPECT_GT(everyStep.summary.reassociations, 0);
  EXPECT_EQ(one.summary.reassociations, everyStep.summary.reassociations);
  EXPECT_EQ(one.summary.meanSinrDb, everyStep.summary.meanSinrDb);
  cfg.association.check_every = 7;
  const RunResult seventh = Engine{Scenario(cfg)}.run(options);
  EXPECT_GT(seventh.summary.reassociations, 0);
  for (const AssociationEvent& event : seventh.associations) {
    if (!event.initial) {
      EXPECT_EQ(event.step % 7, 0) << event.step;
    }
  }
}

}  // namespace
}  // namespace swarmtrack
