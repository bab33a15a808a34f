// F6-9 through the CLI (STYLE 8): `swarmtrack repro fig6-9 --no-plot` writes
// its tables and the measured outcome is right. The paper slot is, by
// default, a slot the engine solved (time-varying geometry); `--paper-slot
// held` keeps the initial deployment constant over the slot.
#include "sanitizers.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("swarmtrack-fig69-" + name + "-" + std::to_string(::getpid()));
}

// Runs `repro fig6-9 --no-plot --out DIR ARGS` and returns its exit status.
int runFig69(const std::filesystem::path& directory, const std::string& arguments) {
  const std::string command = std::string(SWARMTRACK_CLI) + " repro fig6-9 --no-plot --out " + directory.string() +
                              " " + arguments + " > /dev/null 2>&1";
  return std::system(command.c_str());
}

nlohmann::json readSummary(const std::filesystem::path& directory) {
  nlohmann::json summary;
  std::ifstream(directory / "summary.json") >> summary;
  return summary;
}

// geometry.csv as columns by header name.
std::map<std::string, std::vector<double>> readColumns(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream names(line);
    for (std::string name; std::getline(names, name, ',');) header.push_back(name);
  }
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::size_t k = 0;
    for (std::string cell; std::getline(cells, cell, ',') && k < header.size(); ++k) {
      columns[header[k]].push_back(std::stod(cell));
    }
  }
  return columns;
}

double relativeRange(const std::vector<double>& x) {
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  return (*hi - *lo) / std::abs(*lo);
}

