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

  /// Always the general Marsaglia–Tsang method (for benchmarks and tests).
  double drawGeneral(Rng& rng) const;

 private:
  double shape_;
  double scale_;
  int integerShape_ = 0;  // > 0 when shape is a small integer
  // Marsaglia–Tsang constants for shape' = shape (or shape + 1 when shape < 1).
  double mtD_ = 0.0;
  double mtC_ = 0.0;
};

}  // namespace swarmtrack
