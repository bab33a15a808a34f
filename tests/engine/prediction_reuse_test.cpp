// The engine takes its execution moves from the slot's prediction while the
// inputs match (RunOptions::reusePrediction). That is a speed-up only: every
// recorded quantity must be bitwise what the engine computes without it.
#include "swarmtrack/engine/engine.hpp"
#include "swarmtrack/engine/scenario_config.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace swarmtrack;

namespace {

config::ScenarioConfig data(const std::string& name) {
  return config::loadScenario(std::string(SWARMTRACK_TEST_DIR) + "/e2e/data/" + name);
}

RunResult runWith(const config::ScenarioConfig& scenario, bool reuse, std::uint64_t seed = 3) {
  const Engine engine{Scenario(scenario)};
  RunOptions options;
  options.seed = seed;
  options.reusePrediction = reuse;
  return engine.run(options);
}

// Bitwise equality of doubles (EXPECT_EQ on double is exact, NaN aside; the
// no-NaN tests cover NaN).
void expectSameRun(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t k = 0; k < a.steps.size(); ++k) {
    const StepRecord& x = a.steps[k];
    const StepRecord& y = b.steps[k];
    SCOPED_TRACE("step " + std::to_string(x.step));
    EXPECT_EQ(x.channel.meanInterference, y.channel.meanInterference);
    EXPECT_EQ(x.channel.meanInterferenceUav, y.channel.meanInterferenceUav);
    EXPECT_EQ(x.channel.meanJamming, y.channel.meanJamming);
    EXPECT_EQ(x.channel.meanSinrDb, y.channel.meanSinrDb);
    EXPECT_EQ(x.channel.outageFraction, y.channel.outageFraction);
    EXPECT_EQ(x.meanPower, y.meanPower);
    EXPECT_EQ(x.meanEnergy, y.meanEnergy);
    EXPECT_EQ(x.kRep, y.kRep);
    EXPECT_EQ(x.kJam, y.kJam);
    EXPECT_EQ(x.meanTargetDistance, y.meanTargetDistance);
    EXPECT_EQ(x.reassociated, y.reassociated);
    EXPECT_EQ(x.switches, y.switches);
    EXPECT_EQ(x.collisionsUavUav, y.collisionsUavUav);
    EXPECT_EQ(x.collisionsUavObstacle, y.collisionsUavObstacle);
    EXPECT_EQ(x.collisionsUavJammer, y.collisionsUavJammer);
    EXPECT_EQ(x.safetyChanges, y.safetyChanges);
    if (::testing::Test::HasFailure()) return;  // one diverging step is enough to report
  }
  ASSERT_EQ(a.slots.size(), b.slots.size());
  for (std::size_t k = 0; k < a.slots.size(); ++k) {
    EXPECT_EQ(a.slots[k].power.iterations, b.slots[k].power.iterations);
    EXPECT_EQ(a.slots[k].power.kappa, b.slots[k].power.kappa);
    EXPECT_EQ(a.slots[k].kRepNext, b.slots[k].kRepNext);
  }
  ASSERT_EQ(a.trajectories.size(), b.trajectories.size());
  for (std::size_t k = 0; k < a.trajectories.size(); ++k) {
    EXPECT_TRUE(a.trajectories[k].position == b.trajectories[k].position) << "sample " << k;
    EXPECT_EQ(a.trajectories[k].target, b.trajectories[k].target);
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_EQ(a.summary.completionStep, b.summary.completionStep);
  EXPECT_EQ(a.summary.reassociations, b.summary.reassociations);
  EXPECT_EQ(a.summary.averageSwitches, b.summary.averageSwitches);
  EXPECT_EQ(a.summary.finalKRep, b.summary.finalKRep);
}

}  // namespace

