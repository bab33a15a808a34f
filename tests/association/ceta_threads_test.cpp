// The threaded parts of the association (knn d_c queries, rho and delta on
// the cell list, the KD-tree nearest-centre labels, the sparse matching's
// candidate lists) give the same bits on 1 and 2 threads, on a
// large-scenario deployment (N = 2e4, M = 1000).
#include "support.hpp"

#include "swarmtrack/association/ceta.hpp"
#include "swarmtrack/association/sparse_matching.hpp"
#include "swarmtrack/core/streams.hpp"
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/engine/scenario_config.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <string>

namespace swarmtrack {
namespace {

struct Outcome {
  double dc = 0.0;
  DensityPeaks peaks;
  Association association;
};

Outcome runOn(int threads, const WorldState& world, const config::AssociationConfig& config) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  Outcome out;
  Rng rng = Rng::stream(1, 0, streams::kAssociation);
  out.dc = cetaCutoff(config.ceta, world.uavs, rng);
  out.peaks = densityPeaks(world.uavs, out.dc, config.ceta.ties, PeakSearch::kCellList);
  // The sparse matching keeps its last candidate lists for equal inputs:
  // another search first, so that this run's lists are searched on `threads`.
  const Points elsewhere = world.targets.array() + 1.0;
  EXPECT_EQ(sparseMatching(elsewhere, world.targets).size(), static_cast<std::size_t>(world.targets.rows()));
  const auto clusterer = makeClusterer(config);
  Rng again = Rng::stream(1, 0, streams::kAssociation);
  out.association = associate(*clusterer, config, world.uavs, world.targets, again);
  omp_set_num_threads(before);
  return out;
}

TEST(CetaThreads, OneAndTwoThreadsGiveTheSameBits) {
  config::ScenarioConfig cfg = config::loadScenario(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/large-1e4.yaml");
  cfg.world.uavs = 20000;
  const Scenario scenario(cfg);
  const WorldState world = makeInitialState(scenario, 1, 0);
  ASSERT_EQ(world.targets.rows(), 1000);
  ASSERT_TRUE(usesKnnCutoff(scenario.config.association.ceta, world.uavs.rows()));
  const Outcome one = runOn(1, world, scenario.config.association);
  const Outcome two = runOn(2, world, scenario.config.association);
  EXPECT_EQ(one.dc, two.dc);
  EXPECT_EQ(one.peaks.rho, two.peaks.rho);
  EXPECT_EQ(one.peaks.delta, two.peaks.delta);
  EXPECT_EQ(one.association.subswarm, two.association.subswarm);
  EXPECT_EQ(one.association.targetOfSubswarm, two.association.targetOfSubswarm);
  // And the cell list is still the brute force's rho and delta at this d_c.
  const DensityPeaks brute =
      densityPeaks(world.uavs.topRows(3000), one.dc, scenario.config.association.ceta.ties, PeakSearch::kBruteForce);
  const int before = omp_get_max_threads();
  omp_set_num_threads(2);
  const DensityPeaks cells =
      densityPeaks(world.uavs.topRows(3000), one.dc, scenario.config.association.ceta.ties, PeakSearch::kCellList);
  omp_set_num_threads(before);
  EXPECT_EQ(brute.rho, cells.rho);
  EXPECT_EQ(brute.delta, cells.delta);
}

}  // namespace
}  // namespace swarmtrack
