// `swarmtrack repro table3` through the CLI: outputs, determinism, figure, bad input.
#include "support.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace swarmtrack {
namespace {

int runCli(const std::string& arguments) {
  const std::string command = std::string("\"") + SWARMTRACK_CLI + "\" " + arguments + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Table3Cli, WritesTablesAndIsDeterministic) {
  const auto dir = test::scratchDirectory("table3");
  ASSERT_EQ(runCli("repro table3 --runs 30 --seed 5 --no-plot --out " + (dir / "a").string()), 0);
  ASSERT_EQ(runCli("repro table3 --runs 30 --seed 5 --no-plot --out " + (dir / "b").string()), 0);
  for (const char* file : {"runs.csv", "summary.json", "table3.md", "partitions.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "a" / file)) << file;
  }
  EXPECT_EQ(slurp(dir / "a" / "runs.csv"), slurp(dir / "b" / "runs.csv"));

  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "a" / "summary.json"));
  EXPECT_EQ(summary["seed"], 5);
  EXPECT_EQ(summary["runs"], 30);
  ASSERT_EQ(summary["methods"].size(), 5u);
  std::map<std::string, nlohmann::json> byLabel;
  for (const auto& m : summary["methods"]) byLabel[m["label"]] = m;
  EXPECT_EQ(byLabel["ceta (index)"]["iterations"]["mean"], 1.0);
  for (const auto& [label, m] : byLabel) {
    const auto ci = m["sse"]["ci95_of_mean"];
    EXPECT_LE(ci[0].get<double>(), m["sse"]["mean"].get<double>()) << label;
    EXPECT_GE(ci[1].get<double>(), m["sse"]["mean"].get<double>()) << label;
    EXPECT_GT(m["silhouette"]["mean"].get<double>(), 0.0) << label;
    EXPECT_LT(m["silhouette"]["mean"].get<double>(), 1.0) << label;
  }
  EXPECT_GE(byLabel["kmeans (random)"]["iterations"]["mean"].get<double>(), 2.0);
  EXPECT_GE(byLabel["fcm"]["iterations"]["mean"].get<double>(), 5.0);
  // The strict rule misses launch groups at least as often as the index rule.
  EXPECT_GE(byLabel["ceta (strict)"]["fraction_runs_group_without_centre"].get<double>(),
            byLabel["ceta (index)"]["fraction_runs_group_without_centre"].get<double>());

  const std::string csv = slurp(dir / "a" / "runs.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 30 * 5);
  std::filesystem::remove_all(dir);
}

TEST(Table3Cli, DrawsTheFigure) {
  const auto dir = test::scratchDirectory("table3-plot");
  ASSERT_EQ(runCli("repro table3 --runs 2 --plot-run 1 --out " + dir.string()), 0);
  EXPECT_GT(std::filesystem::file_size(dir / "table3.png"), 10000u);
  std::filesystem::remove_all(dir);
}

TEST(Table3Cli, RejectsBadInput) {
  const auto dir = test::scratchDirectory("table3-bad");
  EXPECT_EQ(runCli("repro table3 --runs 0 --no-plot --out " + dir.string()), 2);
  EXPECT_EQ(runCli("repro table3 --runs 3 --plot-run 3 --no-plot --out " + dir.string()), 2);
  EXPECT_EQ(runCli("repro table3 --scenario /nonexistent.yaml --no-plot --out " + dir.string()), 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarmtrack
