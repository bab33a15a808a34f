// libFuzzer target: YAML text -> resolved scenario.
// The input is written to a file and read by config::loadScenario, the path
// every CLI command takes: the screen of safe_yaml.hpp, the layering, the
// reader and every validate(). A config that reads must build its Scenario
// (or reject its buildings file with a ConfigError) and print as YAML that
// reads back to the same config. Bad input must be a
// ConfigError; anything else (another exception, a sanitizer report, a
// crash, an input slower than libFuzzer's -timeout) is a finding.
#include "swarmtrack/core/config/archive.hpp"
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/engine/scenario_config.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

const std::string& inputPath() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir != nullptr ? dir : "/tmp") + "/swarmtrack-fuzz-" + std::to_string(::getpid()) + ".yaml";
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmtrack;
  std::FILE* file = std::fopen(inputPath().c_str(), "wb");
  if (file == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, file) != size) std::abort();
  std::fclose(file);
  config::ScenarioConfig cfg;
  try {
    cfg = config::loadScenario(inputPath());
    // Building the world reads world.buildings.geojson, whose content can
    // be bad input too (a ConfigError naming the file and the feature).
    const Scenario scenario(cfg);
  } catch (const config::ConfigError&) {
    return 0;
  }
  const std::string text = config::toYaml(cfg);
  if (!(config::loadString<config::ScenarioConfig>(text, "<dump>") == cfg)) {
    std::fprintf(stderr, "the printed config does not read back to the same config:\n%s\n", text.c_str());
    std::abort();
  }
  return 0;
}
