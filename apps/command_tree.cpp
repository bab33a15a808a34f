// The commands that read user input (everything but `repro` and `view`), in
// the order `--help` lists them (main(), the CLI fuzz target and the Python
// module's cli()), and the parse main() and cli() share.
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

std::optional<int> parseCommandLine(CLI::App& app, const Invocation& invocation, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
  if (!invocation.run) return kExitBadInput;
  return std::nullopt;
}

}  // namespace swarmtrack::cli
