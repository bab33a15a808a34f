#pragma once
// Bulk uniforms: eight xoshiro256++ generators side by side, stepped together
// so that the compiler vectorises them (one generator is a serial chain of
// dependent operations, eight independent lanes are not). Used where a step
// needs many independent draws at once (the channel's fading). Seeded from
// one 64-bit value, lane by lane through a splitmix64 chain, as Rng is.

#include <cstddef>
#include <cstdint>

namespace swarmtrack {

class WideRng {
 public:
  static constexpr std::size_t kLanes = 8;

  explicit WideRng(std::uint64_t seed);

  /// out[i] uniform in (0, 1] (52 random bits; safe to take the logarithm
  /// of) for i < n. Consecutive entries come from consecutive lanes; a last
  /// partial block of eight uses its first lanes and discards the rest.
  void fillUniformPositive(double* out, std::size_t n);

  /// out[i] = u v for independent uniforms u, v in (0, 1) of 32 bits each,
  /// (k + 1/2) / 2^32, both from one 64-bit output: half the generator steps
  /// of two fillUniformPositive values where a product is all that is used
  /// (Gamma draws by the product method). Lanes and blocks as above.
  void fillUniformPairProducts(double* out, std::size_t n);

 private:
  /// Steps every lane `blocks` times, writing eight values per step.
  using StepLanes = void (*)(std::uint64_t*, std::uint64_t*, std::uint64_t*, std::uint64_t*, double*, std::size_t);
  void fill(double* out, std::size_t n, StepLanes step);

  alignas(64) std::uint64_t s0_[kLanes];
  alignas(64) std::uint64_t s1_[kLanes];
  alignas(64) std::uint64_t s2_[kLanes];
  alignas(64) std::uint64_t s3_[kLanes];
};

}  // namespace swarmtrack
