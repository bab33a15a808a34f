#include "swarmtrack/engine/scenario_config.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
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

// ---- Layers: `base:` files and `--set` overrides ----

namespace {

std::filesystem::path layersDirectory() {
  const auto dir = std::filesystem::temp_directory_path() / ("swarmtrack-layers-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "sub");
  return dir;
}

void writeFile(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string loadError(const std::string& file, const std::vector<Override>& overrides = {}) {
  try {
    (void)loadScenario(file, overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

Override set(const std::string& text) { return parseOverride(text, "--set"); }

}  // namespace

TEST(ConfigLayers, TheFourApproachFilesResolveAsTheirFullCopies) {
  // tests/core/data/full/ keeps each approach as a complete file (as it was
  // before it started from paper.yaml); both must give the same config.
  for (const char* name : {"dynamic", "coop06", "fpc", "uniform"}) {
    const ScenarioConfig layered = loadScenario(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    const ScenarioConfig full = loadScenario(std::string(SWARMTRACK_TEST_DIR) + "/core/data/full/" + name + ".yaml");
    EXPECT_EQ(layered, full) << name;
    EXPECT_EQ(toYaml(layered), toYaml(full)) << name;
    EXPECT_EQ(layered.name, name);
  }
}

TEST(ConfigLayers, BaseIsRelativeToTheFileAndMergesMappingsKeyByKey) {
  const auto dir = layersDirectory();
  writeFile(dir / "sub" / "base.yaml",
            "name: base\nworld:\n  uavs: 30\n  targets: 3\n  obstacles:\n    - {min: [0, 0, 0], max: [1, 1, 1]}\n"
            "time:\n  slots: 4\n");
  writeFile(dir / "sub" / "middle.yaml", "base: base.yaml\nworld:\n  targets: 2\n");
  writeFile(dir / "top.yaml", "base: sub/middle.yaml\nname: top\nworld:\n  obstacles: []\n");
  const ScenarioConfig c = loadScenario((dir / "top.yaml").string());
  EXPECT_EQ(c.name, "top");
  EXPECT_EQ(c.world.uavs, 30);             // from base.yaml
  EXPECT_EQ(c.world.targets, 2);           // middle.yaml over base.yaml
  EXPECT_TRUE(c.world.obstacles.empty());  // a list replaces, it does not merge
  EXPECT_EQ(c.time.slots, 4);
  EXPECT_EQ(c.time.subslots, ScenarioConfig{}.time.subslots);  // untouched: the default
}

TEST(ConfigLayers, ErrorsNameTheFileAndLineTheValueCameFrom) {
  const auto dir = layersDirectory();
  writeFile(dir / "sub" / "base.yaml", "world:\n  uavs: 30\n  targets: 3\n");
  writeFile(dir / "top.yaml", "base: sub/base.yaml\nworld:\n  uavs: 2\n");
  // targets (3) from base.yaml line 3 no longer fits uavs (2) from top.yaml.
  EXPECT_NE(loadError((dir / "top.yaml").string()).find("sub/base.yaml:3: world.targets = 3: M must not exceed N = 2"),
            std::string::npos)
      << loadError((dir / "top.yaml").string());
  writeFile(dir / "bad.yaml", "base: sub/base.yaml\n\nworld:\n  uvas: 2\n");
  const std::string unknown = loadError((dir / "bad.yaml").string());
  EXPECT_NE(unknown.find("bad.yaml:4: unknown key 'world.uvas' (did you mean 'uavs'?)"), std::string::npos) << unknown;
}

TEST(ConfigLayers, CyclesAndMissingBasesAreErrors) {
  const auto dir = layersDirectory();
  writeFile(dir / "a.yaml", "base: b.yaml\n");
  writeFile(dir / "b.yaml", "name: b\nbase: a.yaml\n");
  const std::string cycle = loadError((dir / "a.yaml").string());
  EXPECT_NE(cycle.find("b.yaml:2: base = a.yaml: the bases form a cycle"), std::string::npos) << cycle;
  writeFile(dir / "self.yaml", "base: self.yaml\n");
  EXPECT_NE(loadError((dir / "self.yaml").string()).find("cycle"), std::string::npos);
  writeFile(dir / "missing.yaml", "base: nowhere.yaml\n");
  EXPECT_NE(loadError((dir / "missing.yaml").string()).find("missing.yaml:1: base = nowhere.yaml: cannot open"),
            std::string::npos);
  writeFile(dir / "list.yaml", "base: [a.yaml]\n");
  EXPECT_NE(loadError((dir / "list.yaml").string()).find("expected a file name"), std::string::npos);
}

TEST(ConfigLayers, OverridesAreCheckedLikeTheFileAndNameTheFlag) {
  const std::string paper = std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/paper.yaml";
  const ScenarioConfig c = loadScenario(paper, {set("planning.k_att=2.5"), set("world.deployment={kind: uniform}"),
                                                set("world.uavs=40"), set("world.uavs=50")});
  EXPECT_DOUBLE_EQ(c.planning.k_att, 2.5);
  EXPECT_EQ(c.world.deployment.kind, DeploymentKind::kUniform);
  EXPECT_DOUBLE_EQ(c.world.deployment.sigma, 5.72);  // a mapping merges: the file's other keys stay
  EXPECT_EQ(c.world.uavs, 50);                       // later overrides win
  struct Case {
    const char* flag;
    const char* expected;
  };
  for (const Case& e : {Case{"planning.k_att=abc", "--set planning.k_att=abc: planning.k_att = abc: expected a number"},
                        Case{"planning.k_at=2",
                             "--set planning.k_at=2: unknown key 'planning.k_at' (did you mean "
                             "'k_att'?)"},
                        Case{"world.uavs=1", "--set world.uavs=1: world.uavs = 1: must be at least 2"},
                        Case{"world.step_length=5", "--set world.step_length=5: world.step_length = 5: L / dt"},
                        Case{"power.policy=jamfgg", "did you mean 'jamfg'?"},
                        Case{"world.uavs=[1,", "--set world.uavs=[1,: world.uavs = [1,: YAML syntax error"}}) {
    const std::string message = loadError(paper, {set(e.flag)});
    EXPECT_NE(message.find(e.expected), std::string::npos) << e.flag << ": " << message;
  }
}

TEST(ConfigLayers, MalformedOverridesAreRejectedBeforeReading) {
  for (const char* text : {"world.uavs", "=3", "world..uavs=3", "world.uavs[0]=3", "base=paper.yaml"}) {
    try {
      (void)set(text);
      ADD_FAILURE() << text << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()).find("--set " + std::string(text)), 0u) << e.what();
    }
  }
}
