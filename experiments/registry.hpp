#pragma once
// Reproduction targets of SPEC §7. Each driver is one file in experiments/
// and registers its own `swarmtrack repro <id>` subcommand here.

#include "commands.hpp"
#include "target.hpp"

namespace swarmtrack::experiments {

/// Adds every target's subcommand to `repro`.
void registerAll(CLI::App& repro, cli::Invocation& invocation);

/// Adds a target described by its driver (name, help, options, run) to `repro`.
void addTarget(CLI::App& repro, cli::Invocation& invocation, const Target& target);

}  // namespace swarmtrack::experiments
