// `swarmtrack repro fig13` through the CLI: the files appear and the outcomes
// the figure is about hold (fails when they do not).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::map<std::string, std::map<std::string, std::string>> readMetrics(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) header.push_back(cell);
  std::map<std::string, std::map<std::string, std::string>> rows;  // "case/run" -> column -> value
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::map<std::string, std::string> row;
    std::size_t k = 0;
    for (std::string cell; std::getline(ls, cell, ',') && k < header.size(); ++k) row[header[k]] = cell;
    rows[row["case"] + "/" + row["run"]] = row;
  }
  return rows;
}

TEST(Fig13Cli, WritesEverythingAndShowsTheFigure) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "swarmtrack_fig13_test";
  std::filesystem::remove_all(out);
  const std::string command =
      std::string(SWARMTRACK_CLI) + " repro fig13 --out " + out.string() + " > " + (out.string() + ".log") + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  for (const char* name : {"fig13_metrics.md", "fig13_metrics.csv", "fig13a_trajectories.csv",
                           "fig13b_trajectories.csv", "fig13_scene.json", "fig13a.png", "fig13b.png"}) {
    ASSERT_TRUE(std::filesystem::exists(out / name)) << name;
    EXPECT_GT(std::filesystem::file_size(out / name), 100u) << name;
  }
  auto rows = readMetrics(out / "fig13_metrics.csv");
  ASSERT_EQ(rows.size(), 16u);
  // Case a: traditional parks, JSSCT reaches; with the jitter rule off the
  // balance detection fires; eq. (15) literally passes through the obstacle.
  EXPECT_EQ(rows["a/traditional"]["reached"], "0");
  EXPECT_EQ(rows["a/jssct_tangent"]["reached"], "1");
  EXPECT_EQ(rows["a/jssct_paper"]["reached"], "1");
  EXPECT_NE(rows["a/jssct_tangent_nojitter"]["balance_events"], "0");
  EXPECT_EQ(rows["a/jssct_tangent_nojitter"]["reached"], "1");
  EXPECT_NE(rows["a/jssct_paper_nojitter"]["obstacle_crossings"], "0");
  EXPECT_EQ(rows["a/rrt"]["reached"], "1");
  EXPECT_EQ(rows["a/rrt_connect"]["reached"], "1");
  // Case b: traditional jitters through the gap; the jitter rule keeps JSSCT's turns below 90 degrees.
  EXPECT_EQ(rows["b/traditional"]["reached"], "1");
  EXPECT_GT(std::stoi(rows["b/traditional"]["turns_ge_90"]), 10);
  EXPECT_EQ(rows["b/jssct_paper"]["turns_ge_90"], "0");
  EXPECT_EQ(rows["b/jssct_tangent"]["turns_ge_90"], "0");
  EXPECT_EQ(rows["b/rrt"]["reached"], "1");
  EXPECT_EQ(rows["b/rrt_connect"]["reached"], "1");
  for (const auto& [key, row] : rows) {
    if (key.find("nojitter") == std::string::npos && key.find("traditional") == std::string::npos &&
        key.find("rrt") == std::string::npos) {
      EXPECT_LE(std::stod(row.at("turn_max_deg")), 90.0 + 1e-9) << key;
    }
  }
  std::filesystem::remove_all(out);
  std::filesystem::remove(out.string() + ".log");
}

TEST(Fig13Cli, RejectsABadOption) {
  const std::string command = std::string(SWARMTRACK_CLI) + " repro fig13 --max-steps -3 > /dev/null 2>&1";
  EXPECT_NE(std::system(command.c_str()), 0);
}

}  // namespace
