#pragma once
// Reproduction targets of SPEC §7. Each driver is one file in experiments/
// and registers its own `swarmtrack repro <id>` subcommand here.

#include "commands.hpp"

namespace swarmtrack::experiments {

/// Adds every target's subcommand to `repro`.
void registerAll(CLI::App& repro, cli::Invocation& invocation);

/// F6-9 (experiments/fig6_9.cpp).
void registerFig6_9(CLI::App& repro, cli::Invocation& invocation);

}  // namespace swarmtrack::experiments
