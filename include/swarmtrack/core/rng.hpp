#pragma once
// Explicit random number generators. There is no global generator: every
// random function takes an `Rng&`.
//
// Stream scheme: a run's streams are derived from (seed, run index, purpose),
//   state = splitmix64 chain of (seed, run, fnv1a64(purpose), stream salt),
// so each component (deployment, fading, energies, ...) has its own stream and
// a run's numbers do not depend on how many threads run it or in what order.
// The generator is xoshiro256++ (Blackman & Vigna), fast and well tested; the
// distributions below are written out here (not std::*_distribution), so the
// numbers are the same with any standard library.

#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>

namespace swarmtrack {

/// 64-bit FNV-1a hash of a purpose name; constexpr so names cost nothing.
constexpr std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

/// One step of splitmix64: a bijective mixer used to seed and derive streams.
constexpr std::uint64_t splitmix64(std::uint64_t& state) {
  state += 0x9e3779b97f4a7c15ULL;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class Rng {
 public:
  using result_type = std::uint64_t;

  /// A generator seeded from one 64-bit value (expanded with splitmix64).
  explicit Rng(std::uint64_t seed = 0);

  /// The stream for (seed, run, purpose); see the scheme above.
  static Rng stream(std::uint64_t seed, std::uint64_t run, std::string_view purpose);

  /// A child stream of this one, for sub-components (e.g. one per UAV).
  /// Does not advance this generator.
  [[nodiscard]] Rng derive(std::uint64_t salt) const;

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }

  /// Next raw 64-bit value (xoshiro256++).
  result_type operator()() {
    const std::uint64_t result = rotl(state_[0] + state_[3], 23) + state_[0];
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  /// Uniform in [0, 1), 53 random bits.
  double uniform01() { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }
  /// Uniform in (0, 1]: safe to take the logarithm of.
  double uniformPositive() { return static_cast<double>(((*this)() >> 11) + 1) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// Uniform integer in [0, n), n > 0 (Lemire's multiply-shift, unbiased).
  std::uint64_t uniformIndex(std::uint64_t n);
  /// Standard normal (Marsaglia polar method; the spare value is kept).
  double normal();

  /// The full state, for hashing in determinism tests.
  [[nodiscard]] const std::array<std::uint64_t, 4>& state() const { return state_; }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  std::array<std::uint64_t, 4> state_{};
  double spareNormal_ = 0.0;
  bool hasSpareNormal_ = false;
};

}  // namespace swarmtrack
