#pragma once
// F13 (SPEC §7): Fig. 13a/13b, a single UAV in 2-D, APF variants vs RRT.

#include "commands.hpp"

namespace swarmtrack::experiments {

/// Adds `repro fig13 [--out DIR] [--seed S] [--no-plot]`.
void registerFig13(CLI::App& repro, cli::Invocation& invocation);

}  // namespace swarmtrack::experiments
