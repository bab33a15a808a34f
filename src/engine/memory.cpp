#include "swarmtrack/engine/memory.hpp"

#include "swarmtrack/channel/gain.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace swarmtrack {

namespace {

// Per UAV, outside the prediction: world positions, goals, estimates, truth,
// the planner's output and state, links, energies, channel labels, the
// interference tree and cell lists. Peak RSS of the large scenario at
// N = 1e5, Y = 100, unstrided, was 723 MB = 7.2 kB per UAV, of which the
// prediction below is 5.25 kB: about 2 kB for the rest. At N = 1e6 with the
// prediction strided by 10 it was 2.52 GB (estimate 2.57 kB per UAV).
constexpr std::size_t kStateBytesPerUav = 2000;
// The prediction keeps, per predicted move (every sub-slot, or one per
// engine.prediction_stride), positions and goals (2 x 24 B) and receivers (4 B).
constexpr std::size_t kPredictionBytesPerUavMove = 2 * 24 + 4;
constexpr std::size_t kFixedBytes = std::size_t{64} << 20;  // binary, libraries, small tables

std::string gigabytes(std::size_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f GB", static_cast<double>(bytes) / 1e9);
  return text;
}

std::atomic<std::size_t>& memoryLimit() {
  static std::atomic<std::size_t> limit{0};
  return limit;
}

}  // namespace

MemoryEstimate estimateRunMemory(const config::ScenarioConfig& config) {
  const auto n = static_cast<std::size_t>(std::max(config.world.uavs, 0));
  const auto stride = static_cast<std::size_t>(config.engine.predictionStrideFor(config.world.uavs));
  const auto moves = (static_cast<std::size_t>(std::max(config.time.subslots, 1)) + stride - 1) / stride;
  const auto samples = static_cast<std::size_t>(std::max(config.time.max_steps, 1)) /
                           static_cast<std::size_t>(std::max(config.engine.trajectory_decimation, 1)) +
                       2;
  const std::size_t recorded =
      samples * 48 / static_cast<std::size_t>(std::max(config.engine.trajectory_uav_stride, 1));
  MemoryEstimate estimate;
  estimate.bytesPerUav = kStateBytesPerUav + (moves + 1) * kPredictionBytesPerUavMove + recorded;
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

void setMemoryLimit(std::size_t bytes) { memoryLimit().store(bytes); }

std::size_t parseMemorySize(const std::string& text, const std::string& flag) {
  std::uint64_t number = 0;
  const char* end = text.data() + text.size();
  auto [last, ec] = std::from_chars(text.data(), end, number);
  int shift = 0;
  if (ec == std::errc() && last + 1 == end) {
    const std::string_view units = "kMGT";
    const auto unit = units.find(*last == 'K' ? 'k' : *last);
    shift = unit == std::string_view::npos ? -1 : 10 * static_cast<int>(unit + 1);
  } else if (ec != std::errc() || last != end) {
    shift = -1;
  }
  if (shift < 0 || number == 0 || number > (std::uint64_t{1} << (60 - shift))) {
    throw config::ConfigError(flag + " = " + text +
                              ": expected a size such as 8G, 512M, 64k or bytes (more than 0, "
                              "at most 1024P)");
  }
  return static_cast<std::size_t>(number << shift);
}

void checkRunMemory(const config::ScenarioConfig& config) {
  const MemoryEstimate estimate = estimateRunMemory(config);
  const std::size_t chosen = memoryLimit().load();
  const std::size_t available = chosen != 0 ? chosen : availableMemory();
  if (estimate.total <= available) return;
  throw config::ConfigError("world.uavs = " + std::to_string(config.world.uavs) + ": a run needs an estimated " +
                            gigabytes(estimate.total) + " (" + std::to_string(estimate.bytesPerUav) +
                            " B per UAV), more than the " + gigabytes(available) +
                            (chosen != 0 ? " of --max-memory" : " this machine allows (physical memory, RLIMIT_AS)") +
                            (chosen != 0 ? "" : "; --max-memory overrides the limit"));
}

}  // namespace swarmtrack
