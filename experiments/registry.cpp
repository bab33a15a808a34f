#include "registry.hpp"

#include "fig13.hpp"

namespace swarmtrack::experiments {

void registerAll(CLI::App& repro, cli::Invocation& invocation) {
  // One line per reproduction target (SPEC §7).
  registerTable3(repro, invocation);
  registerFig3(repro, invocation);
  registerFig4(repro, invocation);
  registerFig5(repro, invocation);
  registerFig6_9(repro, invocation);
  registerFig10_11(repro, invocation);
  registerFig13(repro, invocation);
  registerReproAll(repro, invocation);
}

}  // namespace swarmtrack::experiments
