#pragma once
// Distributions drawn from an explicit Rng.

#include "swarmtrack/core/rng.hpp"

#include <span>

namespace swarmtrack {

/// Gamma(shape k, scale θ) draws. For integer k (the common Nakagami m = 1, 2,
/// ...) a draw is −θ·ln(U1···Uk): one logarithm per draw. Otherwise the
/// Marsaglia–Tsang (2000) squeeze method, with the U^(1/k) boost for k < 1.
class GammaSampler {
 public:
  GammaSampler(double shape, double scale);

  [[nodiscard]] double shape() const { return shape_; }
  [[nodiscard]] double scale() const { return scale_; }
  /// True when the one-logarithm product method is used.
  [[nodiscard]] bool usesProductMethod() const { return integerShape_ > 0; }

  double operator()(Rng& rng) const;

  /// Fills `out` with independent draws. Same numbers as calling operator()
  /// out.size() times; faster, since the logarithms are taken in one
  /// vectorised pass.
  void fill(Rng& rng, std::span<double> out) const;

  /// Fills `out` with independent draws of the same distribution, not the
  /// numbers of fill: takes one value from `rng` to seed a WideRng and, for
  /// an integer shape, draws the uniforms eight lanes at a time (several times
  /// faster for long spans). A non-integer shape falls back to fill.
  void fillBulk(Rng& rng, std::span<double> out) const;

  /// As fillBulk, with each pair of the product's uniforms taken from one
  /// 64-bit output at 32 bits each (WideRng::fillUniformPairProducts): about
  /// half the generator's work. The law differs from Gamma's only through
  /// the 2^-32 resolution of the uniforms (its tail is cut beyond
  /// 66 ln 2 = 45.7 times the scale per pair: probability below 1e-18).
  void fillBulkPaired(Rng& rng, std::span<double> out) const;

  /// Always the general Marsaglia–Tsang method (for benchmarks and tests).
  double drawGeneral(Rng& rng) const;

 private:
  void fillProducts(Rng& rng, std::span<double> out, bool paired) const;

  double shape_;
  double scale_;
  int integerShape_ = 0;  // > 0 when shape is a small integer
  // Marsaglia–Tsang constants for shape' = shape (or shape + 1 when shape < 1).
  double mtD_ = 0.0;
  double mtC_ = 0.0;
};

}  // namespace swarmtrack
