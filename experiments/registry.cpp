#include "registry.hpp"

#include "all.hpp"
#include "fig10_11.hpp"
#include "fig13.hpp"
#include "fig3.hpp"
#include "fig4.hpp"
#include "fig5.hpp"
#include "fig6_9.hpp"
#include "table3.hpp"

namespace swarmtrack::experiments {

void addTarget(CLI::App& repro, cli::Invocation& invocation, const Target& target) {
  auto* command = repro.add_subcommand(target.name, target.help);
  Run run = target.addOptions(*command);
  command->callback([&invocation, run] {
    invocation.run = [run] {
      run();
      return cli::kExitOk;
    };
  });
}

void registerAll(CLI::App& repro, cli::Invocation& invocation) {
  // One line per reproduction target (SPEC §7).
  addTarget(repro, invocation, table3::target());
  addTarget(repro, invocation, fig3::target());
  addTarget(repro, invocation, fig4::target());
  addTarget(repro, invocation, fig5::target());
  addTarget(repro, invocation, fig6_9::target());
  addTarget(repro, invocation, fig10_11::target());
  addTarget(repro, invocation, fig13::target());
  addTarget(repro, invocation, all::target());
}

}  // namespace swarmtrack::experiments
