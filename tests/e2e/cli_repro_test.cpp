// The reproduction targets (SPEC §7) through the CLI, in their --quick form:
// they must run, write their data, figure and report fragment.
#include "cli_runner.hpp"

#include "sanitizers.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <utility>

using swarmtrack::testing::readText;
using swarmtrack::testing::runCli;
using swarmtrack::testing::scratchDirectory;

TEST(CliRepro, Fig3QuickWritesBothCasesAndAReport) {
  SKIP_UNDER_SANITIZERS("whole-scenario reproduction: run in the Release build only");
  const auto dir = scratchDirectory("repro-fig3");
  const auto result = runCli("repro fig3 --quick --out '" + (dir / "f3").string() + "'", dir);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  for (const char* file : {"fig3a/summary.json", "fig3a/trajectories.csv", "fig3b/summary.json", "fig3a.png",
                           "fig3b.png", "report.md", "fig3.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "f3" / file)) << file;
  }
  EXPECT_NE(readText(dir / "f3" / "report.md").find("| fig3b |"), std::string::npos);
}

TEST(CliRepro, Fig10_11QuickWritesTableFourAndHeadline) {
  SKIP_UNDER_SANITIZERS("whole-scenario reproduction: run in the Release build only");
  const auto dir = scratchDirectory("repro-fig10");
  const auto result = runCli("repro fig10-11 --quick --runs 1 --threads 2 --out '" + (dir / "f10").string() + "'", dir);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto json = nlohmann::json::parse(readText(dir / "f10" / "fig10_11.json"));
  ASSERT_EQ(json["shared"]["table4"].size(), 4u);
  ASSERT_EQ(json["per_subswarm"]["table4"].size(), 4u);
  EXPECT_EQ(json["jammer_offset"].size(), 16u);
  EXPECT_EQ(json["shared"]["table4"][0]["paper_steps"].get<double>(), 1481.0);
  for (const char* file : {"report.md", "fig10_11_shared.png", "fig10_11_per_subswarm.png", "jammer_offset.png",
                           "shared/aggregate.md", "per_subswarm/runs.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "f10" / file)) << file;
  }
  const std::string report = readText(dir / "f10" / "report.md");
  EXPECT_NE(report.find("Claims: steps dynamic < coop06 < fpc < uniform"), std::string::npos);
}

TEST(CliRepro, BadFlagsOfATargetAreBadInputAndWriteNothing) {
  const auto dir = scratchDirectory("repro-bad-flags");
  const std::string out = (dir / "o").string();
  const std::pair<std::string, std::string> cases[] = {
      {"repro table3 --runs 0 --no-plot --out '" + out + "'", "table3: --runs must be at least 1"},
      {"repro table3 --runs 2 --plot-run 2 --no-plot --out '" + out + "'", "table3: --plot-run must be in [0, runs)"},
      {"repro fig6-9 --paper-slot held --slot 1 --no-plot --out '" + out + "'", "--slot needs --paper-slot engine"},
  };
  for (const auto& [command, expected] : cases) {
    const auto result = runCli(command, dir);
    EXPECT_EQ(result.exitCode, 2) << command << "\n" << result.err;
    EXPECT_NE(result.err.find("error: " + expected), std::string::npos) << command << "\n" << result.err;
    EXPECT_EQ(result.err.find("internal error"), std::string::npos) << result.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "o")) << command;
  }
}
