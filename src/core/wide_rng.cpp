#include "swarmtrack/core/wide_rng.hpp"

#include "swarmtrack/core/cpu_clones.hpp"
#include "swarmtrack/core/rng.hpp"

#include <cstring>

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

// Eight 64-bit lanes as one GCC vector: the compiler lowers each operation
// to the widest instructions of the clone (one AVX-512 register, two AVX2, four SSE2).
using Lanes = std::uint64_t __attribute__((vector_size(64)));

using DoubleLanes = double __attribute__((vector_size(64)));

// `blocks` xoshiro256++ steps of every lane; block b's outputs go to
// out[8b..8b+7] as uniforms in (0, 1]: 52 random bits under the exponent of 1
// make a double u in [1, 2), and 2 - u is exact.
SWARMTRACK_CPU_CLONES void stepLanes(std::uint64_t* s0, std::uint64_t* s1, std::uint64_t* s2, std::uint64_t* s3,
                                     double* out, std::size_t blocks) {
  Lanes a;
  Lanes b;
  Lanes c;
  Lanes d;
  std::memcpy(&a, s0, sizeof(Lanes));
  std::memcpy(&b, s1, sizeof(Lanes));
  std::memcpy(&c, s2, sizeof(Lanes));
  std::memcpy(&d, s3, sizeof(Lanes));
  for (std::size_t block = 0; block < blocks; ++block) {
    const Lanes sum = a + d;
    const Lanes result = ((sum << 23) | (sum >> 41)) + a;
    const Lanes t = b << 17;
    c ^= a;
    d ^= b;
    b ^= c;
    a ^= d;
    c ^= t;
    d = (d << 45) | (d >> 19);
    const Lanes pattern = (result >> 12) | 0x3ff0000000000000ULL;
    DoubleLanes u;
    std::memcpy(&u, &pattern, sizeof(Lanes));
    const DoubleLanes uniform = 2.0 - u;
    std::memcpy(out + block * WideRng::kLanes, &uniform, sizeof(DoubleLanes));
  }
  std::memcpy(s0, &a, sizeof(Lanes));
  std::memcpy(s1, &b, sizeof(Lanes));
  std::memcpy(s2, &c, sizeof(Lanes));
  std::memcpy(s3, &d, sizeof(Lanes));
}

}  // namespace

void WideRng::fillUniformPositive(double* out, std::size_t n) {
  const std::size_t whole = n / kLanes;
  stepLanes(s0_, s1_, s2_, s3_, out, whole);
  if (whole * kLanes < n) {  // a partial last block: its first lanes
    double block[kLanes];
    stepLanes(s0_, s1_, s2_, s3_, block, 1);
    std::memcpy(out + whole * kLanes, block, (n - whole * kLanes) * sizeof(double));
  }
}

}  // namespace swarmtrack
