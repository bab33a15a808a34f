// End-to-end tests of the sweep's backends: threads, MPI ranks, shards with
// merge and the Slurm script all write the same files; grids; failed runs.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <map>
#include <set>
#include <sstream>

using swarmtrack::testing::readText;
using swarmtrack::testing::runCli;
using swarmtrack::testing::scratchDirectory;
using swarmtrack::testing::writeText;

namespace {

std::string data(const std::string& name) { return std::string(SWARMTRACK_TEST_DIR) + "/e2e/data/" + name; }
std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

// Every file under `dir` by relative path, but timing.json (wall time, the one
// output that is not a function of the run list) and the CLI's captured output.
std::map<std::string, std::string> tree(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || name == "timing.json" || name.starts_with("cli.")) continue;
    files[std::filesystem::relative(entry.path(), dir).generic_string()] = readText(entry.path());
  }
  return files;
}

void expectSameTree(const std::filesystem::path& expected, const std::filesystem::path& actual) {
  const auto a = tree(expected);
  const auto b = tree(actual);
  std::set<std::string> names;
  for (const auto& [name, text] : a) names.insert(name);
  for (const auto& [name, text] : b) names.insert(name);
  for (const auto& name : names) {
    ASSERT_TRUE(a.count(name) != 0 && b.count(name) != 0)
        << name << " is in only one of " << expected << ", " << actual;
    EXPECT_EQ(a.at(name), b.at(name)) << name << " differs between " << expected << " and " << actual;
  }
  EXPECT_GT(a.size(), 10u);
}

// Two scenarios, one of which fails every run (its positions overflow), so
// the failure records are compared too.
const std::string kFiles = "'" + data("small.yaml") + "' '" + data("small-fpc.yaml") + "'";

std::string sweep(const std::filesystem::path& out, const std::string& extra) {
  return "sweep " + kFiles + " --seeds 1..4 --quiet --out " + quoted(out) + " " + extra;
}

}  // namespace

TEST(SweepBackends, MpiRanksWriteTheSameFilesAsOneThread) {
#ifndef SWARMTRACK_TEST_MPIRUN
  GTEST_SKIP() << "this build has no MPI (SWARMTRACK_WITH_MPI off or no MPI library found)";
#else
  const auto dir = scratchDirectory("sweep-mpi");
  const std::string files = kFiles + " '" + data("small-overflow.yaml") + "'";
  const auto one = runCli("sweep " + files + " --seeds 1..4 --threads 1 --out " + quoted(dir / "one"), dir);
  ASSERT_EQ(one.exitCode, 3) << one.err;  // small-overflow's runs fail: exit 3, the rest complete
  // mpirun runs the CLI binary itself: the runner's command line starts with it.
  const std::string mpirun = std::string("'") + SWARMTRACK_TEST_MPIRUN +
                             "' -n 3 --oversubscribe -x OMPI_ALLOW_RUN_AS_ROOT=1 -x OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ";
  // (Under the sanitizers: the MPI library's own allocations are not ours to report.)
  const std::string command = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ASAN_OPTIONS=detect_leaks=0 " +
                              mpirun + "'" + SWARMTRACK_CLI + "' sweep " + files + " --seeds 1..4 --threads 2 --out " +
                              quoted(dir / "mpi") + " >" + quoted(dir / "mpi.out") + " 2>" + quoted(dir / "mpi.err");
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << readText(dir / "mpi.err");
  EXPECT_EQ(WEXITSTATUS(status), 3) << readText(dir / "mpi.err");
  expectSameTree(dir / "one", dir / "mpi");
  const std::string progress = readText(dir / "mpi.err");
  EXPECT_NE(progress.find("runs/s"), std::string::npos) << progress;
  EXPECT_NE(progress.find("ranks 0:"), std::string::npos) << progress;  // every worker's count
  EXPECT_NE(readText(dir / "mpi.out").find("4 failed"), std::string::npos) << readText(dir / "mpi.out");
#endif
}

