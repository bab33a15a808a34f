// SSE (eq. 35), silhouette (eq. 36) and the Table III calibration.
#include "support.hpp"

#include "swarmtrack/association/comparison.hpp"
#include "swarmtrack/association/metrics.hpp"
#include "swarmtrack/core/check.hpp"

#include <gtest/gtest.h>

namespace swarmtrack {
namespace {

TEST(Metrics, SseByHand) {
  Points p(4, 3);
  p << 0, 0, 0, 2, 0, 0, 10, 0, 0, 10, 4, 0;
  // Group 0 centroid (1,0,0): 1 + 1; group 1 centroid (10,2,0): 4 + 4.
  EXPECT_DOUBLE_EQ(sumSquaredErrors(p, {0, 0, 1, 1}, 2), 10.0);
  // One group: centroid (5.5, 1, 0): 31.25 + 13.25 + 21.25 + 29.25.
  EXPECT_DOUBLE_EQ(sumSquaredErrors(p, {0, 0, 0, 0}, 1), 95.0);
}

TEST(Metrics, SilhouetteByHand) {
  Points p = Points::Zero(5, 3);
  p.col(0) << 0, 1, 10, 11, 30;
  const std::vector<int> labels{0, 0, 1, 1, 2};
  const std::vector<double> s = silhouetteSamples(p, labels, 3);
  // Point 0: a = 1, b = mean(10, 11) = 10.5; point 4 is alone: s = 0.
  EXPECT_DOUBLE_EQ(s[0], (10.5 - 1.0) / 10.5);
  EXPECT_DOUBLE_EQ(s[4], 0.0);
  // Point 3: a = 1, b = min(mean(11, 10) = 10.5, 19) = 10.5.
  EXPECT_DOUBLE_EQ(s[3], (10.5 - 1.0) / 10.5);
  EXPECT_THROW(silhouetteScore(p, {0, 0, 0, 0, 0}, 1), InternalError);
  EXPECT_THROW(silhouetteScore(p, {0, 1, 2, 3, 4}, 5), InternalError);
}

TEST(Metrics, KmeansCalibrationOfTheDefaultDeployment) {
  // SPEC §1: the clustered deployment is calibrated so that k-means++ gives the
  // paper's Table III k-means row (SSE 9.5229e3, SC 0.5711). 200 deployments:
  // the standard error of the mean SSE is about 1.5 %, so 10 % is a wide bound.
  const Scenario scenario{config::ScenarioConfig{}};
  auto settings = table3Settings(scenario.config.association);
  settings.erase(settings.begin(), settings.begin() + 2);
  settings.resize(1);
  ASSERT_EQ(settings[0].label, "kmeans (kmeans++)");
  double sse = 0.0;
  double sc = 0.0;
  const int runs = 200;
  for (int run = 0; run < runs; ++run) {
    const ComparisonRun r = compareClusterers(scenario.config.world, settings, 1, static_cast<std::uint64_t>(run));
    sse += r.scores[0].sse / runs;
    sc += r.scores[0].silhouette / runs;
  }
  EXPECT_NEAR(sse, 9.5229e3, 0.10 * 9.5229e3);
  EXPECT_NEAR(sc, 0.5711, 0.10 * 0.5711);
}

}  // namespace
}  // namespace swarmtrack
