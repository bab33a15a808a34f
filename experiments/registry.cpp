#include "registry.hpp"

#include "fig13.hpp"

namespace swarmtrack::experiments {

void registerAll(CLI::App& repro, cli::Invocation& invocation) {
  // One line per reproduction target (SPEC §7), added as each lands.
  registerFig13(repro, invocation);
}

}  // namespace swarmtrack::experiments
