// CETA's knn cutoff (density: knn, the large-N default) against the exact
// 2 % quantile on the large-1e4 deployment: clusters found, agreement with
// the launch groups and with each other (docs/model.md §2, Large swarms).
#include "support.hpp"

#include "swarmtrack/association/ceta.hpp"
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/engine/scenario_config.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <utility>

namespace swarmtrack {
namespace {

// Adjusted Rand index of two labelings (Hubert and Arabie), from the sparse contingency table.
double adjustedRand(const std::vector<int>& a, const std::vector<int>& b) {
  std::map<std::pair<int, int>, double> both;
  std::map<int, double> rows;
  std::map<int, double> cols;
  for (std::size_t i = 0; i < a.size(); ++i) {
    both[{a[i], b[i]}] += 1.0;
    rows[a[i]] += 1.0;
    cols[b[i]] += 1.0;
  }
  const auto pairs = [](double x) { return 0.5 * x * (x - 1.0); };
  double index = 0.0;
  double sumRows = 0.0;
  double sumCols = 0.0;
  for (const auto& [key, count] : both) index += pairs(count);
  for (const auto& [key, count] : rows) sumRows += pairs(count);
  for (const auto& [key, count] : cols) sumCols += pairs(count);
  const double expected = sumRows * sumCols / pairs(static_cast<double>(a.size()));
  return (index - expected) / (0.5 * (sumRows + sumCols) - expected);
}

// Launch groups that got exactly one centre UAV.
int groupsWithOneCentre(const std::vector<int>& centreUavs, int groups, int perGroup) {
  std::vector<int> centres(static_cast<std::size_t>(groups), 0);
  for (int u : centreUavs) ++centres[static_cast<std::size_t>(u / perGroup)];
  return static_cast<int>(std::count(centres.begin(), centres.end(), 1));
}

struct Outcome {
  double dc = 0.0;
  double meanRho = 0.0;
  int oneCentre = 0;
  double randVsTruth = 0.0;
  std::vector<int> labels;
};

Outcome clusterWith(const Points& uavs, int groups, config::CetaDensity density, const std::vector<int>& truth) {
  config::CetaConfig c;
  c.density = density;
  const CetaClusterer ceta(c);
  Rng rng(1);
  DensityPeaks peaks;
  std::vector<int> centreUavs;
  Outcome out;
  out.labels = ceta.cluster(uavs, groups, rng, peaks, centreUavs).labels;
  out.dc = peaks.dc;
  double rho = 0.0;
  for (int r : peaks.rho) rho += r;
  out.meanRho = rho / static_cast<double>(uavs.rows());
  out.oneCentre = groupsWithOneCentre(centreUavs, groups, static_cast<int>(uavs.rows()) / groups);
  out.randVsTruth = adjustedRand(out.labels, truth);
  return out;
}

TEST(CetaKnn, DividesTheLaunchGroupsAtLeastAsWellAsTheExactQuantile) {
  const config::ScenarioConfig cfg =
      config::loadScenario(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/large-1e4.yaml");
  const Scenario scenario(cfg);
  const int groups = scenario.targetCount();
  for (std::uint64_t run = 0; run < 3; ++run) {
    const Points uavs = makeInitialState(scenario, 1, run).uavs;
    const int perGroup = static_cast<int>(uavs.rows()) / groups;
    std::vector<int> truth(static_cast<std::size_t>(uavs.rows()));
    for (std::size_t i = 0; i < truth.size(); ++i) truth[i] = static_cast<int>(i) / perGroup;
    const Outcome exact = clusterWith(uavs, groups, config::CetaDensity::kExact, truth);
    const Outcome knn = clusterWith(uavs, groups, config::CetaDensity::kKnn, truth);
    const double between = adjustedRand(exact.labels, knn.labels);
    std::cout << "run " << run << " N " << uavs.rows() << " M " << groups << ": exact d_c " << exact.dc << " mean rho "
              << exact.meanRho << " groups with one centre " << exact.oneCentre << " ARI(truth) " << exact.randVsTruth
              << " | knn d_c " << knn.dc << " mean rho " << knn.meanRho << " groups with one centre " << knn.oneCentre
              << " ARI(truth) " << knn.randVsTruth << " | ARI(exact, knn) " << between << "\n";
    // The knn rule's mean rho is its k; the exact rule's grows as 0.02 (N - 1).
    EXPECT_NEAR(knn.meanRho, cfg.association.ceta.knn_neighbours, 0.5);
    EXPECT_GT(exact.meanRho, 20.0 * knn.meanRho);
    // As good a division of the launch groups as the exact rule's, or better.
    EXPECT_GE(knn.randVsTruth, exact.randVsTruth - 0.02) << "run " << run;
    EXPECT_GE(knn.oneCentre, exact.oneCentre - groups / 50) << "run " << run;
  }
}

}  // namespace
}  // namespace swarmtrack
