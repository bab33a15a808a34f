// The paper's scenario with the planner's defaults (safety layer, hold:
// follow, escape until clear) against the paper-literal planner: seed 12 of
// `dynamic` flies UAVs into the south-east tower without them and not with
// them; the completion rule holds under both hold rules.
#include "swarmtrack/engine/engine.hpp"
#include "swarmtrack/engine/scenario_config.hpp"

#include "sanitizers.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace swarmtrack;

namespace {

config::ScenarioConfig dynamicScenario() {
  return config::loadScenario(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/dynamic.yaml");
}

/// SPEC §4 read literally: no safety layer, hold at d_max, the escape's
/// slide and end as before (scripts/check-outputs.py --legacy-planning).
void makePaperLiteral(config::PlanningConfig& planning) {
  planning.safety = config::Safety::kNone;
  planning.hold = config::HoldRule::kStay;
  planning.slide_order = config::SlideOrder::kAsFound;
  planning.escape_leave = config::EscapeLeave::kSteps;
}

RunResult run(const config::ScenarioConfig& scenario, std::uint64_t seed) {
  RunOptions options;
  options.seed = seed;
  options.recordTrajectories = false;
  return Engine{Scenario(scenario)}.run(options);
}

}  // namespace

TEST(PlanningSafety, PaperLiteralPlannerStillEntersTheTowerInSeed12) {
  // A whole run of the dynamic scenario (about 40 s without optimisation): the
  // sanitizers see the same planner in DefaultsKeepSeed12OutOfEveryBuilding.
  SKIP_UNDER_SANITIZERS("a whole dynamic-scenario run; its planner runs sanitized in the defaults' seed-12 test");
  auto scenario = dynamicScenario();
  makePaperLiteral(scenario.planning);
  const RunSummary literal = run(scenario, 12).summary;
  EXPECT_GT(literal.collisionsUavObstacle, 0);
  // The exact count of this chaotic run depends on how the vector kernels
  // round: their avx512f and avx2 clones sum in different orders, and without
  // optimisation (the sanitizers) they round differently again, so only
  // "enters" is asserted there. With AVX-512: UAVs 21, 35 and 37, 11 steps
  // each; with AVX2 only (measured on an AMD EPYC): 38.
  if (!swarmtrack::testing::kSanitized && __builtin_cpu_supports("avx512f")) {
    EXPECT_EQ(literal.collisionsUavObstacle, 33);
  } else if (!swarmtrack::testing::kSanitized && __builtin_cpu_supports("avx2")) {
    EXPECT_EQ(literal.collisionsUavObstacle, 38);
  }
  EXPECT_EQ(literal.safetyChanges, 0);
}

TEST(PlanningSafety, DefaultsKeepSeed12OutOfEveryBuildingAndComplete) {
  const RunSummary safe = run(dynamicScenario(), 12).summary;
  EXPECT_EQ(safe.collisionsUavObstacle, 0);
  EXPECT_EQ(safe.collisionsUavJammer, 0);
  EXPECT_EQ(safe.collisionsUavUav, 0);
  EXPECT_TRUE(safe.completed);
  EXPECT_GT(safe.safetyChanges, 0);
}

TEST(PlanningSafety, CompletionIsTheFirstStepWithEveryUavWithinDmaxUnderBothHoldRules) {
  for (const auto& hold : config::kHoldRuleNames) {
    auto scenario = config::loadScenario(std::string(SWARMTRACK_TEST_DIR) + "/e2e/data/small.yaml");
    scenario.planning.hold = hold.value;
    const RunResult result = run(scenario, 3);
    ASSERT_TRUE(result.summary.completed) << hold.name;
    int first = 0;
    for (const StepRecord& step : result.steps) {
      if (step.withinReach == 1.0) {
        first = step.step;
        break;
      }
    }
    EXPECT_EQ(result.summary.completionStep, first) << hold.name;
    EXPECT_EQ(result.summary.steps, first) << hold.name;  // the run stops there
  }
}
