// `swarmtrack repro <target>`: regenerate one reproduction target (SPEC §7).
#include "commands.hpp"
#include "registry.hpp"

namespace swarmtrack::cli {

void addReproCommand(CLI::App& app, Invocation& invocation) {
  auto* repro = app.add_subcommand("repro", "Reproduce a table or figure of the paper (SPEC §7)");
  repro->require_subcommand(1);
  experiments::registerAll(*repro, invocation);
}

}  // namespace swarmtrack::cli
