// `swarmtrack repro <target>`: regenerate one reproduction target (SPEC §7).
// The targets, their options and what they run come from experiments/.
#include "commands.hpp"
#include "target.hpp"

namespace swarmtrack::cli {

void addReproCommand(CLI::App& app, Invocation& invocation) {
  auto* repro = app.add_subcommand("repro", "Reproduce a table or figure of the paper (SPEC §7)");
  repro->require_subcommand(1);
  for (const experiments::Target& target : experiments::targets()) {
    auto* command = repro->add_subcommand(target.name, target.help);
    experiments::Run run = target.addOptions(*command);
    command->callback([&invocation, run] {
      invocation.run = [run] {
        run();
        return kExitOk;
      };
    });
  }
}

}  // namespace swarmtrack::cli
