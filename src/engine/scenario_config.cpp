#include "swarmtrack/engine/scenario_config.hpp"
#include "swarmtrack/core/config/safe_yaml.hpp"
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/world/world.hpp"

#include <filesystem>
#include <fstream>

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

namespace {

bool readableFile(const std::string& path) {
  std::error_code error;
  return std::filesystem::is_regular_file(path, error) && std::ifstream(path, std::ios::binary).good();
}

}  // namespace

// The scenario's name names output folders (sweep), so it is never a path:
// checked here, with the line (or flag) that set it (docs/reliability.md).
ScenarioConfig loadScenario(const std::string& file, const std::vector<Override>& overrides,
                            const ExtraChoices& extra) {
  ReadContext context{file, {}, {}, extra};
  YAML::Node root = layeredDocument(file, overrides, context);
  ScenarioConfig value{};
  YamlReader::readStruct(root, "", context, value);
  if (!isSafeFileName(value.name)) {
    const auto mark = context.marks.find("name");
    std::string shown;  // printable: a NUL or a newline in the name must not cut or break the message
    for (const char c : value.name.substr(0, 120)) {
      const auto byte = static_cast<unsigned char>(c);
      shown += byte >= 0x20 && byte < 0x7F
                   ? std::string(1, c)
                   : "\\x" + std::string(1, "0123456789ABCDEF"[byte >> 4]) + "0123456789ABCDEF"[byte & 15];
    }
    if (value.name.size() > 120) shown += "...";
    throw ConfigError(context.where("name", mark == context.marks.end() ? YAML::Mark::null_mark() : mark->second) +
                      ": name = " + shown +
                      ": names output folders, so it must be 1-100 letters, digits, '.', '_' or '-', not "
                      "starting with '.'");
  }
  // world.buildings.geojson is relative to the scenario file, and read when
  // the world is built: a file that cannot be read is reported here, at its line.
  std::string& geojson = value.world.buildings.geojson;
  const std::string given = geojson;
  if (!geojson.empty() && std::filesystem::path(geojson).is_relative()) {
    geojson =
        std::filesystem::absolute(std::filesystem::path(file).parent_path() / geojson).lexically_normal().string();
  }
  if (!geojson.empty() && !readableFile(geojson)) {
    const auto mark = context.marks.find("world.buildings.geojson");
    throw ConfigError(
        context.where("world.buildings.geojson", mark == context.marks.end() ? YAML::Mark::null_mark() : mark->second) +
        ": world.buildings.geojson = " + given + ": cannot read " + geojson +
        " (a relative path is from the scenario's folder)");
  }
  return value;
}

}  // namespace swarmtrack::config
