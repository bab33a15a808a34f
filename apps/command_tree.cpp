// The commands that read user input (everything but `repro` and `view`), in
// the order `--help` lists them: shared by main() and the CLI fuzz target.
#include "commands.hpp"

#include "swarmtrack/engine/engine.hpp"

namespace swarmtrack::cli {

config::ExtraChoices extraChoices(const Invocation& invocation) {
  return invocation.variants ? invocation.variants->choices() : config::ExtraChoices{};
}

void addInputCommands(CLI::App& app, Invocation& invocation) {
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print help for every command");
  addConfigCommand(app, invocation);
  addScenarioCommand(app, invocation);
  addListCommand(app, invocation);
  addRunCommand(app, invocation);
  addSweepCommand(app, invocation);
  addMergeCommand(app, invocation);
}

}  // namespace swarmtrack::cli