TEST(SweepBackends, ShardsThenMergeEqualOneProcess) {
  const auto dir = scratchDirectory("sweep-shards");
  ASSERT_EQ(runCli(sweep(dir / "one", "--threads 2"), dir).exitCode, 0);
  // Shards into separate folders, merged into a new one.
  for (const char* shard : {"1", "2", "3"}) {
    const auto result = runCli(sweep(dir / (std::string("s") + shard), std::string("--shard ") + shard + "/3"), dir);
    ASSERT_EQ(result.exitCode, 0) << result.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "s1" / "aggregate.json"));  // a shard alone has no aggregate
  const auto early =
      runCli("merge " + quoted(dir / "s1") + " " + quoted(dir / "s2") + " --out " + quoted(dir / "m0"), dir);
  EXPECT_EQ(early.exitCode, 2) << early.err;  // shard 3 missing: refused, named
  EXPECT_NE(early.err.find("runs are not done"), std::string::npos) << early.err;
  const auto merged = runCli("merge " + quoted(dir / "s1") + " " + quoted(dir / "s2") + " " + quoted(dir / "s3") +
                                 " --out " + quoted(dir / "merged"),
                             dir);
  ASSERT_EQ(merged.exitCode, 0) << merged.err;
  expectSameTree(dir / "one", dir / "merged");
  // Shards into one shared folder, merged in place.
  for (const char* shard : {"3", "1", "2"}) {
    ASSERT_EQ(runCli(sweep(dir / "shared", std::string("--shard ") + shard + "/3"), dir).exitCode, 0);
  }
  ASSERT_EQ(runCli("merge " + quoted(dir / "shared"), dir).exitCode, 0);
  expectSameTree(dir / "one", dir / "shared");
  // A sweep of another configuration is not merged in.
  ASSERT_EQ(runCli(sweep(dir / "other", "--shard 1/3 --set planning.k_att=3"), dir).exitCode, 0);
  const auto mixed =
      runCli("merge " + quoted(dir / "s2") + " " + quoted(dir / "other") + " --out " + quoted(dir / "m1"), dir);
  EXPECT_EQ(mixed.exitCode, 2);
  EXPECT_NE(mixed.err.find("holds a different sweep"), std::string::npos) << mixed.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m1"));
}

TEST(SweepBackends, SlurmScriptRunsTheShardsThatMergeIntoOneProcess) {
  const auto dir = scratchDirectory("sweep-slurm");
  ASSERT_EQ(runCli(sweep(dir / "one", ""), dir).exitCode, 0);
  const auto script = runCli(sweep(dir / "slurm", "--slurm-script --slurm-tasks 3 --threads 2"), dir);
  ASSERT_EQ(script.exitCode, 0) << script.err;
  EXPECT_NE(script.out.find("#SBATCH --array=1-3\n"), std::string::npos) << script.out;
  EXPECT_NE(script.out.find("#SBATCH --cpus-per-task=2\n"), std::string::npos) << script.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "slurm"));  // printed, not run
  writeText(dir / "job.sh", script.out);
  // Without Slurm: each array task is the script run with its task id.
  for (const char* task : {"1", "2", "3"}) {
    const std::string command = "cd " + quoted(dir) + " && SLURM_ARRAY_TASK_ID=" + task + " bash job.sh >/dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << task;
  }
  ASSERT_EQ(runCli("merge " + quoted(dir / "slurm"), dir).exitCode, 0);
  expectSameTree(dir / "one", dir / "slurm");
}

TEST(SweepBackends, AGridOfTwoByTwoEqualsFourSetSweeps) {
  const auto dir = scratchDirectory("sweep-grid");
  const auto grid = runCli(sweep(dir / "grid", "--grid planning.k_att=1,2.5 --grid channel.p_max=0.05,0.1"), dir);
  ASSERT_EQ(grid.exitCode, 0) << grid.err;
  const char* points[][2] = {{"1", "0.05"}, {"1", "0.1"}, {"2.5", "0.05"}, {"2.5", "0.1"}};
  std::set<std::string> folders;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "grid")) {
    if (entry.is_directory()) folders.insert(entry.path().filename().string());
  }
  EXPECT_EQ(folders.size(), 4u);
  const nlohmann::json aggregate = nlohmann::json::parse(readText(dir / "grid" / "aggregate.json"));
  ASSERT_EQ(aggregate.size(), 8u);  // 2 scenarios x 4 points, scenario-major
  for (std::size_t p = 0; p < 4; ++p) {
    const std::string name = std::string("planning.k_att=") + points[p][0] + ",channel.p_max=" + points[p][1];
    EXPECT_EQ(folders.count(name), 1u) << name;
    const auto alone = dir / ("set" + std::to_string(p));
    const auto result = runCli(
        sweep(alone, std::string("--set planning.k_att=") + points[p][0] + " --set channel.p_max=" + points[p][1]),
        dir);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    for (const char* scenario : {"small", "small-fpc"}) {
      const auto a = tree(dir / "grid" / name / scenario);
      EXPECT_EQ(a, tree(alone / scenario)) << name << "/" << scenario;
      EXPECT_EQ(a.size(), 4u * 4u + 1u);  // 4 runs x 4 files, the stamp
    }
    // The grid's aggregate entry is the --set sweep's, plus the grid values.
    const nlohmann::json single = nlohmann::json::parse(readText(alone / "aggregate.json"));
    nlohmann::json entry = aggregate[p];
    EXPECT_EQ(entry["grid"]["planning.k_att"], points[p][0]);
    entry.erase("grid");
    EXPECT_EQ(entry, single[0]) << name;
  }
  const std::string runs = readText(dir / "grid" / "runs.csv");
  EXPECT_EQ(runs.rfind("scenario,planning.k_att,channel.p_max,seed,", 0), 0u) << runs.substr(0, 80);
  EXPECT_NE(runs.find("\nsmall-fpc,2.5,0.1,4,"), std::string::npos);
}

