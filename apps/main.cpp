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
  if (const auto stop = cli::parseCommandLine(app, invocation, argc, argv)) return *stop;
  return cli::runGuarded(invocation.run, std::cerr);
}
