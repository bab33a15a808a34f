// Large swarms end to end: the interference tree's runs do not depend on the
// thread count, nothing N^2 is allocated, and an impossible N is refused.
#include "cli_runner.hpp"
#include "sanitizers.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace swarmtrack::testing;

namespace {

std::string data(const std::string& name) { return std::string(SWARMTRACK_TEST_DIR) + "/e2e/data/" + name; }

}  // namespace

TEST(ScaleCli, OneAndTwoThreadsWriteTheSameBytes) {
  // Two whole tree-channel runs through the CLI (about 40 s without
  // optimisation); the tree's threaded loop runs sanitized in
  // InterferenceTree.OneAndTwoThreadsGiveTheSameBits.
  SKIP_UNDER_SANITIZERS("two whole CLI runs; the threaded tree runs sanitized in the InterferenceTree tests");
  const auto dir = scratchDirectory("scale-threads");
  for (const char* threads : {"1", "2"}) {
    const std::string command = "env OMP_NUM_THREADS=" + std::string(threads) + " '" + SWARMTRACK_CLI + "' run '" +
                                data("tree-small.yaml") + "' --seed 3 --quiet --out '" +
                                (dir / (std::string("t") + threads)).string() + "'";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
  }
  for (const char* file : {"steps.csv", "slots.csv", "summary.json", "trajectories.csv"}) {
    const std::string one = readText(dir / "t1" / file);
    EXPECT_FALSE(one.empty()) << file;
    EXPECT_EQ(one, readText(dir / "t2" / file)) << file;
  }
  // Tree runs report the near and far field of I^U.
  EXPECT_NE(readText(dir / "t1" / "steps.csv").find("mean_interference_far_w"), std::string::npos);
}

TEST(ScaleCli, FiveThousandUavsWriteTheSameBytesOnOneAndTwoThreads) {
  // From 5000 UAVs on `auto` takes CETA's knn d_c, the strided prediction and
  // the blocked neighbour lists and the threaded APF moves (model.md §2): still the
  // same bytes on 1 and 2 threads.
  SKIP_UNDER_SANITIZERS("5000 UAVs twice: Release build only");
  const auto dir = scratchDirectory("scale-threads-5000");
  writeText(dir / "mid.yaml",
            "name: mid\nworld:\n  uavs: 5000\n  scale:\n    per_group: 20\n"
            "time:\n  subslots: 10\n  max_steps: 12\nengine:\n  trajectory_uav_stride: 50\n");
  for (const char* threads : {"1", "2"}) {
    const std::string command = "env OMP_NUM_THREADS=" + std::string(threads) + " '" + SWARMTRACK_CLI + "' run '" +
                                (dir / "mid.yaml").string() + "' --quiet --out '" +
                                (dir / (std::string("t") + threads)).string() + "'";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
  }
  for (const char* file : {"steps.csv", "slots.csv", "summary.json", "trajectories.csv", "associations.csv"}) {
    const std::string one = readText(dir / "t1" / file);
    EXPECT_FALSE(one.empty()) << file;
    EXPECT_EQ(one, readText(dir / "t2" / file)) << file;
  }
}

TEST(ScaleCli, TwoHundredThousandUavsRunUnderAThreeGigabyteLimit) {
  // An address-space limit cannot hold a sanitizer's shadow memory, and 2e5 UAVs
  // without optimisation take minutes.
  SKIP_UNDER_SANITIZERS("address-space limit and 2e5 UAVs: Release build only");
  // N^2 of anything at N = 2e5 is 4e10 entries: far beyond the 3 GB address
  // space this child gets. Two steps of two sub-slots each.
  const auto dir = scratchDirectory("scale-memory");
  writeText(dir / "big.yaml",
            "name: big\nworld:\n  uavs: 200000\n  scale:\n    per_group: 20\n"
            "time:\n  subslots: 2\n  max_steps: 2\nengine:\n  trajectory_uav_stride: 1000\n");
  const std::string command = "env OMP_NUM_THREADS=2 prlimit --as=3000000000 '" + std::string(SWARMTRACK_CLI) +
                              "' run '" + (dir / "big.yaml").string() + "' --quiet --out '" + (dir / "r").string() +
                              "' 2>'" + (dir / "err").string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << readText(dir / "err");
  EXPECT_NE(readText(dir / "r" / "summary.json").find("\"steps\": 2"), std::string::npos);
}

