// `swarmtrack config FILE [--set key=value]...`: the fully resolved scenario
// (its bases merged, the overrides applied, defaults filled in).
#include "commands.hpp"

#include "swarmtrack/core/config/archive.hpp"
#include "swarmtrack/engine/scenario_config.hpp"

#include <iostream>

namespace swarmtrack::cli {

void addConfigCommand(CLI::App& app, Invocation& invocation) {
  auto* command = app.add_subcommand("config", "Print the fully resolved scenario config (reads back identically)");
  auto file = std::make_shared<std::string>();
  auto defaults = std::make_shared<bool>(false);
  auto sets = std::make_shared<std::vector<std::string>>();
  command->add_option("file", *file, "scenario YAML file");
  command->add_flag("--defaults", *defaults, "print the built-in defaults instead of a file");
  addSetOption(command, *sets);
  command->callback([&invocation, file, defaults, sets] {
    invocation.run = [file, defaults, sets, extra = extraChoices(invocation)] {
      if (!*defaults && file->empty()) throw config::ConfigError("config: give a scenario FILE or --defaults");
      if (*defaults && !sets->empty()) throw config::ConfigError("config: --set applies to a FILE, not --defaults");
      const config::ScenarioConfig scenario =
          *defaults ? config::ScenarioConfig{} : config::loadScenario(*file, parseOverrides(*sets), extra);
      std::cout << config::toYaml(scenario);
      return kExitOk;
    };
  });
}

}  // namespace swarmtrack::cli