TEST(Fig69Cli, WritesBothSlotsWithConvergedEquilibria) {
  const auto directory = scratch("default");
  ASSERT_EQ(runFig69(directory, "--seed 1"), 0);
  for (const char* file : {"summary.json", "note.md", "config.yaml", "paper/mean_field.csv", "paper/policy.csv",
                           "paper/density_sections.csv", "paper/policy_sections.csv", "paper/geometry.csv",
                           "jammed/mean_field.csv", "jammed/solver.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(directory / file)) << file;
  }
  const nlohmann::json summary = readSummary(directory);
  EXPECT_EQ(summary["paper_slot"], "engine");
  EXPECT_EQ(summary["slot"], 0);
  ASSERT_EQ(summary["slots"].size(), 2u);
  for (const auto& slot : summary["slots"]) {
    const auto& eq = slot["equilibrium"];
    EXPECT_TRUE(eq["converged"].get<bool>()) << slot["id"];
    EXPECT_LE(eq["residual_w"].get<double>(), 1e-9) << slot["id"];
    EXPECT_LE(eq["mass_error"].get<double>(), 1e-12) << slot["id"];
    EXPECT_GE(eq["min_density"].get<double>(), 0.0) << slot["id"];
    ASSERT_EQ(slot["verdicts"].size(), 9u) << slot["id"];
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
  // The jammed slot keeps its constant geometry: Fig. 9b cannot be tested on it.
  EXPECT_FALSE(jammed["time_varying"].get<bool>());
  EXPECT_EQ(jammed["verdicts"][7]["verdict"], "not testable here");
  EXPECT_EQ(jammed["verdicts"][8]["verdict"], "not testable here");
  // The CSV has (Y + 1) (Z + 1) rows plus the header.
  std::ifstream field(directory / "paper" / "mean_field.csv");
  int lines = 0;
  for (std::string line; std::getline(field, line);) ++lines;
  EXPECT_EQ(lines, 101 * 51 + 1);
  std::filesystem::remove_all(directory);
}

// The paper slot is the engine's slot 0: its geometry varies over the slot
// (the swarm spreads out of its launch groups: g-bar^U falls), and Fig. 9b's
// verdict is measured, not "not testable".
TEST(Fig69Cli, PaperSlotIsTheEnginesTimeVaryingSlot) {
  const auto directory = scratch("engine");
  ASSERT_EQ(runFig69(directory, "--seed 1"), 0);
  const nlohmann::json summary = readSummary(directory);
  const auto& paper = summary["slots"][0];
  EXPECT_TRUE(paper["time_varying"].get<bool>());
  ASSERT_TRUE(paper.contains("engine"));
  const auto& engine = paper["engine"];
  EXPECT_EQ(engine["slot"], 0);
  EXPECT_EQ(engine["max_steps"], 1);  // only what slot 0 needs
  EXPECT_EQ(engine["steps_run"], 1);
  // Same geometry, so the same feasibility number as the engine's own solve.
  EXPECT_NEAR(paper["equilibrium"]["kappa_mean"].get<double>(), engine["report"]["kappa_mean"].get<double>(),
              1e-12 * engine["report"]["kappa_mean"].get<double>());

  const auto columns = readColumns(directory / "paper" / "geometry.csv");
  for (const char* name :
       {"t_s", "d_link_m", "g_bar_uav", "g_bar_jammer", "kappa", "p_levels_w", "p_levels_frozen_w"}) {
    ASSERT_EQ(columns.count(name), 1u) << name;
    EXPECT_EQ(columns.at(name).size(), 100u) << name;
  }
  EXPECT_EQ(columns.count("d_nearest_mean_m"), 0u);  // no positions from the engine
  EXPECT_GT(relativeRange(columns.at("g_bar_uav")), 0.5);
  EXPECT_GT(relativeRange(columns.at("g_bar_jammer")), 0.01);
  EXPECT_GT(relativeRange(columns.at("d_link_m")), 0.001);
  // d_link is g^(-1/alpha).
  for (std::size_t k = 0; k < columns.at("d_link_m").size(); ++k) {
    EXPECT_NEAR(columns.at("d_link_m")[k], std::pow(columns.at("g_link")[k], -0.25), 1e-9);
  }

  // The Fig. 9b verdicts follow from the measures written beside them.
  const auto& test = paper["fig9b"];
  EXPECT_TRUE(test["time_varying"].get<bool>());
  EXPECT_TRUE(test["varies"].get<bool>());
  EXPECT_EQ(paper["verdicts"][7]["verdict"], "holds");
  const bool aligned = test["aligned"].get<bool>();
  const bool tracks = test["tracks"].get<bool>();
  EXPECT_EQ(aligned, std::abs(test["best_increment_correlation"].get<double>()) >= 0.5);
  const std::string expected = aligned && tracks ? "holds" : (aligned || tracks ? "partly" : "does not hold");
  EXPECT_EQ(paper["verdicts"][8]["verdict"], expected);
  // The frozen counterfactual differs from the time-varying equilibrium.
  EXPECT_GT(test["max_gap_p_levels_w"].get<double>(), 0.0);
  std::filesystem::remove_all(directory);
}

// With --density budgets the experiment starts from the engine's energies, so
// on slot 0 (cold start in the engine too) it repeats the engine's own solve.
TEST(Fig69Cli, BudgetsDensityRepeatsTheEnginesSolveOfSlotZero) {
  const auto directory = scratch("budgets");
  ASSERT_EQ(runFig69(directory, "--seed 1 --density budgets"), 0);
  const nlohmann::json summary = readSummary(directory);
  const auto& paper = summary["slots"][0];
  const auto& engine = paper["engine"]["report"];
  EXPECT_EQ(paper["engine"]["initial_density"], "empirical");
  EXPECT_FALSE(paper["engine"]["warm_start"].get<bool>());
  EXPECT_EQ(paper["equilibrium"]["iterations"], engine["iterations"]);
  EXPECT_DOUBLE_EQ(paper["equilibrium"]["residual_w"].get<double>(), engine["residual_w"].get<double>());
  EXPECT_DOUBLE_EQ(paper["equilibrium"]["kappa_mean"].get<double>(), engine["kappa_mean"].get<double>());
  std::filesystem::remove_all(directory);
}

TEST(Fig69Cli, SlotOptionTakesALaterSlot) {
  const auto directory = scratch("slot1");
  ASSERT_EQ(runFig69(directory, "--seed 1 --slot 1"), 0);
  const nlohmann::json summary = readSummary(directory);
  const auto& paper = summary["slots"][0];
  EXPECT_EQ(paper["engine"]["slot"], 1);
  EXPECT_EQ(paper["engine"]["steps_run"], 101);
  EXPECT_TRUE(paper["engine"]["warm_start"].get<bool>());
  EXPECT_TRUE(paper["equilibrium"]["converged"].get<bool>());
  EXPECT_NE(paper["description"].get<std::string>().find("slot 1 "), std::string::npos);
  std::filesystem::remove_all(directory);
}

// The former slot: the initial deployment held, flat Fig. 9b, not testable.
TEST(Fig69Cli, HeldPaperSlotKeepsTheDeploymentConstant) {
  const auto directory = scratch("held");
  ASSERT_EQ(runFig69(directory, "--seed 1 --paper-slot held"), 0);
  const nlohmann::json summary = readSummary(directory);
  EXPECT_EQ(summary["paper_slot"], "held");
  const auto& paper = summary["slots"][0];
  EXPECT_FALSE(paper["time_varying"].get<bool>());
  EXPECT_FALSE(paper.contains("engine"));
  EXPECT_TRUE(paper["equilibrium"]["converged"].get<bool>());
  EXPECT_GT(paper["equilibrium"]["kappa_mean"].get<double>(), 1.0);
  EXPECT_EQ(paper["verdicts"][7]["verdict"], "not testable here");
  EXPECT_EQ(paper["verdicts"][8]["verdict"], "not testable here");
  const auto columns = readColumns(directory / "paper" / "geometry.csv");
  ASSERT_EQ(columns.count("d_nearest_mean_m"), 1u);
  EXPECT_EQ(relativeRange(columns.at("g_bar_uav")), 0.0);
  EXPECT_EQ(relativeRange(columns.at("d_link_m")), 0.0);
  std::filesystem::remove_all(directory);
}

TEST(Fig69Cli, RejectsBadOptions) {
  const auto directory = scratch("bad");
  EXPECT_NE(runFig69(directory, "--density nope"), 0);
  EXPECT_NE(runFig69(directory, "--paper-slot nope"), 0);
  EXPECT_NE(runFig69(directory, "--slot -1"), 0);
  EXPECT_NE(runFig69(directory, "--paper-slot held --slot 2"), 0);
  // Seed 1 completes at step 1599: slot 16 is never planned. Finding that out
  // is a whole run (about 30 s without optimisation), so Release only.
  if (!swarmtrack::testing::kSanitized) {
    EXPECT_NE(runFig69(directory, "--seed 1 --slot 16"), 0);
  }
  std::filesystem::remove_all(directory);
}

}  // namespace
