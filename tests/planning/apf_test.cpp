// APF variants: the balance point of Fig. 13a, its escapes, the jitter rule.
#include "planning_helpers.hpp"

#include "swarmtrack/core/check.hpp"
#include "swarmtrack/planning/forces.hpp"
#include "swarmtrack/planning/trajectory_metrics.hpp"
#include "swarmtrack/world/collisions.hpp"

#include <gtest/gtest.h>

namespace swarmtrack {
namespace {

using testing::apfState;
using testing::fly;
using testing::plannerConfig;
using testing::SceneSpec;
using testing::single;

/// A point obstacle on the line from (0, 0) to (10, 10): a symmetric balance point.
SceneSpec balanceScene(const Vec3& start = Vec3::Zero()) {
  SceneSpec s;
  s.start = single(start);
  s.goals = single(Vec3(10, 10, 0));
  s.obstacles = {Box::point(Vec3(5, 5, 0))};
  return s;
}

/// Net displacement over the last `window` steps of UAV 0.
double tailDisplacement(const testing::Flight& f, int window) {
  const auto n = f.frames.size();
  return (f.frames[n - 1].row(0) - f.frames[n - 1 - static_cast<std::size_t>(window)].row(0)).norm();
}

TEST(Apf, TraditionalStallsAtTheSymmetricBalancePoint) {
  const auto planner = makePlanner(plannerConfig("traditional"));
  const auto f = fly(*planner, balanceScene(), 400);
  EXPECT_FALSE(f.reached);
  const Vec3 end = f.frames.back().row(0).transpose();
  // Parked before the obstacle on the line (force balance 0.61 m before it), oscillating within one step.
  EXPECT_NEAR(end.x(), end.y(), 1e-9);
  EXPECT_LT((end - Vec3(5, 5, 0)).norm(), 1.2);
  EXPECT_LE(tailDisplacement(f, 50), 0.5 + 1e-9);
  EXPECT_EQ(apfState(*f.state).balanceEvents()[0], 0);  // traditional has no detection
}

TEST(Apf, JssctReachesTheTargetFromTheTraditionalBalancePoint) {
  const auto traditional = makePlanner(plannerConfig("traditional"));
  const Vec3 stall = fly(*traditional, balanceScene(), 400).frames.back().row(0).transpose();
  for (const auto& escape : config::kEscapeRuleNames) {
    auto config = plannerConfig("jssct");
    config.escape = escape.value;
    const auto f = fly(*makePlanner(config), balanceScene(stall), 300);
    EXPECT_TRUE(f.reached) << escape.name;
    EXPECT_LT(f.steps, 60) << escape.name;
  }
  // From the start too, with the defaults.
  EXPECT_TRUE(fly(*makePlanner(plannerConfig("jssct")), balanceScene(), 300).reached);
  EXPECT_TRUE(fly(*makePlanner(plannerConfig("sct")), balanceScene(), 300).reached);
}

TEST(Apf, WithTheJitterRuleOffTheBalanceDetectionFiresAndTheEscapeGetsOut) {
  for (const auto& escape : config::kEscapeRuleNames) {
    auto config = plannerConfig("jssct");
    config.jitter_rule = false;
    config.escape = escape.value;
    const auto f = fly(*makePlanner(config), balanceScene(), 300);
    EXPECT_TRUE(f.reached) << escape.name;
    EXPECT_GE(apfState(*f.state).balanceEvents()[0], 1) << escape.name;
    // Without an escape the same planner oscillates forever: the escape is what gets it out.
    config.escape_steps = 1;
    config.k_ext = 0.0;  // F_ext = 0: the UAV cannot move during an escape step
    const auto stuck = fly(*makePlanner(config), balanceScene(), 300);
    EXPECT_FALSE(stuck.reached) << escape.name;
  }
}

TEST(Apf, PaperEscapePushesThroughThePointObstacleTangentGoesAround) {
  auto config = plannerConfig("jssct");
  config.jitter_rule = false;
  config.escape = config::EscapeRule::kPaper;
  const auto scene = balanceScene();
  const auto measure = [&](const testing::Flight& f) {
    TrajectoryRecorder recorder(1, 0.5, scene.obstacles);
    recorder.start(f.frames.front(), scene.goals);
    for (std::size_t k = 1; k < f.frames.size(); ++k) recorder.record(f.frames[k - 1], f.frames[k], scene.goals);
    return recorder.metrics()[0];
  };
  const TrajectoryMetrics paper = measure(fly(*makePlanner(config), scene, 300));
  EXPECT_GE(paper.obstacleCrossings, 1);  // eq. (15) along n_im: straight through
  config.escape = config::EscapeRule::kTangent;
  const TrajectoryMetrics tangent = measure(fly(*makePlanner(config), scene, 300));
  EXPECT_EQ(tangent.obstacleCrossings, 0);
  EXPECT_GT(tangent.minClearance, 0.5);
}

TEST(Apf, ExactForceBalanceIsDetectedByTheEpsilonTest) {
  // Goal at (20, 0, 0), point obstacle at (10, 0, 0): on the axis the JSSCT
  // field is one-dimensional; bisect for its zero and start the UAV there.
  config::PlanningConfig config = plannerConfig("jssct");
  planning::FieldParams params;
  const std::vector<Box> obstacle{Box::point(Vec3(10, 0, 0))};
  const Vec3 goal(20, 0, 0);
  const auto axial = [&](double x) {
    return planning::evaluateField(params, Vec3(x, 0, 0), goal, {}, obstacle, {}).total().x();
  };
  double lo = 5.1, hi = 9.9;  // force > 0 far from the obstacle, < 0 close to it
  ASSERT_GT(axial(lo), 0.0);
  ASSERT_LT(axial(hi), 0.0);
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (axial(mid) > 0.0 ? lo : hi) = mid;
  }
  SceneSpec s;
  s.start = single(Vec3(lo, 0, 0));
  s.goals = single(goal);
  s.obstacles = obstacle;
  const auto planner = makePlanner(config);
  auto state = planner->initialState(1);
  const Obstacles sObstacles(s.obstacles);
  PlanningInput input{&s.start, &s.goals, &s.jammers, &sObstacles, {}, 0.5, 0.5};
  Points next;
  Rng rng(1);
  planner->step(input, *state, next, rng);
  EXPECT_EQ(apfState(*state).balanceEvents()[0], 1);
  EXPECT_EQ(apfState(*state).escapeRemaining()[0], config.escape_steps - 1);  // the escape has begun
  EXPECT_NEAR((next.row(0) - s.start.row(0)).norm(), 0.5, 1e-12);
  EXPECT_NEAR(next(0, 0), lo, 1e-9);  // tangent escape: perpendicular to n_im
}

TEST(Apf, WithTheJitterRuleOnNoTurnExceeds90Degrees) {
  // The balance point, a narrow gap, and a cluttered swarm with jammers.
  std::vector<SceneSpec> scenes{balanceScene()};
  SceneSpec gap;
  gap.start = single(Vec3::Zero());
  gap.goals = single(Vec3(15, 15, 0));
  gap.obstacles = testing::gapObstacles();
  scenes.push_back(gap);
  SceneSpec swarm;
  Rng rng(3);
  swarm.start.resize(30, 3);
  swarm.goals.resize(30, 3);
  for (int i = 0; i < 30; ++i) {
    swarm.start.row(i) << rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(20, 30);
    swarm.goals.row(i) << 60 + rng.uniform(-3, 3), rng.uniform(-3, 3), 25;
  }
  swarm.obstacles = {Box{Vec3(20, -5, 0), Vec3(30, 5, 60)}, Box{Vec3(35, 6, 0), Vec3(40, 12, 60)}};
  swarm.jammers.resize(2, 3);
  swarm.jammers << 45, 0, 25, 50, -4, 27;
  swarm.holdRadius = 3.0;
  scenes.push_back(swarm);
  for (const char* name : {"jssct", "sct"}) {
    for (const auto& escape : config::kEscapeRuleNames) {
      auto config = plannerConfig(name);
      config.escape = escape.value;
      for (std::size_t s = 0; s < scenes.size(); ++s) {
        const auto f = fly(*makePlanner(config), scenes[s], 400);
        for (Index i = 0; i < static_cast<Index>(scenes[s].start.rows()); ++i) {
          EXPECT_LE(testing::maxTurnDegrees(f, i), 90.0 + 1e-9)
              << name << " " << escape.name << " scene " << s << " uav " << i;
        }
      }
    }
  }
  // The same scenes without the rule do turn by more than 90 degrees (the test can fail).
  auto config = plannerConfig("jssct");
  config.jitter_rule = false;
  EXPECT_GT(testing::maxTurnDegrees(fly(*makePlanner(config), scenes[0], 400), 0), 170.0);
}

TEST(Apf, TangentEscapeSlidesAlongBuildingsInsteadOfEnteringThem) {
  SceneSpec gap;
  gap.start = single(Vec3::Zero());
  gap.goals = single(Vec3(15, 15, 0));
  gap.obstacles = testing::gapObstacles();
  auto config = plannerConfig("jssct");
  config.jitter_rule = false;
  const auto count = [&](bool slide) {
    config.escape_slide = slide;
    const auto f = fly(*makePlanner(config), gap, 300);
    CellList scratch;
    int inside = 0;
    for (const Points& frame : f.frames)
      inside += countCollisions(frame, gap.obstacles, gap.jammers, 0.5, scratch).uavObstacle;
    return std::pair{inside, apfState(*f.state).balanceEvents()[0]};
  };
  const auto [withSlide, eventsWith] = count(true);
  EXPECT_GE(eventsWith, 1);
  EXPECT_EQ(withSlide, 0);
  const auto [withoutSlide, eventsWithout] = count(false);
  EXPECT_GE(eventsWithout, 1);
  EXPECT_GT(withoutSlide, 0);  // the perpendicular alone walks into a building at this inside corner
}

TEST(Apf, HoldsWithinTheHoldRadiusAndUsesTheGivenGains) {
  const auto planner = makePlanner(plannerConfig("jssct"));
  Points uavs(2, 3);
  uavs << 0, 0, 0, 1, 0, 0;  // 1 m apart: mutual repulsion
  Points goals(2, 3);
  goals << 0, 5, 0, 1, 30, 0;  // UAV 0 is within 10 m of its goal
  const Points jammers(0, 3);
  const Obstacles none;
  PlanningInput input{&uavs, &goals, &jammers, &none, {}, 0.5, 10.0};
  auto state = planner->initialState(2);
  Points next;
  Rng rng(1);
  planner->step(input, *state, next, rng);
  EXPECT_EQ(next.row(0), uavs.row(0));
  const double pushWeak = next(1, 0) - 1.0;
  input.gains.kRep = 1000.0;
  state = planner->initialState(2);
  planner->step(input, *state, next, rng);
  EXPECT_GT(next(1, 0) - 1.0, pushWeak + 0.05);  // a larger k_rep pushes UAV 1 further from UAV 0
}

TEST(Apf, GoalProgressTestCatchesTheOrbitTheDisplacementTestMisses) {
  // Fig. 13b's gap: with the jitter rule on, the default test lets the UAV
  // circle the balance point in front of the gap (documented model fact).
  SceneSpec gap;
  gap.start = single(Vec3::Zero());
  gap.goals = single(Vec3(15, 15, 0));
  gap.obstacles = testing::gapObstacles();
  auto config = plannerConfig("jssct");
  EXPECT_FALSE(fly(*makePlanner(config), gap, 400).reached);
  config.balance_progress = config::BalanceProgress::kGoal;
  EXPECT_TRUE(fly(*makePlanner(config), gap, 400).reached);
}

TEST(Apf, RejectsStateOfAnotherSize) {
  const auto planner = makePlanner(plannerConfig("jssct"));
  auto state = planner->initialState(3);
  const SceneSpec s = balanceScene();
  const Obstacles sObstacles(s.obstacles);
  PlanningInput input{&s.start, &s.goals, &s.jammers, &sObstacles, {}, 0.5, 0.5};
  Points next;
  Rng rng(1);
  EXPECT_THROW(planner->step(input, *state, next, rng), InternalError);
}

TEST(Apf, StateAssignReusesItsStorage) {
  // The engine copies the state once per slot for its prediction; once sizes
  // are stable that copy must not allocate.
  const auto planner = makePlanner(plannerConfig("jssct"));
  SceneSpec s = balanceScene();
  s.start = Points(2, 3);
  s.start << 0, 0, 0, 0, 1, 0;
  s.goals = Points(2, 3);
  s.goals << 10, 10, 0, 10, 11, 0;
  const auto f = fly(*planner, s, 30);
  auto copy = planner->initialState(2);
  const double* directions = apfState(*copy).previousDirection().data();
  const int* events = apfState(*copy).balanceEvents().data();
  copy->assign(*f.state);
  EXPECT_EQ(apfState(*copy).previousDirection().data(), directions);
  EXPECT_EQ(apfState(*copy).balanceEvents().data(), events);
  EXPECT_EQ(apfState(*copy).previousDirection(), apfState(*f.state).previousDirection());
  EXPECT_EQ(apfState(*copy).balanceEvents(), apfState(*f.state).balanceEvents());
  EXPECT_EQ(apfState(*copy).escapeRemaining(), apfState(*f.state).escapeRemaining());
}

}  // namespace
}  // namespace swarmtrack
