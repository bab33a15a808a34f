#include "registry.hpp"

namespace swarmtrack::experiments {

void registerAll(CLI::App& repro, cli::Invocation& invocation) {
  // One line per reproduction target (SPEC §7), added as each lands.
  registerTable3(repro, invocation);
}

}  // namespace swarmtrack::experiments
