// F6-9 through the CLI (STYLE 8): `swarmtrack repro fig6-9 --no-plot` writes
// its tables and the measured outcome is right.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

TEST(Fig69Cli, WritesBothSlotsWithConvergedEquilibria) {
  const auto directory = std::filesystem::temp_directory_path() / ("swarmtrack-fig69-" + std::to_string(::getpid()));
  const std::string command =
      std::string(SWARMTRACK_CLI) + " repro fig6-9 --no-plot --seed 1 --out " + directory.string() + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  for (const char* file : {"summary.json", "note.md", "config.yaml", "paper/mean_field.csv", "paper/policy.csv",
                           "paper/density_sections.csv", "paper/policy_sections.csv", "paper/geometry.csv",
                           "jammed/mean_field.csv", "jammed/solver.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(directory / file)) << file;
  }
  nlohmann::json summary;
  std::ifstream(directory / "summary.json") >> summary;
  ASSERT_EQ(summary["slots"].size(), 2u);
  for (const auto& slot : summary["slots"]) {
    const auto& eq = slot["equilibrium"];
    EXPECT_TRUE(eq["converged"].get<bool>()) << slot["id"];
    EXPECT_LE(eq["residual_w"].get<double>(), 1e-9) << slot["id"];
    EXPECT_LE(eq["mass_error"].get<double>(), 1e-12) << slot["id"];
    EXPECT_GE(eq["min_density"].get<double>(), 0.0) << slot["id"];
  }
  const auto& paper = summary["slots"][0];
  const auto& jammed = summary["slots"][1];
  EXPECT_EQ(paper["id"], "paper");
  EXPECT_EQ(paper["population"], 100);
  EXPECT_GT(paper["equilibrium"]["kappa_mean"].get<double>(), 1.0);
  EXPECT_EQ(jammed["id"], "jammed");
  // The jammed slot is jamming-dominated and every UAV burns its budget: the
  // zero-energy and the full-energy statements hold there.
  EXPECT_EQ(jammed["verdicts"][0]["verdict"], "holds");  // zero level rises
  EXPECT_EQ(jammed["verdicts"][4]["verdict"], "holds");  // full level empties
  // The CSV has (Y + 1) (Z + 1) rows plus the header.
  std::ifstream field(directory / "paper" / "mean_field.csv");
  int lines = 0;
  for (std::string line; std::getline(field, line);) ++lines;
  EXPECT_EQ(lines, 101 * 51 + 1);
  std::filesystem::remove_all(directory);
}

TEST(Fig69Cli, RejectsAnUnknownDensity) {
  const std::string command =
      std::string(SWARMTRACK_CLI) + " repro fig6-9 --no-plot --density nope --out /tmp/x 2> /dev/null";
  EXPECT_NE(std::system(command.c_str()), 0);
}

}  // namespace