TEST(SweepBackends, BadOverridesAndGridsAreBadInputNamingTheFlag) {
  const auto dir = scratchDirectory("sweep-flags");
  struct Case {
    const char* flags;
    const char* expected;
  };
  for (const Case& c :
       {Case{"--set planning.k_att=abc", "--set planning.k_att=abc: planning.k_att = abc: expected a number"},
        Case{"--grid planning.k_at=1,2", "--grid planning.k_at=1: unknown key 'planning.k_at' (did you mean 'k_att'?)"},
        Case{"--grid planning.k_att=1,,2", "--grid planning.k_att=1,,2: an empty value"},
        Case{"--grid seed=1,2", "the seeds of a sweep are --seeds"},
        Case{"--set planning.k_att=2 --grid planning.k_att=1,2", "is also a --grid key"},
        Case{"--set name=../escape", "name = ../escape: names output folders"},
        Case{"--shard 4/3", "--shard = 4/3: expected I/K"}}) {
    const auto result = runCli(sweep(dir / "o", c.flags), dir);
    EXPECT_EQ(result.exitCode, 2) << c.flags;
    EXPECT_NE(result.err.find(c.expected), std::string::npos) << c.flags << ": " << result.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "o"));
}

TEST(SweepBackends, AFailedRunIsRecordedAndTheOthersComplete) {
  const auto dir = scratchDirectory("sweep-fail");
  const auto result = runCli("sweep '" + data("small.yaml") + "' '" + data("small-overflow.yaml") +
                                 "' --seeds 1..3 --threads 2 --quiet --out " + quoted(dir / "o"),
                             dir);
  EXPECT_EQ(result.exitCode, 3) << result.err;  // finished, some runs failed
  // The numerical watchdog stops the overflowing run at its first non-finite state.
  EXPECT_NE(result.out.find("failed: small-overflow/seed-2: numerical watchdog: step "), std::string::npos)
      << result.out;
  for (const char* seed : {"seed-1", "seed-2", "seed-3"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "o" / "small" / seed / "summary.json"));
    EXPECT_TRUE(std::filesystem::exists(dir / "o" / "small-overflow" / seed / "failure.json"));
    EXPECT_FALSE(std::filesystem::exists(dir / "o" / "small-overflow" / seed / "steps.csv"));
  }
  const nlohmann::json aggregate = nlohmann::json::parse(readText(dir / "o" / "aggregate.json"));
  EXPECT_EQ(aggregate[0]["runs"], 3);
  EXPECT_EQ(aggregate[0]["failed"], 0);
  EXPECT_EQ(aggregate[1]["runs"], 0);
  EXPECT_EQ(aggregate[1]["failed"], 3);
  EXPECT_EQ(aggregate[1]["failed_runs"][0]["seed"], 1);
  EXPECT_NE(aggregate[1]["failed_runs"][0]["error"].get<std::string>().find("is NaN"), std::string::npos);
  EXPECT_NE(readText(dir / "o" / "runs.csv").find("\nsmall-overflow,3,,,,,,,,,,,,failed\n"), std::string::npos);
  EXPECT_NE(readText(dir / "o" / "aggregate.md").find("- small-overflow seed 3: "), std::string::npos);
  // A rerun resumes the finished runs and tries the failed ones again.
  const auto again = runCli("sweep '" + data("small.yaml") + "' '" + data("small-overflow.yaml") +
                                "' --seeds 1..3 --quiet --out " + quoted(dir / "o"),
                            dir);
  EXPECT_EQ(again.exitCode, 3);
  EXPECT_NE(again.out.find("3 resumed, 3 failed"), std::string::npos) << again.out;
}
