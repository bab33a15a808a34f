#include "swarmtrack/core/wide_rng.hpp"

#include "swarmtrack/core/rng.hpp"

#include <bit>

namespace swarmtrack {

WideRng::WideRng(std::uint64_t seed) {
  std::uint64_t state = seed;
  for (std::size_t l = 0; l < kLanes; ++l) {
    s0_[l] = splitmix64(state);
    s1_[l] = splitmix64(state);
    s2_[l] = splitmix64(state);
    s3_[l] = splitmix64(state);
  }
}

namespace {

constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// `blocks` xoshiro256++ steps of every lane, block b's outputs at out[8b..8b+7]
// as uniforms in (0, 1]: 52 bits under the exponent of 1 give [1, 2), and
// 2 - u is exact.
__attribute__((target_clones("avx512f", "avx2", "default"))) void stepLanes(std::uint64_t* s0, std::uint64_t* s1,
                                                                            std::uint64_t* s2, std::uint64_t* s3,
                                                                            double* out, std::size_t blocks) {
  constexpr std::size_t kLanes = WideRng::kLanes;
  std::uint64_t a[kLanes], b[kLanes], c[kLanes], d[kLanes];
  for (std::size_t l = 0; l < kLanes; ++l) {
    a[l] = s0[l];
    b[l] = s1[l];
    c[l] = s2[l];
    d[l] = s3[l];
  }
  for (std::size_t block = 0; block < blocks; ++block) {
    double* o = out + block * kLanes;
    for (std::size_t l = 0; l < kLanes; ++l) {
      const std::uint64_t result = rotl(a[l] + d[l], 23) + a[l];
      const std::uint64_t t = b[l] << 17;
      c[l] ^= a[l];
      d[l] ^= b[l];
      b[l] ^= c[l];
      a[l] ^= d[l];
      c[l] ^= t;
      d[l] = rotl(d[l], 45);
      o[l] = 2.0 - std::bit_cast<double>((result >> 12) | 0x3ff0000000000000ULL);
    }
  }
  for (std::size_t l = 0; l < kLanes; ++l) {
    s0[l] = a[l];
    s1[l] = b[l];
    s2[l] = c[l];
    s3[l] = d[l];
  }
}

}  // namespace

void WideRng::fillUniformPositive(double* out, std::size_t n) {
  const std::size_t whole = n / kLanes;
  stepLanes(s0_, s1_, s2_, s3_, out, whole);
  if (whole * kLanes < n) {
    double block[kLanes];
    stepLanes(s0_, s1_, s2_, s3_, block, 1);
    for (std::size_t i = whole * kLanes, l = 0; i < n; ++i, ++l) out[i] = block[l];
  }
}

}  // namespace swarmtrack
