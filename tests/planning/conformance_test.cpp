// Conformance: every registered planner never moves a UAV more than L per
// step and is deterministic for the same seed (SPEC §4, STYLE 7).
#include "planning_helpers.hpp"

#include "swarmtrack/core/check.hpp"
#include "swarmtrack/core/config/archive.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <memory>

namespace swarmtrack {
namespace {

testing::SceneSpec swarmScene() {
  testing::SceneSpec s;
  Rng rng(99);
  const int n = 24;
  s.start.resize(n, 3);
  s.goals.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    s.start.row(i) << rng.uniform(-8, 8), rng.uniform(-8, 8), rng.uniform(25, 35);
    const double side = i % 2 == 0 ? 1.0 : -1.0;
    s.goals.row(i) << 50, side * 20 + rng.uniform(-2, 2), 30;
  }
  s.start.row(1) = s.start.row(0);  // two UAVs in the same place
  s.obstacles = {Box{Vec3(15, -6, 0), Vec3(25, 6, 60)}, Box::point(Vec3(10, 12, 30))};
  s.jammers.resize(2, 3);
  s.jammers << 40, 12, 30, 40, -28, 30;
  s.holdRadius = 2.0;
  s.gains = PlannerGains{12.0, 15.0};
  return s;
}

std::uint64_t hashFrames(const std::vector<Points>& frames) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const Points& f : frames) {
    for (Index k = 0; k < static_cast<Index>(f.size()); ++k) {
      std::uint64_t bits = 0;
      const double v = f.data()[k];
      std::memcpy(&bits, &v, sizeof bits);
      h = (h ^ bits) * 1099511628211ULL;
    }
  }
  return h;
}

class Conformance : public ::testing::TestWithParam<std::string> {};

TEST_P(Conformance, NeverMovesMoreThanLPerStep) {
  auto config = testing::plannerConfig(GetParam().c_str());
  const auto scene = swarmScene();
  for (double step : {0.5, 0.2}) {
    auto s = scene;
    s.stepLength = step;
    const auto f = testing::fly(*makePlanner(config), s, 300);
    int moves = 0;
    for (std::size_t k = 1; k < f.frames.size(); ++k) {
      const Eigen::VectorXd lengths = (f.frames[k] - f.frames[k - 1]).rowwise().norm();
      ASSERT_TRUE(lengths.allFinite()) << GetParam() << " step " << k;
      EXPECT_LE(lengths.maxCoeff(), step * (1 + 1e-12)) << GetParam() << " step " << k;
      moves += static_cast<int>((lengths.array() > 0).count());
    }
    EXPECT_GT(moves, 100) << GetParam() << ": the planner must actually move the swarm";
  }
}

TEST_P(Conformance, DeterministicForTheSameSeedAndFromAStateCopy) {
  const auto config = testing::plannerConfig(GetParam().c_str());
  const auto scene = swarmScene();
  const auto first = testing::fly(*makePlanner(config), scene, 150, 5);
  const auto second = testing::fly(*makePlanner(config), scene, 150, 5);
  EXPECT_EQ(hashFrames(first.frames), hashFrames(second.frames)) << GetParam();

  // A dry run from a copy of the state (what the engine's predict does)
  // flies the same steps and leaves the original untouched, whether the copy
  // is a clone or an assign into a state that had flown elsewhere.
  const auto planner = makePlanner(config);
  const int n = static_cast<int>(scene.start.rows());
  auto state = planner->initialState(n);
  auto elsewhere = planner->initialState(n);
  Points current = scene.start, next, scratch;
  const Obstacles sceneObstacles(scene.obstacles);
  PlanningInput input{&current, &scene.goals, &scene.jammers, &sceneObstacles, scene.gains, 0.5, scene.holdRadius};
  Rng rng = Rng::stream(5, 0, "planning");
  Rng elsewhereRng = Rng::stream(6, 0, "planning");
  for (int k = 0; k < 20; ++k) {
    if (k < 10) planner->step(input, *elsewhere, scratch, elsewhereRng);
    planner->step(input, *state, next, rng);
    current = next;
  }
  const auto cloned = state->clone();
  elsewhere->assign(*state);
  const auto flyOn = [&](PlannerState& from, Rng stream) {
    Points at = current, out;
    PlanningInput on = input;
    on.uavs = &at;
    std::vector<Points> frames;
    for (int k = 0; k < 10; ++k) {
      planner->step(on, from, out, stream);
      at = out;
      frames.push_back(at);
    }
    return hashFrames(frames);
  };
  const std::uint64_t fromClone = flyOn(*cloned, rng);
  const std::uint64_t fromAssign = flyOn(*elsewhere, rng);
  const std::uint64_t original = flyOn(*state, rng);
  EXPECT_EQ(fromClone, original) << GetParam();
  EXPECT_EQ(fromAssign, original) << GetParam();
}

