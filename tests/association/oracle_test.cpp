// Oracle tests: silhouette, Lloyd and the Hungarian method against
// scikit-learn / SciPy (tests/association/oracle.py, run with SWARMTRACK_PYTHON).
#include "support.hpp"

#include "swarmtrack/association/kmeans.hpp"
#include "swarmtrack/association/matching.hpp"
#include "swarmtrack/association/metrics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace swarmtrack {
namespace {

using test::pointsToJson;

std::vector<int> randomLabels(int n, int groups, Rng& rng) {
  std::vector<int> labels(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    // The first `groups` points make every label occur.
    labels[static_cast<std::size_t>(i)] =
        i < groups ? i : static_cast<int>(rng.uniformIndex(static_cast<std::uint64_t>(groups)));
  }
  return labels;
}

TEST(Oracle, SilhouetteEqualsScikitLearn) {
  Rng rng(11);
  std::vector<std::pair<Points, std::vector<int>>> cases;
  // Random labels on uniform points (scores near 0, some negative).
  for (int k = 0; k < 3; ++k) {
    Points p = test::uniformPoints(60, 10.0, rng);
    cases.emplace_back(p, randomLabels(60, 3 + k, rng));
  }
  // Blobs labelled by blob, plus one singleton cluster (s = 0 for it).
  {
    Points p = test::blobs(4, 15, 1.0, 20.0, rng);
    std::vector<int> labels(60);
    for (int i = 0; i < 60; ++i) labels[static_cast<std::size_t>(i)] = i / 15;
    labels[7] = 4;
    cases.emplace_back(p, labels);
  }
  // The paper's deployment with k-means labels.
  for (std::uint64_t run = 0; run < 3; ++run) {
    Points p = test::paperDeployment(run);
    Rng seeding(run);
    cases.emplace_back(p, lloyd(p, kmeansPlusPlusCentres(p, 5, seeding), 1000).clustering.labels);
  }
  nlohmann::json input = {{"cases", nlohmann::json::array()}};
  for (const auto& [points, labels] : cases)
    input["cases"].push_back({{"points", pointsToJson(points)}, {"labels", labels}});
  const nlohmann::json reference = test::runOracle("silhouette", input);
  ASSERT_EQ(reference["scores"].size(), cases.size());
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const double expected = reference["scores"][c].get<double>();
    const int groups = *std::max_element(cases[c].second.begin(), cases[c].second.end()) + 1;
    const double ours = silhouetteScore(cases[c].first, cases[c].second, groups);
    EXPECT_NEAR(ours, expected, 1e-9 * std::abs(expected)) << "case " << c;
  }
}

TEST(Oracle, LloydFromGivenCentresMatchesScikitLearn) {
  Rng rng(5);
  std::vector<std::pair<Points, Points>> cases;
  for (std::uint64_t run = 0; run < 6; ++run) {
    Points p = test::paperDeployment(run);
    Rng seeding(100 + run);
    cases.emplace_back(p, randomCentres(p, 5, seeding));  // random starts take a few iterations
  }
  for (int k = 0; k < 3; ++k) {
    Points p = test::blobs(3, 40, 4.0, 10.0, rng);  // overlapping blobs: more iterations
    cases.emplace_back(p, randomCentres(p, 4, rng));
  }
  nlohmann::json input = {{"cases", nlohmann::json::array()}};
  for (const auto& [points, centres] : cases) {
    input["cases"].push_back({{"points", pointsToJson(points)}, {"centres", pointsToJson(centres)}});
  }
  const nlohmann::json reference = test::runOracle("kmeans", input);
  ASSERT_EQ(reference["results"].size(), cases.size());
  int iterationsSeen = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const LloydResult ours = lloyd(cases[c].first, cases[c].second, 1000);
    const auto& expected = reference["results"][c];
    EXPECT_TRUE(ours.converged);
    EXPECT_EQ(ours.clustering.labels, expected["labels"].get<std::vector<int>>()) << "case " << c;
    const double inertia = expected["inertia"].get<double>();
    const double sse =
        sumSquaredErrors(cases[c].first, ours.clustering.labels, static_cast<int>(cases[c].second.rows()));
    EXPECT_NEAR(sse, inertia, 1e-9 * inertia) << "case " << c;
    EXPECT_EQ(ours.clustering.iterations, expected["n_iter"].get<int>()) << "case " << c;
    iterationsSeen = std::max(iterationsSeen, ours.clustering.iterations);
  }
  EXPECT_GE(iterationsSeen, 3) << "the cases should exercise several Lloyd iterations";
}

TEST(Oracle, HungarianCostEqualsLinearSumAssignment) {
  Rng rng(3);
  std::vector<Eigen::MatrixXd> cases;
  for (int m = 2; m <= 12; ++m) {
    for (int k = 0; k < 4; ++k) {
      Eigen::MatrixXd cost(m, m);
      for (Eigen::Index i = 0; i < cost.size(); ++i) {
        // Alternate continuous costs and small integers (many ties).
        cost.data()[i] = k % 2 == 0 ? rng.uniform(0.0, 100.0) : static_cast<double>(rng.uniformIndex(4));
      }
      cases.push_back(cost);
    }
  }
  for (int m = 2; m <= 6; ++m) {  // rectangular: more targets than sub-swarms
    Eigen::MatrixXd cost(m, m + 3);
    for (Eigen::Index i = 0; i < cost.size(); ++i) cost.data()[i] = rng.uniform(-5.0, 5.0);
    cases.push_back(cost);
  }
  nlohmann::json input = {{"cases", nlohmann::json::array()}};
  for (const auto& cost : cases) {
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index i = 0; i < cost.rows(); ++i) {
      nlohmann::json row = nlohmann::json::array();
      for (Eigen::Index j = 0; j < cost.cols(); ++j) row.push_back(cost(i, j));
      rows.push_back(row);
    }
    input["cases"].push_back(rows);
  }
  const nlohmann::json reference = test::runOracle("hungarian", input);
  ASSERT_EQ(reference["costs"].size(), cases.size());
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const Matching ours = hungarian(cases[c]);
    const double expected = reference["costs"][c].get<double>();
    EXPECT_NEAR(ours.cost, expected, 1e-9 * std::max(1.0, std::abs(expected))) << "case " << c;
    // A valid assignment: distinct columns, and the cost is what they add up to.
    std::vector<int> sorted = ours.columnOfRow;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
    double sum = 0.0;
    for (std::size_t i = 0; i < ours.columnOfRow.size(); ++i)
      sum += cases[c](static_cast<Eigen::Index>(i), ours.columnOfRow[i]);
    EXPECT_DOUBLE_EQ(sum, ours.cost);
  }
}

}  // namespace
}  // namespace swarmtrack