TEST(PredictionReuse, DynamicRunIsBitwiseTheSame) {
  const auto scenario = data("small.yaml");
  const RunResult reused = runWith(scenario, true);
  const RunResult live = runWith(scenario, false);
  ASSERT_GT(reused.steps.size(), 100U);  // several slots, so memory hand-over between slots is exercised
  // The reuse is in effect (nearly every move from the prediction), and off when asked.
  EXPECT_GT(reused.reusedMoves, static_cast<int>(reused.steps.size()) * 9 / 10);
  EXPECT_EQ(live.reusedMoves, 0);
  expectSameRun(reused, live);
}

TEST(PredictionReuse, ReassociationMidSlotIsBitwiseTheSame) {
  // Targets cross: the trigger fires inside a slot (step 201, the 16th of a
  // 37-step slot), after moves were taken from the prediction: the planner
  // memory is caught up then.
  auto scenario = data("crossing.yaml");
  scenario.time.slot_duration = 3.7;
  scenario.time.subslots = 37;
  const RunResult reused = runWith(scenario, true, 1);
  const RunResult live = runWith(scenario, false, 1);
  ASSERT_GT(reused.summary.reassociations, 0);
  expectSameRun(reused, live);
  // A planner whose memory (path cursor) and stream move every step.
  scenario.planning.planner = "rrt_connect";
  const RunResult sampledReused = runWith(scenario, true, 1);
  ASSERT_GT(sampledReused.summary.reassociations, 0);
  expectSameRun(sampledReused, runWith(scenario, false, 1));
}

TEST(PredictionReuse, ReassociationEveryStepAtAWallIsBitwiseTheSame) {
  // Re-associating every step leaves the predicted path after the first move
  // of every slot; a wall across the way makes the planner's memory (the
  // balance ring, escapes, the last direction) matter for the next moves.
  auto scenario = data("small.yaml");
  scenario.association.every_step = true;
  scenario.world.obstacles.push_back({Vec3(20.0, -20.0, 0.0), Vec3(22.0, 25.0, 80.0)});
  scenario.world.obstacles.push_back({Vec3(-22.0, -20.0, 0.0), Vec3(-20.0, 25.0, 80.0)});
  scenario.time.max_steps = 400;
  expectSameRun(runWith(scenario, true), runWith(scenario, false));
}

TEST(PredictionReuse, StaleInformationIsBitwiseTheSame) {
  // Estimates differ from the prediction's goals: the execution leaves the
  // predicted path at the first such step.
  auto scenario = data("small.yaml");
  scenario.engine.info = config::TargetInfo::kStaleOnOutage;
  scenario.engine.sense_radius = 15.0;
  expectSameRun(runWith(scenario, true), runWith(scenario, false));
}

TEST(PredictionReuse, PerSubswarmChannelsAndSampledPlannerAreBitwiseTheSame) {
  auto scenario = data("small.yaml");
  scenario.channel.plan = config::ChannelPlan::kPerSubswarm;
  expectSameRun(runWith(scenario, true), runWith(scenario, false));
  scenario.planning.planner = "rrt_connect";  // draws from the planner stream
  scenario.time.max_steps = 300;
  expectSameRun(runWith(scenario, true), runWith(scenario, false));
}

TEST(PredictionReuse, SafetyLayerAtWallsAndJammersIsBitwiseTheSame) {
  // The safety layer changes moves in the prediction's dry run exactly as in
  // the execution: walls across the way and the follow rule next to jammers.
  auto scenario = data("small.yaml");
  scenario.world.obstacles.push_back({Vec3(20.0, -20.0, 0.0), Vec3(22.0, 25.0, 80.0)});
  scenario.world.obstacles.push_back({Vec3(-22.0, -20.0, 0.0), Vec3(-20.0, 25.0, 80.0)});
  ASSERT_EQ(scenario.planning.safety, config::Safety::kProject);
  const RunResult reused = runWith(scenario, true);
  const RunResult live = runWith(scenario, false);
  EXPECT_GT(reused.summary.safetyChanges, 0);  // the layer acted
  EXPECT_GT(reused.reusedMoves, static_cast<int>(reused.steps.size()) / 2);
  EXPECT_EQ(reused.summary.safetyChanges, live.summary.safetyChanges);
  expectSameRun(reused, live);
}
