// engine.prediction_stride (auto: 10 from 5000 UAVs on): the slot's dry run
// plans one move per `stride` sub-slots and holds the geometry between them.
#include "swarmtrack/engine/engine.hpp"
#include "swarmtrack/engine/scenario_config.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace swarmtrack;

namespace {

config::ScenarioConfig small() {
  return config::loadScenario(std::string(SWARMTRACK_TEST_DIR) + "/e2e/data/small.yaml");
}

struct Planned {
  RunResult result;
  std::vector<SlotGeometry> geometry;  // each slot's geometry as the power plan saw it
};

Planned runWith(const config::ScenarioConfig& scenario) {
  const Engine engine{Scenario(scenario)};
  Planned out;
  RunOptions options;
  options.seed = 3;
  options.onSlotPlanned = [&out](int, int, const SlotGeometry& g, const std::vector<double>&, const SlotReport&) {
    out.geometry.push_back(g);
  };
  out.result = engine.run(options);
  return out;
}

}  // namespace

TEST(PredictionStride, GeometryIsHeldBetweenStridedMovesAndRunsAreRepeatable) {
  auto scenario = small();
  scenario.time.max_steps = 120;
  scenario.engine.prediction_stride = 4;
  const Planned strided = runWith(scenario);
  ASSERT_FALSE(strided.geometry.empty());
  for (std::size_t slot = 0; slot < strided.geometry.size(); ++slot) {
    const SlotGeometry& g = strided.geometry[slot];
    ASSERT_EQ(g.meanGainUav.size(), static_cast<std::size_t>(scenario.time.subslots));
    bool changes = false;
    for (std::size_t y = 1; y < g.meanGainUav.size(); ++y) {
      if (y % 4 != 0) {
        EXPECT_EQ(g.meanGainUav[y], g.meanGainUav[y - 1]) << "sub-slot " << y;
        EXPECT_EQ(g.meanGainJammer[y], g.meanGainJammer[y - 1]) << "sub-slot " << y;
        EXPECT_EQ(g.linkGain[y], g.linkGain[y - 1]) << "sub-slot " << y;
      } else {
        changes = changes || g.meanGainUav[y] != g.meanGainUav[y - 1];
      }
    }
    if (slot == 0) {
      EXPECT_TRUE(changes) << "the strided moves move the UAVs";
    }
  }
  // The execution plans every move itself; the same run twice is the same.
  EXPECT_EQ(strided.result.reusedMoves, 0);
  const Planned again = runWith(scenario);
  ASSERT_EQ(again.result.steps.size(), strided.result.steps.size());
  for (std::size_t k = 0; k < again.result.steps.size(); ++k) {
    EXPECT_EQ(again.result.steps[k].meanPower, strided.result.steps[k].meanPower) << "step " << k;
    EXPECT_EQ(again.result.steps[k].meanTargetDistance, strided.result.steps[k].meanTargetDistance) << "step " << k;
  }
  // Stride 1 (auto below 5000 UAVs) is the unstrided prediction: moves reused.
  scenario.engine.prediction_stride = 0;
  const Planned unstrided = runWith(scenario);
  EXPECT_GT(unstrided.result.reusedMoves, 0);
  // A strided prediction only approximates the geometry: the first sub-slot is exact.
  EXPECT_EQ(unstrided.geometry.front().meanGainUav.front(), strided.geometry.front().meanGainUav.front());
}
