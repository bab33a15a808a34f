// A run whose records are streamed to its files as it goes (StreamedRun, as
// `run` and `sweep` write) gives the same files, byte for byte, as the run
// kept in memory and written at the end (writeRun), and keeps no step record
// in memory: for the defaults with trajectories, the safety layer's extra
// column (on by default) and without it, and the interference tree's two
// columns; one never published leaves no file.
#include "swarmtrack/engine/engine.hpp"
#include "swarmtrack/engine/run_output.hpp"
#include "swarmtrack/engine/scenario_config.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace swarmtrack;
namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

class StreamedRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_ = fs::temp_directory_path() / ("swarmtrack-streamed-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(scratch_);
  }
  void TearDown() override { fs::remove_all(scratch_); }

  // Both ways; every file but timing.json must be equal. Returns the streamed run's result.
  RunResult compareBothWays(const config::ScenarioConfig& cfg, bool trajectories) {
    const Engine engine{Scenario(cfg)};
    RunOptions options;
    options.seed = 3;
    options.recordTrajectories = trajectories;
    const RunResult kept = engine.run(options);
    writeRun(scratch_ / "kept", kept);
    StreamedRun records(scratch_ / "streamed", cfg.planning.safety == config::Safety::kProject);
    options.records = &records;
    RunResult streamed = engine.run(options);
    EXPECT_FALSE(fs::exists(scratch_ / "streamed" / "steps.csv")) << "published before publish()";
    records.publish(streamed);
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(scratch_ / "kept")) names.push_back(entry.path().filename());
    EXPECT_GE(names.size(), trajectories ? 7U : 5U);
    for (const auto& name : names) {
      if (name == "timing.json") continue;
      EXPECT_EQ(readFile(scratch_ / "kept" / name), readFile(scratch_ / "streamed" / name)) << name;
    }
    std::size_t streamedFiles = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(scratch_ / "streamed")) ++streamedFiles;
    EXPECT_EQ(streamedFiles, names.size());  // no temporary left
    EXPECT_FALSE(kept.steps.empty());
    EXPECT_TRUE(streamed.steps.empty());  // nothing per step kept in memory
    EXPECT_TRUE(streamed.associations.empty());
    EXPECT_TRUE(streamed.trajectories.empty());
    EXPECT_EQ(kept.summary.meanInterference, streamed.summary.meanInterference);
    // Of the slots, only the last slot's records stay (slotReports); every note stays (slot_notes).
    std::size_t lastSlot = 0;
    std::size_t noted = 0;
    for (const SlotRecord& r : kept.slots) {
      if (r.slot == kept.slots.back().slot) ++lastSlot;
      if (!r.power.note.empty()) ++noted;
    }
    EXPECT_EQ(streamed.slots.size(), lastSlot);
    EXPECT_GT(kept.slots.size(), 0U);
    EXPECT_EQ(streamed.notes.entries.size(), noted);
    EXPECT_EQ(kept.notes.entries.size(), noted);
    EXPECT_LE(streamed.notes.texts.size(), noted);
    return streamed;
  }

  fs::path scratch_;
};

config::ScenarioConfig paper(int steps) {
  config::ScenarioConfig cfg = config::loadScenario(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/paper.yaml");
  cfg.time.max_steps = steps;
  return cfg;
}

}  // namespace

TEST_F(StreamedRunTest, DefaultsWithTrajectoriesAreByteIdentical) {
  (void)compareBothWays(paper(350), true);
  EXPECT_NE(readFile(scratch_ / "streamed" / "steps.csv").find("safety_changes"), std::string::npos);
}

TEST_F(StreamedRunTest, WithoutTheSafetyLayerColumnIsByteIdentical) {
  config::ScenarioConfig cfg = paper(150);
  cfg.planning.safety = config::Safety::kNone;
  (void)compareBothWays(cfg, false);
  EXPECT_EQ(readFile(scratch_ / "streamed" / "steps.csv").find("safety_changes"), std::string::npos);
}

TEST_F(StreamedRunTest, TreeColumnsAreByteIdentical) {
  config::ScenarioConfig cfg = paper(120);
  cfg.channel.interference = config::Interference::kTree;
  (void)compareBothWays(cfg, false);
  EXPECT_NE(readFile(scratch_ / "streamed" / "steps.csv").find("mean_interference_far_w"), std::string::npos);
}

TEST_F(StreamedRunTest, UnpublishedLeavesNoFile) {
  const Engine engine{Scenario(paper(100))};
  {
    StreamedRun records(scratch_ / "dropped", false);
    RunOptions options;
    options.records = &records;
    (void)engine.run(options);
  }  // an error or a kill before publish(): the unnamed files go with the process
  std::size_t left = 0;
  if (fs::exists(scratch_ / "dropped")) {
    for ([[maybe_unused]] const auto& entry : fs::recursive_directory_iterator(scratch_ / "dropped")) ++left;
  }
  EXPECT_EQ(left, 0U);
}
