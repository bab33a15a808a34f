// swarmtrack: command-line front end.
#include "commands.hpp"
#include "guard.hpp"

#include <iostream>

int main(int argc, char** argv) {
  using namespace swarmtrack;
  CLI::App app{"swarmtrack: UAV swarms tracking moving targets under jamming (simulator and paper reproduction)"};
  cli::Invocation invocation;
  cli::addInputCommands(app, invocation);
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
