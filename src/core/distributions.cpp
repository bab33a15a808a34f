#include "swarmtrack/core/distributions.hpp"

#include "swarmtrack/core/check.hpp"
#include "swarmtrack/core/wide_rng.hpp"

#include "swarmtrack/core/vector_math.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace swarmtrack {

namespace {
// Beyond this the product of uniforms risks underflow and costs more than
// Marsaglia–Tsang anyway.
constexpr int kMaxProductShape = 16;

// data[i] times `rounds` further factors from wide.*draw, in chunks, without allocating.
void multiplyFactors(WideRng& wide, void (WideRng::*draw)(double*, std::size_t), double* data, std::size_t n,
                     int rounds) {
  constexpr std::size_t kChunk = 256;
  double factor[kChunk];
  for (int k = 0; k < rounds; ++k) {
    for (std::size_t start = 0; start < n; start += kChunk) {
      const std::size_t count = std::min(kChunk, n - start);
      (wide.*draw)(factor, count);
      for (std::size_t i = 0; i < count; ++i) data[start + i] *= factor[i];
    }
  }
}
}  // namespace

GammaSampler::GammaSampler(double shape, double scale) : shape_(shape), scale_(scale) {
  SWARMTRACK_CHECK(shape > 0.0 && std::isfinite(shape) && scale > 0.0 && std::isfinite(scale),
                   "GammaSampler: shape and scale must be positive and finite, got shape=" + std::to_string(shape) +
                       " scale=" + std::to_string(scale));
  const double rounded = std::round(shape);
  if (rounded == shape && rounded >= 1.0 && rounded <= kMaxProductShape) {
    integerShape_ = static_cast<int>(rounded);
  }
  const double boosted = shape < 1.0 ? shape + 1.0 : shape;
  mtD_ = boosted - 1.0 / 3.0;
  mtC_ = 1.0 / std::sqrt(9.0 * mtD_);
}

double GammaSampler::drawGeneral(Rng& rng) const {
  double x = 0.0;
  double v = 0.0;
  for (;;) {
    do {
      x = rng.normal();
      v = 1.0 + mtC_ * x;
    } while (v <= 0.0);
    v = v * v * v;
    const double u = rng.uniformPositive();
    const double x2 = x * x;
    if (u < 1.0 - 0.0331 * x2 * x2) break;
    if (std::log(u) < 0.5 * x2 + mtD_ * (1.0 - v + std::log(v))) break;
  }
  double draw = mtD_ * v;
  if (shape_ < 1.0) draw *= std::pow(rng.uniformPositive(), 1.0 / shape_);
  return draw * scale_;
}

double GammaSampler::operator()(Rng& rng) const {
  if (integerShape_ == 0) return drawGeneral(rng);
  double product = rng.uniformPositive();
  for (int k = 1; k < integerShape_; ++k) product *= rng.uniformPositive();
  return -scale_ * std::log(product);
}

void GammaSampler::fill(Rng& rng, std::span<double> out) const {
  if (integerShape_ == 0) {
    for (double& value : out) value = drawGeneral(rng);
    return;
  }
  // Pass 1: products of uniforms (serial in the generator). Pass 2: the
  // logarithms, which the compiler vectorises (libmvec) with -fno-math-errno.
  const std::size_t n = out.size();
  double* data = out.data();
  for (std::size_t i = 0; i < n; ++i) {
    double product = rng.uniformPositive();
    for (int k = 1; k < integerShape_; ++k) product *= rng.uniformPositive();
    data[i] = product;
  }
  scaledLogInPlace(data, n, -scale_);
}

void GammaSampler::fillBulk(Rng& rng, std::span<double> out) const { fillProducts(rng, out, false); }

void GammaSampler::fillBulkPaired(Rng& rng, std::span<double> out) const { fillProducts(rng, out, true); }

// The product of integerShape_ uniforms per entry, then its logarithm: the
// first one or two uniforms, then the rest one (paired: two) at a time.
void GammaSampler::fillProducts(Rng& rng, std::span<double> out, bool paired) const {
  if (integerShape_ == 0) {
    fill(rng, out);
    return;
  }
  WideRng wide(rng());
  double* data = out.data();
  const std::size_t n = out.size();
  const bool firstPair = paired && integerShape_ % 2 == 0;
  if (firstPair) {
    wide.fillUniformPairProducts(data, n);
  } else {
    wide.fillUniformPositive(data, n);
  }
  const int rest = integerShape_ - (firstPair ? 2 : 1);
  if (paired) {
    multiplyFactors(wide, &WideRng::fillUniformPairProducts, data, n, rest / 2);
  } else {
    multiplyFactors(wide, &WideRng::fillUniformPositive, data, n, rest);
  }
  scaledLogInPlace(data, n, -scale_);
}

}  // namespace swarmtrack
