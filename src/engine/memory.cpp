#include "swarmtrack/engine/memory.hpp"

#include "swarmtrack/channel/gain.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace swarmtrack {

namespace {

// Per UAV, outside the prediction: world positions, goals, estimates, truth,
// the planner's output and state, links, energies, channel labels, the
// interference tree and cell lists. Peak RSS of the large scenario at
// N = 1e5, Y = 100 was 723 MB = 7.2 kB per UAV, of which the prediction
// below is 5.25 kB: about 2 kB for the rest.
constexpr std::size_t kStateBytesPerUav = 2000;
// The prediction keeps, per sub-slot y = 0..Y, positions and goals (2 x 24 B)
// and receivers (4 B).
constexpr std::size_t kPredictionBytesPerUavSubslot = 2 * 24 + 4;
constexpr std::size_t kFixedBytes = std::size_t{64} << 20;  // binary, libraries, small tables

std::string gigabytes(std::size_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f GB", static_cast<double>(bytes) / 1e9);
  return text;
}

}  // namespace

MemoryEstimate estimateRunMemory(const config::ScenarioConfig& config) {
  const auto n = static_cast<std::size_t>(std::max(config.world.uavs, 0));
  const auto subslots = static_cast<std::size_t>(std::max(config.time.subslots, 1));
  const auto samples = static_cast<std::size_t>(std::max(config.time.max_steps, 1)) /
                           static_cast<std::size_t>(std::max(config.engine.trajectory_decimation, 1)) +
                       2;
  const std::size_t recorded =
      samples * 48 / static_cast<std::size_t>(std::max(config.engine.trajectory_uav_stride, 1));
  MemoryEstimate estimate;
  estimate.bytesPerUav = kStateBytesPerUav + (subslots + 1) * kPredictionBytesPerUavSubslot + recorded;
  // The exact sum draws a step's fading in one table, one draw per receiver row
  // and source: N (N + M) doubles (the reference mode, exact or auto below tree_above).
  if (!ChannelParams::fromConfig(config.channel).useTree(n)) {
    estimate.bytesPerUav += (n + static_cast<std::size_t>(std::max(config.world.targets, 0))) * sizeof(double);
  }
  estimate.total = kFixedBytes + n * estimate.bytesPerUav;
  return estimate;
}

std::size_t availableMemory() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGE_SIZE);
  std::size_t available = pages > 0 && pageSize > 0
                              ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(pageSize)
                              : ~std::size_t{0};
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    available = std::min(available, static_cast<std::size_t>(limit.rlim_cur));
  }
  return available;
}

void checkRunMemory(const config::ScenarioConfig& config) {
  const MemoryEstimate estimate = estimateRunMemory(config);
  const std::size_t available = availableMemory();
  if (estimate.total <= available) return;
  throw config::ConfigError("world.uavs = " + std::to_string(config.world.uavs) + ": a run needs an estimated " +
                            gigabytes(estimate.total) + " (" + std::to_string(estimate.bytesPerUav) +
                            " B per UAV), more than the " + gigabytes(available) +
                            " this machine allows (physical memory, RLIMIT_AS)");
}

}  // namespace swarmtrack
