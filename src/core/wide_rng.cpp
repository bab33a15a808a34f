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

// Eight 64-bit lanes as two GCC vectors of four: each half is one AVX2
// register (half an AVX-512 one, two SSE2), and the two halves are
// independent chains the core overlaps. (One vector of eight spilled to the
// stack in the AVX2 clone.)
using Lanes = std::uint64_t __attribute__((vector_size(32)));
using DoubleLanes = double __attribute__((vector_size(32)));
constexpr std::size_t kHalf = WideRng::kLanes / 2;

struct Half {
  Lanes a, b, c, d;

  void load(const std::uint64_t* s0, const std::uint64_t* s1, const std::uint64_t* s2, const std::uint64_t* s3) {
    std::memcpy(&a, s0, sizeof(Lanes));
    std::memcpy(&b, s1, sizeof(Lanes));
    std::memcpy(&c, s2, sizeof(Lanes));
    std::memcpy(&d, s3, sizeof(Lanes));
  }
  void store(std::uint64_t* s0, std::uint64_t* s1, std::uint64_t* s2, std::uint64_t* s3) const {
    std::memcpy(s0, &a, sizeof(Lanes));
    std::memcpy(s1, &b, sizeof(Lanes));
    std::memcpy(s2, &c, sizeof(Lanes));
    std::memcpy(s3, &d, sizeof(Lanes));
  }
  // One xoshiro256++ step of the four lanes; its raw outputs (an out
  // parameter: a returned vector would change the ABI between clones).
  [[gnu::always_inline]] inline void step(Lanes& result) {
    const Lanes sum = a + d;
    result = ((sum << 23) | (sum >> 41)) + a;
    const Lanes t = b << 17;
    c ^= a;
    d ^= b;
    b ^= c;
    a ^= d;
    c ^= t;
    d = (d << 45) | (d >> 19);
  }
  // One step; each output's high and low 32 bits k as (k + 1/2) / 2^32
  // (exact: k + 2^52 is a double's mantissa), multiplied.
  [[gnu::always_inline]] inline void nextPairProduct(double* out) {
    Lanes result;
    step(result);
    const Lanes high = (result >> 32) | 0x4330000000000000ULL;
    const Lanes low = (result & 0xffffffffULL) | 0x4330000000000000ULL;
    DoubleLanes u;
    DoubleLanes v;
    std::memcpy(&u, &high, sizeof(Lanes));
    std::memcpy(&v, &low, sizeof(Lanes));
    constexpr double kOffset = 4503599627370496.0 - 0.5;  // 2^52, less the half step
    const DoubleLanes product = ((u - kOffset) * 0x1p-32) * ((v - kOffset) * 0x1p-32);
    std::memcpy(out, &product, sizeof(DoubleLanes));
  }
  // One xoshiro256++ step of the four lanes; their outputs as uniforms in
  // (0, 1]: 52 random bits under the exponent of 1 make a double u in [1, 2),
  // and 2 - u is exact.
  [[gnu::always_inline]] inline void next(double* out) {
    Lanes result;
    step(result);
    const Lanes pattern = (result >> 12) | 0x3ff0000000000000ULL;
    DoubleLanes u;
    std::memcpy(&u, &pattern, sizeof(Lanes));
    const DoubleLanes uniform = 2.0 - u;
    std::memcpy(out, &uniform, sizeof(DoubleLanes));
  }
};

// `blocks` steps of every lane through `next` (a Half member); block b's
// values go to out[8b..8b+7], lanes in order. Inlined into each clone below.
template <class Next>
[[gnu::always_inline]] inline void stepBoth(std::uint64_t* s0, std::uint64_t* s1, std::uint64_t* s2, std::uint64_t* s3,
                                            double* out, std::size_t blocks, Next next) {
  Half low;
  Half high;
  low.load(s0, s1, s2, s3);
  high.load(s0 + kHalf, s1 + kHalf, s2 + kHalf, s3 + kHalf);
  for (std::size_t block = 0; block < blocks; ++block) {
    next(low, out + block * WideRng::kLanes);
    next(high, out + block * WideRng::kLanes + kHalf);
  }
  low.store(s0, s1, s2, s3);
  high.store(s0 + kHalf, s1 + kHalf, s2 + kHalf, s3 + kHalf);
}

SWARMTRACK_CPU_CLONES void stepLanes(std::uint64_t* s0, std::uint64_t* s1, std::uint64_t* s2, std::uint64_t* s3,
                                     double* out, std::size_t blocks) {
  stepBoth(s0, s1, s2, s3, out, blocks, [](Half& h, double* o) { h.next(o); });
}

SWARMTRACK_CPU_CLONES void stepLanePairs(std::uint64_t* s0, std::uint64_t* s1, std::uint64_t* s2, std::uint64_t* s3,
                                         double* out, std::size_t blocks) {
  stepBoth(s0, s1, s2, s3, out, blocks, [](Half& h, double* o) { h.nextPairProduct(o); });
}

}  // namespace

void WideRng::fill(double* out, std::size_t n, StepLanes step) {
  const std::size_t whole = n / kLanes;
  step(s0_, s1_, s2_, s3_, out, whole);
  if (whole * kLanes < n) {  // a partial last block: its first lanes
    double block[kLanes];
    step(s0_, s1_, s2_, s3_, block, 1);
    std::memcpy(out + whole * kLanes, block, (n - whole * kLanes) * sizeof(double));
  }
}

void WideRng::fillUniformPositive(double* out, std::size_t n) { fill(out, n, stepLanes); }

void WideRng::fillUniformPairProducts(double* out, std::size_t n) { fill(out, n, stepLanePairs); }

}  // namespace swarmtrack
