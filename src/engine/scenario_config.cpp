#include "swarmtrack/engine/scenario_config.hpp"
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/world/world.hpp"

namespace swarmtrack {

Scenario::Scenario(config::ScenarioConfig cfg) : config(std::move(cfg)), obstacles(obstacleBoxes(config.world)) {}

}  // namespace swarmtrack

namespace swarmtrack::config {

ScenarioConfig loadScenario(const std::string& file, const std::vector<Override>& overrides) {
  return loadFile<ScenarioConfig>(file, overrides);
}

}  // namespace swarmtrack::config