/// A state no planner made.
class ForeignState final : public PlannerState {
 public:
  [[nodiscard]] std::unique_ptr<PlannerState> clone() const override { return std::make_unique<ForeignState>(); }
  void assign(const PlannerState& /*other*/) override {}
};

TEST_P(Conformance, AnotherVariantsStateIsAnInternalError) {
  const auto planner = makePlanner(testing::plannerConfig(GetParam().c_str()));
  const auto scene = swarmScene();
  const Obstacles sceneObstacles(scene.obstacles);
  PlanningInput input{&scene.start, &scene.goals, &scene.jammers, &sceneObstacles, scene.gains, 0.5, 2.0};
  ForeignState foreign;
  Points next;
  Rng rng(1);
  EXPECT_THROW(planner->step(input, foreign, next, rng), InternalError) << GetParam();
  const auto state = planner->initialState(static_cast<int>(scene.start.rows()));
  EXPECT_THROW(state->assign(foreign), InternalError) << GetParam();
}

std::vector<std::string> testedPlanners() {
  std::vector<std::string> names;
  for (const auto& entry : plannerRegistry().entries()) {
#ifndef SWARMTRACK_HAVE_OMPL
    if (entry.name.starts_with("rrt")) continue;
#endif
    names.emplace_back(entry.name);
  }
  return names;
}

INSTANTIATE_TEST_SUITE_P(EveryPlanner, Conformance, ::testing::ValuesIn(testedPlanners()),
                         [](const auto& paramInfo) { return paramInfo.param; });

TEST(PlannerRegistry, HasEveryVariantWithADescription) {
  std::vector<std::string> names;
  for (const auto& entry : plannerRegistry().entries()) {
    names.emplace_back(entry.name);
    EXPECT_FALSE(entry.description.empty());
  }
  EXPECT_EQ(names, (std::vector<std::string>{"traditional", "sct", "jssct", "rrt", "rrt_connect"}));
  EXPECT_TRUE(std::equal(plannerNames().begin(), plannerNames().end(), names.begin(), names.end()));
  for (const auto& name : testedPlanners()) EXPECT_EQ(makePlanner(testing::plannerConfig(name.c_str()))->name(), name);
}

TEST(PlannerRegistry, AnUnknownNameIsRefusedByTheReaderAndABugPastIt) {
  EXPECT_EQ(config::loadString<config::PlanningConfig>("planner: sct").planner, "sct");
  EXPECT_THROW((void)config::loadString<config::PlanningConfig>("planner: foo"), config::ConfigError);
  EXPECT_THROW((void)plannerRegistry().make("foo", config::PlanningConfig{}), InternalError);
}

#ifndef SWARMTRACK_HAVE_OMPL
TEST(PlannerRegistry, SamplingPlannersNeedOmpl) {
  // A scenario file may name them, so without OMPL that is the user's error.
  for (const char* name : {"rrt", "rrt_connect"}) {
    EXPECT_THROW((void)makePlanner(testing::plannerConfig(name)), config::ConfigError) << name;
  }
}
#endif

}  // namespace
}  // namespace swarmtrack
