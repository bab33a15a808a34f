// End-to-end tests of the foundation commands through the CLI binary.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

using swarmtrack::testing::readText;
using swarmtrack::testing::runCli;
using swarmtrack::testing::scratchDirectory;
using swarmtrack::testing::writeText;

namespace {
const std::string kPaper = std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/paper.yaml";
}

TEST(CliConfig, PrintsResolvedConfigThatReadsBackIdentically) {
  const auto dir = scratchDirectory("config-roundtrip");
  const auto first = runCli("config '" + kPaper + "'", dir);
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_NE(first.out.find("uavs: 100"), std::string::npos);
  EXPECT_NE(first.out.find("max_steps: 6000"), std::string::npos);  // a default not in the file
  writeText(dir / "resolved.yaml", first.out);
  const auto second = runCli("config '" + (dir / "resolved.yaml").string() + "'", dir);
  ASSERT_EQ(second.exitCode, 0) << second.err;
  EXPECT_EQ(second.out, first.out);
}

TEST(CliConfig, HelpOnEveryCommand) {
  const auto dir = scratchDirectory("help");
  for (const char* command : {"--help", "config --help", "scenario --help", "repro --help"}) {
    const auto result = runCli(command, dir);
    EXPECT_EQ(result.exitCode, 0) << command;
    EXPECT_NE(result.out.find("Usage"), std::string::npos) << command << ": " << result.out;
  }
}

struct BadInput {
  const char* name;
  const char* yaml;      // appended to a valid scenario? no: whole file
  const char* expected;  // must appear in stderr
};

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, ExitsWithCodeTwoNamingFieldAndValueAndWritesNothing) {
  const BadInput& c = GetParam();
  const auto dir = scratchDirectory(std::string("bad-") + c.name);
  const auto file = dir / "bad.yaml";
  writeText(file, c.yaml);
  for (const std::string& command :
       {"config '" + file.string() + "'",
        "scenario '" + file.string() + "' --seed 1 --out '" + (dir / "out").string() + "'"}) {
    const auto result = runCli(command, dir);
    EXPECT_EQ(result.exitCode, 2) << command << "\n" << result.err;
    EXPECT_NE(result.err.find(c.expected), std::string::npos) << "stderr: " << result.err;
    EXPECT_NE(result.err.find("bad.yaml"), std::string::npos) << "stderr should name the file: " << result.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << "a bad input must write nothing";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInput,
    ::testing::Values(
        BadInput{"typo", "world:\n  uav: 100\n", "bad.yaml:2: unknown key 'world.uav'"},
        BadInput{"unknown_section", "wrld:\n  uavs: 100\n", "unknown key 'wrld' (did you mean 'world'?)"},
        BadInput{"wrong_type", "world:\n  uavs: hundred\n", "world.uavs = hundred: expected an integer"},
        BadInput{"n_below_2", "world:\n  uavs: 1\n  targets: 1\n", "world.uavs = 1: must be at least 2"},
        BadInput{"m_below_1", "world:\n  targets: 0\n", "world.targets = 0: must be at least 1"},
        BadInput{"m_above_n", "world:\n  uavs: 3\n  targets: 4\n", "world.targets = 4: M must not exceed N = 3"},
        BadInput{"negative_power", "channel:\n  p_max: -0.5\n", "channel.p_max = -0.5: must be at least 0"},
        BadInput{"nan_power", "channel:\n  jammer_power: .nan\n",
                 "channel.jammer_power = .nan: must be a finite number"},
        BadInput{"d0_zero", "planning:\n  d0_obstacle: 0\n", "planning.d0_obstacle = 0: must be greater than 0"},
        BadInput{"m_below_half", "channel:\n  nakagami_m: 0.25\n", "channel.nakagami_m = 0.25: must be at least 0.5"},
        BadInput{"box_min_above_max", "world:\n  obstacles:\n    - {min: [0, 5, 0], max: [1, 1, 1]}\n",
                 "world.obstacles[0].min = [0, 5, 0] (max [1, 1, 1]): box has min > max on axis y"},
        BadInput{"bad_choice", "channel:\n  fading: rayleigh\n",
                 "channel.fading = rayleigh: must be one of: nakagami | none"}),
    [](const ::testing::TestParamInfo<BadInput>& param) { return std::string(param.param.name); });

TEST(CliBadInput, MissingFileAndBadFlags) {
  const auto dir = scratchDirectory("bad-flags");
  auto result = runCli("config /nonexistent.yaml", dir);
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("/nonexistent.yaml: cannot open file"), std::string::npos) << result.err;
  result = runCli("scenario '" + kPaper + "' --seed notanumber --out '" + (dir / "o").string() + "'", dir);
  EXPECT_EQ(result.exitCode, 2);
  result = runCli("frobnicate", dir);
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "o"));
}

