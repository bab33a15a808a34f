// End-to-end tests of `swarmtrack run` and `swarmtrack sweep` on small scenarios.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include <sstream>

using swarmtrack::testing::readText;
using swarmtrack::testing::runCli;
using swarmtrack::testing::scratchDirectory;

namespace {

std::string data(const std::string& name) { return std::string(SWARMTRACK_TEST_DIR) + "/e2e/data/" + name; }

std::vector<std::vector<std::string>> readCsv(const std::filesystem::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(readText(path));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream cellStream(line);
    std::string cell;
    while (std::getline(cellStream, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::size_t column(const std::vector<std::vector<std::string>>& table, const std::string& name) {
  for (std::size_t c = 0; c < table.front().size(); ++c) {
    if (table.front()[c] == name) return c;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

void expectFiniteEverywhere(const std::filesystem::path& directory) {
  for (const auto& entry : std::filesystem::recursive_directory_iterator(directory)) {
    if (!entry.is_regular_file()) continue;
    const auto ext = entry.path().extension();
    if (ext != ".csv" && ext != ".json") continue;
    std::string text = readText(entry.path());
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* bad : {"nan", "inf", "null"}) {
      EXPECT_EQ(text.find(bad), std::string::npos) << entry.path() << " contains " << bad;
    }
  }
}

}  // namespace

TEST(CliRun, SmallScenarioCompletesDeterministicallyAtTheFirstStepItHolds) {
  const auto dir = scratchDirectory("run-small");
  for (const char* name : {"a", "b"}) {
    const auto result =
        runCli("run '" + data("small.yaml") + "' --seed 5 --quiet --out '" + (dir / name).string() + "'", dir);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.out.find("completed"), std::string::npos);
  }
  for (const char* file : {"summary.json", "steps.csv", "slots.csv", "associations.csv", "trajectories.csv",
                           "targets.csv", "config.yaml"}) {
    const std::string a = readText(dir / "a" / file);
    ASSERT_FALSE(a.empty()) << file;
    EXPECT_EQ(a, readText(dir / "b" / file)) << file << " differs between two runs with the same seed";
  }
  const auto summary = nlohmann::json::parse(readText(dir / "a" / "summary.json"));
  ASSERT_TRUE(summary["completed"].get<bool>()) << summary.dump(2);
  const auto steps = readCsv(dir / "a" / "steps.csv");
  const std::size_t within = column(steps, "within_reach");
  ASSERT_EQ(static_cast<int>(steps.size()) - 1, summary["completion_step"].get<int>());
  EXPECT_EQ(std::stod(steps.back()[within]), 1.0);
  for (std::size_t r = 1; r + 1 < steps.size(); ++r) {
    EXPECT_LT(std::stod(steps[r][within]), 1.0) << "completion held already at step " << steps[r][0];
  }
  expectFiniteEverywhere(dir);
}

TEST(CliRun, DifferentSeedsDiffer) {
  const auto dir = scratchDirectory("run-seeds");
  ASSERT_EQ(
      runCli("run '" + data("small.yaml") + "' --seed 1 --quiet --out '" + (dir / "a").string() + "'", dir).exitCode,
      0);
  ASSERT_EQ(
      runCli("run '" + data("small.yaml") + "' --seed 2 --quiet --out '" + (dir / "b").string() + "'", dir).exitCode,
      0);
  EXPECT_NE(readText(dir / "a" / "steps.csv"), readText(dir / "b" / "steps.csv"));
}

TEST(CliRun, PerfectInformationBaselinesFlyIdenticalTrajectories) {
  // coop06, fpc and uniform share the planner (SCT-APF, no gain adaptation);
  // with info: perfect, power cannot move a UAV.
  const auto dir = scratchDirectory("run-baselines");
  std::vector<std::string> trajectories;
  for (const char* variant : {"coop06", "fpc", "uniform"}) {
    const auto out = dir / variant;
    const auto result = runCli(
        "run '" + data(std::string("small-") + variant + ".yaml") + "' --seed 3 --quiet --out '" + out.string() + "'",
        dir);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    trajectories.push_back(readText(out / "trajectories.csv"));
    ASSERT_FALSE(trajectories.back().empty());
  }
  EXPECT_EQ(trajectories[0], trajectories[1]);
  EXPECT_EQ(trajectories[0], trajectories[2]);
  // ...while their channel outcomes differ (the powers do differ).
  EXPECT_NE(readText(dir / "coop06" / "steps.csv"), readText(dir / "fpc" / "steps.csv"));
}

TEST(CliRun, TargetCrossingTriggersReassociationAndCountsSwitches) {
  const auto dir = scratchDirectory("run-crossing");
  const auto result =
      runCli("run '" + data("crossing.yaml") + "' --seed 1 --quiet --out '" + (dir / "r").string() + "'", dir);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto summary = nlohmann::json::parse(readText(dir / "r" / "summary.json"));
  EXPECT_GE(summary["reassociations"].get<int>(), 1) << summary.dump(2);
  const auto events = readCsv(dir / "r" / "associations.csv");
  int switches = 0;
  for (std::size_t r = 1; r < events.size(); ++r) switches += std::stoi(events[r][1]);
  EXPECT_GT(switches, 0);
  EXPECT_NEAR(summary["average_switches"].get<double>(), switches / 40.0, 1e-12);
  // The per-step counters add up to the events.
  const auto steps = readCsv(dir / "r" / "steps.csv");
  const std::size_t switchColumn = column(steps, "switches");
  const std::size_t reassociatedColumn = column(steps, "reassociated");
  int stepSwitches = 0;
  int stepEvents = 0;
  for (std::size_t r = 1; r < steps.size(); ++r) {
    stepSwitches += std::stoi(steps[r][switchColumn]);
    stepEvents += std::stoi(steps[r][reassociatedColumn]);
  }
  EXPECT_EQ(stepSwitches, switches);
  EXPECT_EQ(stepEvents, summary["reassociations"].get<int>());
}

TEST(CliSweep, ResultsDoNotDependOnThreadsAndResume) {
  const auto dir = scratchDirectory("sweep-threads");
  const std::string files = "'" + data("small.yaml") + "' '" + data("small-fpc.yaml") + "'";
  for (const char* threads : {"1", "2"}) {
    const auto result = runCli("sweep " + files + " --seeds 1..3 --quiet --threads " + threads + " --out '" +
                                   (dir / (std::string("t") + threads)).string() + "'",
                               dir);
    ASSERT_EQ(result.exitCode, 0) << result.err;
  }
  EXPECT_EQ(readText(dir / "t1" / "runs.csv"), readText(dir / "t2" / "runs.csv"));
  EXPECT_EQ(readText(dir / "t1" / "aggregate.json"), readText(dir / "t2" / "aggregate.json"));
  for (const char* run : {"small/seed-1", "small/seed-3", "small-fpc/seed-2"}) {
    EXPECT_EQ(readText(dir / "t1" / run / "steps.csv"), readText(dir / "t2" / run / "steps.csv")) << run;
  }
  // One run equals the same seed run alone.
  ASSERT_EQ(runCli("run '" + data("small.yaml") + "' --seed 2 --quiet --no-trajectories --out '" +
                       (dir / "alone").string() + "'",
                   dir)
                .exitCode,
            0);
  EXPECT_EQ(readText(dir / "alone" / "steps.csv"), readText(dir / "t1" / "small" / "seed-2" / "steps.csv"));
  // A rerun skips finished runs.
  const auto again = runCli("sweep " + files + " --seeds 1..3 --threads 2 --out '" + (dir / "t1").string() + "'", dir);
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_NE(again.out.find("6 resumed"), std::string::npos) << again.out;
  EXPECT_EQ(readText(dir / "t1" / "runs.csv"), readText(dir / "t2" / "runs.csv"));
  expectFiniteEverywhere(dir / "t1");
  // A changed configuration under the same name is not resumed into the old runs.
  {
    std::string text = readText(data("small.yaml"));
    const auto at = text.find("max_steps: 1500");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 15, "max_steps: 1400");
    std::ofstream changed(dir / "small.yaml");
    changed << text;
  }
  const auto mixed =
      runCli("sweep '" + (dir / "small.yaml").string() + "' --seeds 1..3 --out '" + (dir / "t1").string() + "'", dir);
  EXPECT_EQ(mixed.exitCode, 2) << mixed.err;
  EXPECT_NE(mixed.err.find("different configuration"), std::string::npos) << mixed.err;
  // Runs without a stamp (their configuration unknown) are not resumed either, and nothing is written.
  std::filesystem::create_directories(dir / "unstamped" / "small" / "seed-1");
  const auto unstamped = runCli("sweep '" + data("small.yaml") + "' '" + data("small-fpc.yaml") +
                                    "' --seeds 1..2 --out '" + (dir / "unstamped").string() + "'",
                                dir);
  EXPECT_EQ(unstamped.exitCode, 2) << unstamped.err;
  EXPECT_NE(unstamped.err.find("without a sweep-config.yaml"), std::string::npos) << unstamped.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "unstamped" / "small-fpc"));
}

