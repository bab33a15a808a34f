#include "registry.hpp"

namespace swarmtrack::experiments {

void registerAll(CLI::App& repro, cli::Invocation& invocation) {
  // One line per reproduction target (SPEC §7), added as each lands.
  registerFig6_9(repro, invocation);
}

}  // namespace swarmtrack::experiments
