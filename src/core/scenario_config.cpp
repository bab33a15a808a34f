#include "swarmtrack/core/config/scenario.hpp"

namespace swarmtrack::config {

ScenarioConfig loadScenario(const std::string& file) { return loadFile<ScenarioConfig>(file); }

}  // namespace swarmtrack::config
