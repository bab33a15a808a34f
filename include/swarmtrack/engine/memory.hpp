#pragma once
// The memory a run needs, estimated from its config before anything is
// allocated, and what this machine allows.

#include "swarmtrack/engine/scenario.hpp"

#include <cstddef>

namespace swarmtrack {

/// Estimated bytes of one run: per UAV (state, links, trees, the slot's
/// prediction of Y + 1 positions, goals and receivers, recorded
/// trajectories) times N, plus per-target and fixed parts. All of it is
/// O(N): nothing is N^2.
struct MemoryEstimate {
  std::size_t bytesPerUav = 0;
  std::size_t total = 0;
};
MemoryEstimate estimateRunMemory(const config::ScenarioConfig& config);

/// The smaller of the physical memory and the address-space limit (RLIMIT_AS), bytes.
std::size_t availableMemory();

/// Throws config::ConfigError naming the estimate when it exceeds availableMemory().
void checkRunMemory(const config::ScenarioConfig& config);

}  // namespace swarmtrack
