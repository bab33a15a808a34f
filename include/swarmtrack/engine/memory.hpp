#pragma once
// The memory a run needs, estimated from its config before anything is
// allocated, and what this machine allows.

#include "swarmtrack/engine/scenario.hpp"

#include <cstddef>
#include <string>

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

/// Throws config::ConfigError naming the estimate when it exceeds the limit:
/// availableMemory(), or the one set by setMemoryLimit (the CLI's --max-memory).
void checkRunMemory(const config::ScenarioConfig& config);

/// Replaces availableMemory() as the limit of checkRunMemory for the whole
/// process (0: back to availableMemory()). Set once, before any run starts.
void setMemoryLimit(std::size_t bytes);

/// "8G", "512M", "64k" or a number of bytes (k, M, G, T: powers of 1024) as
/// bytes; config::ConfigError naming `flag` for anything else or 0.
std::size_t parseMemorySize(const std::string& text, const std::string& flag);

}  // namespace swarmtrack
