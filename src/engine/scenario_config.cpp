#include "swarmtrack/engine/scenario_config.hpp"
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/world/world.hpp"

namespace swarmtrack {

namespace {

config::ScenarioConfig scaled(config::ScenarioConfig cfg) {
  cfg.world = scaledWorld(std::move(cfg.world));
  return cfg;
}

}  // namespace

Scenario::Scenario(config::ScenarioConfig cfg)
    : config(scaled(std::move(cfg))), obstacles(obstacleBoxes(config.world)) {}

}  // namespace swarmtrack

namespace swarmtrack::config {

ScenarioConfig loadScenario(const std::string& file, const std::vector<Override>& overrides,
                            const ExtraChoices& extra) {
  return loadFile<ScenarioConfig>(file, overrides, extra);
}

}  // namespace swarmtrack::config
