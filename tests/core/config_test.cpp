#include "swarmtrack/engine/scenario_config.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace swarmtrack::config;

namespace {
std::string errorOf(const std::string& yaml) {
  try {
    (void)loadString<ScenarioConfig>(yaml, "test.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Config, DefaultsAreTheSpecValues) {
  const ScenarioConfig c;
  EXPECT_EQ(c.world.uavs, 100);
  EXPECT_EQ(c.world.targets, 5);
  EXPECT_DOUBLE_EQ(c.world.step_length, 0.5);
  EXPECT_DOUBLE_EQ(c.world.d_max, 10.0);
  EXPECT_DOUBLE_EQ(c.time.slot_duration, 10.0);
  EXPECT_EQ(c.time.subslots, 100);
  EXPECT_EQ(c.time.max_steps, 6000);
  EXPECT_DOUBLE_EQ(c.channel.path_loss_exponent, 4.0);
  EXPECT_DOUBLE_EQ(c.channel.noise_power, 1e-8);
  EXPECT_DOUBLE_EQ(c.channel.p_max, 0.1);
  EXPECT_DOUBLE_EQ(c.channel.jammer_power, 0.4);
  EXPECT_EQ(c.channel.plan, ChannelPlan::kShared);
  EXPECT_EQ(c.channel.probes, 8);
  EXPECT_NEAR(c.channel.sinrThresholdLinear(), 1.9952623149688795, 1e-15);
}

TEST(Config, EmptyDocumentGivesDefaults) { EXPECT_EQ(loadString<ScenarioConfig>(""), ScenarioConfig{}); }

TEST(Config, RoundTripOfDefaultsAndPaperFile) {
  const ScenarioConfig defaults;
  const std::string text = toYaml(defaults);
  EXPECT_EQ(loadString<ScenarioConfig>(text), defaults);
  EXPECT_EQ(toYaml(loadString<ScenarioConfig>(text)), text);

  const ScenarioConfig paper = loadScenario(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/paper.yaml");
  const std::string paperText = toYaml(paper);
  const ScenarioConfig again = loadString<ScenarioConfig>(paperText);
  EXPECT_EQ(again, paper);
  EXPECT_EQ(toYaml(again), paperText);
  EXPECT_EQ(paper.world.obstacles.size(), 4u);
}

TEST(Config, RoundTripKeepsUnusualValues) {
  ScenarioConfig c;
  c.channel.noise_power = 1.234567890123e-13;
  c.world.jammer.offset_left = -0.1;
  c.engine.k_max.reset();
  c.world.target.list = {{{1.5, -2.0, 30.0}, {0.0, 3.0, 0.0}},
                         {{0, 0, 30}, {1, 1, 0}},
                         {{5, 5, 5}, {0, 0, 0}},
                         {{1, 2, 3}, {3, 2, 1}},
                         {{-1, -1, -1}, {0.1, 0.2, 0.3}}};
  c.world.obstacles.push_back({{0, 0, 0}, {0, 0, 0}});
  const ScenarioConfig back = loadString<ScenarioConfig>(toYaml(c));
  EXPECT_EQ(back, c);
  EXPECT_FALSE(back.engine.k_max.has_value());
}

TEST(Config, UnknownKeyNamesFileLineAndSuggestion) {
  const std::string message = errorOf("world:\n  uavs: 10\n  uav: 5\n");
  EXPECT_NE(message.find("test.yaml:3"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown key 'world.uav'"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'uavs'"), std::string::npos) << message;
}

TEST(Config, WrongTypesAreRejected) {
  EXPECT_NE(errorOf("world:\n  uavs: many\n").find("world.uavs = many: expected an integer"), std::string::npos);
  EXPECT_NE(errorOf("world:\n  uavs: 2.5\n").find("expected an integer"), std::string::npos);
  EXPECT_NE(errorOf("channel:\n  p_max: [1, 2]\n").find("channel.p_max = <list>: expected a number"),
            std::string::npos);
  EXPECT_NE(errorOf("world: 5\n").find("expected a mapping"), std::string::npos);
  EXPECT_NE(errorOf("association:\n  every_step: maybe\n").find("expected true or false"), std::string::npos);
  EXPECT_NE(errorOf("channel:\n  plan: private\n").find("must be one of: shared | per_subswarm"), std::string::npos);
}

TEST(Config, InvalidValuesNameFieldAndValue) {
  struct Case {
    const char* yaml;
    const char* expected;
  };
  const Case cases[] = {
      {"world:\n  uavs: 1\n", "test.yaml:2: world.uavs = 1: must be at least 2"},
      {"world:\n  targets: 0\n", "test.yaml:2: world.targets = 0: must be at least 1"},
      {"world:\n  uavs: 4\n  targets: 5\n", "test.yaml:3: world.targets = 5: M must not exceed N = 4"},
      {"channel:\n  p_max: -0.1\n", "test.yaml:2: channel.p_max = -0.1: must be at least 0"},
      {"channel:\n  jammer_power: .nan\n", "test.yaml:2: channel.jammer_power = .nan: must be a finite number"},
      {"channel:\n  nakagami_m: 0.3\n", "test.yaml:2: channel.nakagami_m = 0.3: must be at least 0.5"},
      {"planning:\n  d0_uav: 0\n", "test.yaml:2: planning.d0_uav = 0: must be greater than 0"},
      {"world:\n  obstacles:\n    - {min: [1, 0, 0], max: [0, 1, 1]}\n",
       "test.yaml:3: world.obstacles[0].min = [1, 0, 0] (max [0, 1, 1]): box has min > max on axis x"},
  };
  for (const auto& c : cases) {
    const std::string message = errorOf(c.yaml);
    EXPECT_NE(message.find(c.expected), std::string::npos) << "yaml:\n" << c.yaml << "got: " << message;
  }
}

TEST(Config, SyntaxErrorNamesLine) {
  const std::string message = errorOf("world:\n  uavs: [1, 2\n");
  EXPECT_NE(message.find("test.yaml:"), std::string::npos);
  EXPECT_NE(message.find("YAML syntax error"), std::string::npos) << message;
}

TEST(Config, MissingFileIsAConfigError) { EXPECT_THROW((void)loadScenario("/nonexistent/path.yaml"), ConfigError); }