TEST(CliSweep, BadSeedRangeIsBadInput) {
  const auto dir = scratchDirectory("sweep-bad");
  const auto result =
      runCli("sweep '" + data("small.yaml") + "' --seeds 5..2 --out '" + (dir / "o").string() + "'", dir);
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("--seeds = 5..2"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "o"));
}

TEST(Scenarios, TheFourApproachesDifferOnlyInAlgorithmLines) {
  const auto dir = scratchDirectory("approaches");
  std::vector<std::string> normalised;
  for (const char* name : {"dynamic", "coop06", "fpc", "uniform"}) {
    const auto result = runCli(std::string("config '") + SWARMTRACK_SOURCE_DIR + "/scenarios/" + name + ".yaml'", dir);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    std::istringstream in(result.out);
    std::string line;
    std::string kept;
    while (std::getline(in, line)) {
      const bool algorithmLine = line.find("name:") == 0 || line.find("  clusterer:") == 0 ||
                                 line.find("  planner:") == 0 || line.find("  policy:") == 0 ||
                                 line.find("  adapt_gains:") == 0;
      if (!algorithmLine) kept += line + "\n";
    }
    normalised.push_back(kept);
  }
  for (std::size_t k = 1; k < normalised.size(); ++k) EXPECT_EQ(normalised[0], normalised[k]);
}

