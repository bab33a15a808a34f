// `repro study` in its smallest form: two one-factor cells and the paper's
// point, one seed, 400-step runs, and the 2 x 2 grid the rule picks; then a
// rerun that resumes every run.
#include "cli_runner.hpp"

#include "sanitizers.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

using swarmtrack::testing::readText;
using swarmtrack::testing::runCli;
using swarmtrack::testing::scratchDirectory;

TEST(CliStudy, TwoCellsOneSeedWriteEveryClaimAndResume) {
  SKIP_UNDER_SANITIZERS("whole-scenario study: run in the Release build only");
  const auto dir = scratchDirectory("repro-study");
  const std::string command =
      "repro study --quick --runs 1 --threads 2 --cells density=sigma_x2,jammer_offset=12m "
      "--out '" +
      (dir / "study").string() + "'";
  const auto first = runCli(command, dir);
  ASSERT_EQ(first.exitCode, 0) << first.err;
  const auto json = nlohmann::json::parse(readText(dir / "study" / "study.json"));
  ASSERT_EQ(json["one_factor"].size(), 3u);
  EXPECT_EQ(json["one_factor"][0]["name"], "paper");
  ASSERT_EQ(json["grid_factors"].size(), 2u);
  EXPECT_EQ(json["grid"].size(), 4u);
  EXPECT_EQ(json["grid"][3]["name"], "density=sigma_x2,jammer_offset=12m");
  EXPECT_EQ(json["one_factor"][0]["claims"].size(), 5u);
  EXPECT_EQ(json["seeds"], 1);
  const std::string report = readText(dir / "study" / "report.md");
  for (int k = 1; k <= 5; ++k) {
    EXPECT_NE(report.find("## Claim " + std::to_string(k)), std::string::npos) << k;
    EXPECT_TRUE(std::filesystem::exists(dir / "study" / ("study_claim" + std::to_string(k) + ".png"))) << k;
  }
  EXPECT_NE(report.find("## Closing note"), std::string::npos);
  EXPECT_NE(report.find("seeds 1..1"), std::string::npos);
  // The grid's cell equal to the paper's point ran again, to the same numbers.
  EXPECT_EQ(json["grid"][0]["steps"], json["one_factor"][0]["steps"]);
  // A rerun resumes every run and writes the same study.
  const auto second = runCli(command, dir);
  ASSERT_EQ(second.exitCode, 0) << second.err;
  EXPECT_NE(second.err.find("12/12 runs (12 resumed)"), std::string::npos) << second.err;
  EXPECT_NE(second.err.find("16/16 runs (16 resumed)"), std::string::npos) << second.err;
  auto again = nlohmann::json::parse(readText(dir / "study" / "study.json"));
  again.erase("seconds");
  auto once = json;
  once.erase("seconds");
  EXPECT_EQ(again, once);
  std::filesystem::remove_all(dir);
}
