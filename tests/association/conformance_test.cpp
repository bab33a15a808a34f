// Conformance: every registered clusterer setting returns M non-empty groups,
// a label for every UAV, finite centres, and the same result for the same seed.
#include "support.hpp"

#include "swarmtrack/association/comparison.hpp"

#include <gtest/gtest.h>

#include <set>

namespace swarmtrack {
namespace {

std::vector<std::pair<std::string, Points>> datasets() {
  Rng rng(99);
  std::vector<std::pair<std::string, Points>> sets;
  sets.emplace_back("paper deployment", test::paperDeployment(0));
  sets.emplace_back("uniform", test::uniformPoints(80, 100.0, rng));
  sets.emplace_back("two blobs for five groups", test::blobs(2, 30, 0.5, 100.0, rng));
  sets.emplace_back("exactly M points", test::uniformPoints(5, 10.0, rng));
  Points duplicates = Points::Zero(12, 3);
  duplicates.row(11) << 1, 1, 1;
  sets.emplace_back("coincident points", duplicates);
  Points line = Points::Zero(30, 3);
  for (int i = 0; i < 30; ++i) line(i, 0) = i;  // every density ties
  sets.emplace_back("evenly spaced line", line);
  return sets;
}

TEST(Conformance, EveryClustererReturnsMNonEmptyGroups) {
  const auto settings = table3Settings(config::AssociationConfig{});
  ASSERT_EQ(settings.size(), 5u);
  for (const auto& setting : settings) {
    const auto clusterer = makeClusterer(setting.config);
    EXPECT_EQ(clusterer->name(), setting.config.clusterer);
    for (const auto& [name, points] : datasets()) {
      for (int groups : {1, 2, 5}) {
        SCOPED_TRACE(setting.label + " on " + name + ", M = " + std::to_string(groups));
        Rng rng = Rng::stream(4, 0, "association");
        Rng same = rng;
        const Clustering a = clusterer->cluster(points, groups, rng);
        const Clustering b = clusterer->cluster(points, groups, same);
        ASSERT_EQ(a.labels.size(), static_cast<std::size_t>(points.rows()));
        std::set<int> used(a.labels.begin(), a.labels.end());
        EXPECT_EQ(used.size(), static_cast<std::size_t>(groups));
        EXPECT_GE(*used.begin(), 0);
        EXPECT_LT(*used.rbegin(), groups);
        EXPECT_EQ(a.centres.rows(), groups);
        EXPECT_TRUE(a.centres.allFinite());
        EXPECT_GE(a.iterations, 1);
        EXPECT_EQ(a.labels, b.labels) << "deterministic for the same stream";
        EXPECT_EQ(a.centres, b.centres);
        EXPECT_EQ(a.iterations, b.iterations);
      }
    }
  }
}

TEST(Conformance, RegistryListsEveryVariant) {
  std::set<std::string> names;
  for (const auto& entry : clustererRegistry().entries()) {
    names.emplace(entry.name);
    EXPECT_FALSE(entry.description.empty());
    EXPECT_EQ(clustererRegistry().make(entry.name, config::AssociationConfig{})->name(), entry.name);
  }
  EXPECT_EQ(names, (std::set<std::string>{"ceta", "kmeans", "fcm"}));
  // The reader refuses an unknown name; past it, an unknown name is a bug.
  EXPECT_THROW((void)config::loadString<config::AssociationConfig>("clusterer: dbscan"), config::ConfigError);
  EXPECT_THROW((void)clustererRegistry().make("dbscan", config::AssociationConfig{}), InternalError);
}

TEST(Conformance, ComparisonIsDeterministic) {
  const Scenario scenario{config::ScenarioConfig{}};
  const auto settings = table3Settings(scenario.config.association);
  const ComparisonRun a = compareClusterers(scenario.config.world, settings, 7, 3);
  const ComparisonRun b = compareClusterers(scenario.config.world, settings, 7, 3);
  const ComparisonRun other = compareClusterers(scenario.config.world, settings, 7, 4);
  EXPECT_EQ(a.uavs, b.uavs);
  EXPECT_NE(a.uavs, other.uavs);
  for (std::size_t m = 0; m < settings.size(); ++m) {
    EXPECT_EQ(a.partitions[m].labels, b.partitions[m].labels);
    EXPECT_EQ(a.scores[m].sse, b.scores[m].sse);
    EXPECT_EQ(a.scores[m].silhouette, b.scores[m].silhouette);
  }
}

}  // namespace
}  // namespace swarmtrack