TEST(ScaleCli, AnImpossibleSwarmIsRefusedWithItsEstimate) {
  const auto dir = scratchDirectory("scale-impossible");
  writeText(dir / "huge.yaml", "name: huge\nworld:\n  uavs: 2000000000\n  scale:\n    per_group: 20\n");
  const auto result =
      runCli("run '" + (dir / "huge.yaml").string() + "' --quiet --out '" + (dir / "r").string() + "'", dir);
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_NE(result.err.find("world.uavs = 2000000000"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("estimated"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "r" / "summary.json"));
}

TEST(ScaleCli, TheExactSumAtLargeNIsRefusedBeforeAllocating) {
  // An address-space limit cannot hold a sanitizer's shadow memory, and 2e5 UAVs
  // without optimisation take minutes.
  SKIP_UNDER_SANITIZERS("address-space limit and 2e5 UAVs: Release build only");
  const auto dir = scratchDirectory("scale-exact");
  writeText(dir / "exact.yaml",
            "name: exact\nworld:\n  uavs: 200000\n  scale:\n    per_group: 20\n"
            "channel:\n  interference: exact\n");
  const std::string command = "prlimit --as=3000000000 '" + std::string(SWARMTRACK_CLI) + "' run '" +
                              (dir / "exact.yaml").string() + "' --quiet --out '" + (dir / "r").string() + "' 2>'" +
                              (dir / "err").string() + "'";
  const int status = std::system(command.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2) << readText(dir / "err");
  EXPECT_NE(readText(dir / "err").find("estimated"), std::string::npos) << readText(dir / "err");
}

TEST(ScaleCli, ReportOptionReplacesOnlyTheScaleSectionOfTheReport) {
  const auto dir = scratchDirectory("scale-report");
  const std::string before = "# swarmtrack: reproduction report\n\n## F3: a section\n\ntext of F3\n\n";
  const std::string after = "## Run time per target\n\n| target | wall time (s) |\n";
  writeText(dir / "results.md", before + after);
  const auto scale = [&](const char* seed) {
    return runCli("repro scale --sizes 100 --threads 1 --steps 3 --accuracy-sizes 100 --full-run 0 --no-plot --seed " +
                      std::string(seed) + " --out '" + (dir / "s").string() + "' --report '" +
                      (dir / "results.md").string() + "'",
                  dir);
  };
  for (const char* seed : {"1", "2"}) {  // the second run replaces the first one's section
    const auto result = scale(seed);
    ASSERT_EQ(result.exitCode, 0) << result.err;
  }
  const std::string text = readText(dir / "results.md");
  EXPECT_EQ(text.rfind(before, 0), 0u) << text;  // what came before is untouched
  EXPECT_EQ(text.substr(text.size() - after.size()), after) << text;
  const std::size_t begin = text.find("<!-- scale:begin -->");
  ASSERT_NE(begin, std::string::npos) << text;
  EXPECT_EQ(text.find("<!-- scale:begin -->", begin + 1), std::string::npos) << "one Scale section only";
  EXPECT_LT(begin, text.find("<!-- scale:end -->"));
  EXPECT_NE(text.find("## Scale: large swarms"), std::string::npos);
  EXPECT_NE(text.find("seed 2"), std::string::npos);
  EXPECT_EQ(text.find("seed 1)"), std::string::npos) << "the first run's section is gone";
  EXPECT_NE(text.find("| 100 | 1 |"), std::string::npos) << "the timing row of N = 100";
}
