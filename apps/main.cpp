// swarmtrack: command-line front end.
#include "commands.hpp"
#include "guard.hpp"

#include <iostream>

int main(int argc, char** argv) {
  using namespace swarmtrack;
  CLI::App app{"swarmtrack: UAV swarms tracking moving targets under jamming (simulator and paper reproduction)"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print help for every command");
  cli::Invocation invocation;
  cli::addConfigCommand(app, invocation);
  cli::addScenarioCommand(app, invocation);
  cli::addListCommand(app, invocation);
  cli::addRunCommand(app, invocation);
  cli::addSweepCommand(app, invocation);
  cli::addMergeCommand(app, invocation);
  cli::addReproCommand(app, invocation);
  cli::addViewCommand(app, invocation);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return cli::kExitBadInput;
  }
  if (!invocation.run) return cli::kExitBadInput;
  return cli::runGuarded(invocation.run, std::cerr);
}