TEST(CliScenario, SameSeedGivesByteIdenticalOutput) {
  const auto dir = scratchDirectory("scenario-determinism");
  const char* files[] = {"world.json",  "channel.json", "config.yaml",   "uavs.csv",
                         "targets.csv", "jammers.csv",  "obstacles.csv", "links.csv"};
  for (const char* run : {"a", "b"}) {
    const auto result = runCli("scenario '" + kPaper + "' --seed 11 --out '" + (dir / run).string() + "'", dir);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.out.find((dir / run).string()), std::string::npos) << "must say where it wrote";
  }
  const auto other = runCli("scenario '" + kPaper + "' --seed 12 --out '" + (dir / "c").string() + "'", dir);
  ASSERT_EQ(other.exitCode, 0);
  for (const char* name : files) {
    const std::string a = readText(dir / "a" / name);
    ASSERT_FALSE(a.empty()) << name;
    EXPECT_EQ(a, readText(dir / "b" / name)) << name;
  }
  EXPECT_NE(readText(dir / "a" / "uavs.csv"), readText(dir / "c" / "uavs.csv"));
  // No temporary files left behind.
  for (const auto& entry : std::filesystem::directory_iterator(dir / "a")) {
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
  }
}

TEST(CliScenario, OutputHoldsNoNonFiniteNumbers) {
  const auto dir = scratchDirectory("scenario-finite");
  const auto result = runCli("scenario '" + kPaper + "' --seed 2 --out '" + (dir / "s").string() + "'", dir);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  for (const char* name : {"world.json", "channel.json", "links.csv", "uavs.csv"}) {
    const std::string text = readText(dir / "s" / name);
    for (const char* bad : {"nan", "inf", "NaN", "Infinity", "null"}) {
      EXPECT_EQ(text.find(bad), std::string::npos) << name << " contains " << bad;
    }
  }
}

TEST(CliBadInput, RunAndSweepReportFileLineFieldValueAndReason) {
  const auto dir = scratchDirectory("bad-run");
  const auto file = dir / "bad.yaml";
  writeText(file, "world:\n  r_collide: 0\n");  // collisions need a positive distance
  const std::string expected = file.string() + ":2: world.r_collide = 0: must be greater than 0";
  const std::string out = (dir / "out").string();
  for (const std::string& command : {"run '" + file.string() + "' --quiet --out '" + out + "'",
                                     "sweep '" + file.string() + "' --seeds 1..2 --quiet --out '" + out + "'"}) {
    const auto result = runCli(command, dir);
    EXPECT_EQ(result.exitCode, 2) << command << "\n" << result.err;
    EXPECT_NE(result.err.find(expected), std::string::npos) << command << "\n" << result.err;
    EXPECT_EQ(result.err.find("internal error"), std::string::npos) << result.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << "a bad input must write nothing";
  }
}

TEST(CliBadInput, BadFlagsAndAnOutputThatIsAFileAreBadInput) {
  const auto dir = scratchDirectory("bad-flags-out");
  const std::string small = std::string(SWARMTRACK_TEST_DIR) + "/e2e/data/small.yaml";
  auto result = runCli("config", dir);
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("give a scenario FILE or --defaults"), std::string::npos) << result.err;
  result = runCli("sweep '" + small + "' --seeds 1..2 --threads 0 --quiet --out '" + (dir / "o").string() + "'", dir);
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("--threads = 0: must be at least 1"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "o"));
  const auto taken = dir / "taken";
  writeText(taken, "a file, not a folder\n");
  for (const std::string& command : {"scenario '" + kPaper + "' --seed 1 --out '" + taken.string() + "'",
                                     "sweep '" + small + "' --seeds 1..1 --quiet --out '" + taken.string() + "'"}) {
    result = runCli(command, dir);
    EXPECT_EQ(result.exitCode, 2) << command << "\n" << result.err;
    // Checked before the run starts, not when the first file is written.
    EXPECT_NE(result.err.find("--out = " + taken.string() + ": exists and is not a directory"), std::string::npos)
        << result.err;
    EXPECT_EQ(readText(taken), "a file, not a folder\n");
  }
}
