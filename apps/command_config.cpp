// `swarmtrack config FILE`: the fully resolved scenario (defaults filled in).
#include "commands.hpp"

#include "swarmtrack/core/config/archive.hpp"
#include "swarmtrack/engine/scenario_config.hpp"

#include <iostream>

namespace swarmtrack::cli {

void addConfigCommand(CLI::App& app, Invocation& invocation) {
  auto* command = app.add_subcommand("config", "Print the fully resolved scenario config (reads back identically)");
  auto file = std::make_shared<std::string>();
  auto defaults = std::make_shared<bool>(false);
  command->add_option("file", *file, "scenario YAML file");
  command->add_flag("--defaults", *defaults, "print the built-in defaults instead of a file");
  command->callback([&invocation, file, defaults] {
    invocation.run = [file, defaults] {
      if (!*defaults && file->empty()) throw config::ConfigError("config: give a scenario FILE or --defaults");
      const config::ScenarioConfig scenario = *defaults ? config::ScenarioConfig{} : config::loadScenario(*file);
      std::cout << config::toYaml(scenario);
      return kExitOk;
    };
  });
}

}  // namespace swarmtrack::cli
