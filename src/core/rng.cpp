#include "swarmtrack/core/rng.hpp"

namespace swarmtrack {

Rng::Rng(std::uint64_t seed) {
  std::uint64_t s = seed;
  for (auto& word : state_) word = splitmix64(s);
}

Rng Rng::stream(std::uint64_t seed, std::uint64_t run, std::string_view purpose) {
  std::uint64_t s = seed;
  std::uint64_t mixed = splitmix64(s);
  s = mixed ^ run;
  mixed = splitmix64(s);
  s = mixed ^ fnv1a64(purpose);
  return Rng(splitmix64(s));
}

Rng Rng::derive(std::uint64_t salt) const {
  std::uint64_t s = state_[0] ^ rotl(state_[1], 17) ^ rotl(state_[2], 31) ^ rotl(state_[3], 47);
  s ^= splitmix64(salt);
  return Rng(splitmix64(s));
}

namespace {
__extension__ using Uint128 = unsigned __int128;
}  // namespace

std::uint64_t Rng::uniformIndex(std::uint64_t n) {
  // Lemire (2019): rejection on the low word keeps the draw unbiased.
  Uint128 product = static_cast<Uint128>((*this)()) * n;
  auto low = static_cast<std::uint64_t>(product);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;
    while (low < threshold) {
      product = static_cast<Uint128>((*this)()) * n;
      low = static_cast<std::uint64_t>(product);
    }
  }
  return static_cast<std::uint64_t>(product >> 64);
}

double Rng::normal() {
  if (hasSpareNormal_) {
    hasSpareNormal_ = false;
    return spareNormal_;
  }
  double u = 0.0;
  double v = 0.0;
  double s = 0.0;
  do {
    u = 2.0 * uniform01() - 1.0;
    v = 2.0 * uniform01() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double factor = std::sqrt(-2.0 * std::log(s) / s);
  spareNormal_ = v * factor;
  hasSpareNormal_ = true;
  return u * factor;
}

}  // namespace swarmtrack