TEST(CliRun, AChannelWithoutLinksIsNotSolvedAndItsUavIsSilent) {
  const auto dir = scratchDirectory("run-lonely");
  const auto result =
      runCli("run '" + data("lonely.yaml") + "' --seed 1 --quiet --out '" + (dir / "r").string() + "'", dir);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const std::string summary = readText(dir / "r" / "summary.json");
  EXPECT_NE(summary.find("no link on this channel"), std::string::npos) << summary;
  expectFiniteEverywhere(dir);
}

TEST(CliRun, StepsWithoutTransmittersHaveNoSinr) {
  // p_max = 0: nobody transmits, so SINR (a mean over transmitting links) is undefined at every step.
  const auto dir = scratchDirectory("run-silent");
  const auto result =
      runCli("run '" + data("silent.yaml") + "' --seed 1 --quiet --out '" + (dir / "r").string() + "'", dir);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto steps = readCsv(dir / "r" / "steps.csv");
  ASSERT_GT(steps.size(), 2u);
  const std::size_t sinr = column(steps, "mean_sinr_db");
  const std::size_t silent = column(steps, "silent_fraction");
  for (std::size_t r = 1; r < steps.size(); ++r) {
    EXPECT_EQ(std::stod(steps[r][silent]), 1.0);
    EXPECT_TRUE(steps[r].size() <= sinr || steps[r][sinr].empty()) << "step " << steps[r][0];
  }
  expectFiniteEverywhere(dir);
}
