// k_channels against the two plans it generalises, byte for byte through the
// CLI, and the motion models in whole runs.
#include "cli_runner.hpp"

#include "sanitizers.hpp"

#include <gtest/gtest.h>

#include <string>

using swarmtrack::testing::readText;
using swarmtrack::testing::runCli;
using swarmtrack::testing::scratchDirectory;

namespace {

const char* const kFiles[] = {"steps.csv", "slots.csv", "summary.json", "trajectories.csv"};

std::filesystem::path runWith(const std::filesystem::path& scratch, const std::string& name, const std::string& sets) {
  const auto out = scratch / name;
  const auto result = runCli(std::string("run ") + SWARMTRACK_SOURCE_DIR + "/scenarios/dynamic.yaml --seed 2 --quiet " +
                                 sets + " --out '" + out.string() + "'",
                             scratch);
  EXPECT_EQ(result.exitCode, 0) << result.err;
  return out;
}

void expectSameOutputs(const std::filesystem::path& a, const std::filesystem::path& b) {
  for (const char* file : kFiles) {
    EXPECT_EQ(readText(a / file), readText(b / file)) << file << " differs between " << a << " and " << b;
  }
}

}  // namespace

TEST(KChannels, OneChannelIsSharedAndMChannelsArePerSubswarmByteForByte) {
  SKIP_UNDER_SANITIZERS("five whole paper runs: run in the Release build only");
  const auto scratch = scratchDirectory("k-channels");
  const auto shared = runWith(scratch, "shared", "--set channel.plan=shared");
  const auto one = runWith(scratch, "k1", "--set channel.plan=k_channels --set channel.channels=1");
  expectSameOutputs(shared, one);
  const auto per = runWith(scratch, "per", "--set channel.plan=per_subswarm");
  const auto five = runWith(scratch, "k5", "--set channel.plan=k_channels --set channel.channels=5");
  expectSameOutputs(per, five);
  // Two channels are neither.
  const auto two = runWith(scratch, "k2", "--set channel.plan=k_channels --set channel.channels=2");
  EXPECT_NE(readText(two / "slots.csv"), readText(shared / "slots.csv"));
  EXPECT_NE(readText(two / "slots.csv"), readText(per / "slots.csv"));
  std::filesystem::remove_all(scratch);
}

// (evasive reacts only once a UAV is within 30 m: not in 300 steps; tests/world covers it.)
TEST(MotionModels, EveryModelRunsThroughTheEngineAndDiffersFromRadial) {
  SKIP_UNDER_SANITIZERS("seven engine runs: run in the Release build only (tests/world covers the models)");
  const auto scratch = scratchDirectory("motion-runs");
  const auto radial = runWith(scratch, "radial", "--set time.max_steps=300");
  for (const std::string& sets :
       {std::string("--set world.target.motion=crossing"), std::string("--set world.target.motion=random_waypoint"),
        std::string("--set world.target.motion=circle"), std::string("--set world.jammer.motion=static"),
        std::string("--set world.jammer.motion=pursue")}) {
    const std::string name = sets.substr(sets.find('=') + 1);
    const auto out = runWith(scratch, name + "-" + std::to_string(sets.size()), sets + " --set time.max_steps=300");
    EXPECT_NE(readText(out / "steps.csv"), readText(radial / "steps.csv")) << sets;
  }
  std::filesystem::remove_all(scratch);
}
