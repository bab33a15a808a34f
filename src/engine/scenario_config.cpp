#include "swarmtrack/engine/scenario_config.hpp"
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/world/world.hpp"

#include <filesystem>

namespace swarmtrack {

namespace {

config::ScenarioConfig scaled(config::ScenarioConfig cfg) {
  cfg.world = scaledWorld(std::move(cfg.world));
  return cfg;
}

}  // namespace

Scenario::Scenario(config::ScenarioConfig cfg)
    : config(scaled(std::move(cfg))), obstacles(worldObstacles(config.world)) {}

}  // namespace swarmtrack

namespace swarmtrack::config {

ScenarioConfig loadScenario(const std::string& file, const std::vector<Override>& overrides,
                            const ExtraChoices& extra) {
  ScenarioConfig cfg = loadFile<ScenarioConfig>(file, overrides, extra);
  // world.buildings.geojson is relative to the scenario file.
  std::string& geojson = cfg.world.buildings.geojson;
  if (!geojson.empty() && std::filesystem::path(geojson).is_relative()) {
    geojson =
        std::filesystem::absolute(std::filesystem::path(file).parent_path() / geojson).lexically_normal().string();
  }
  return cfg;
}

}  // namespace swarmtrack::config
