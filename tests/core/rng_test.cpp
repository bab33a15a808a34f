#include "swarmtrack/core/rng.hpp"
#include "swarmtrack/core/check.hpp"
#include "swarmtrack/core/distributions.hpp"
#include "swarmtrack/core/wide_rng.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

using swarmtrack::GammaSampler;
using swarmtrack::Rng;
using swarmtrack::WideRng;

TEST(Rng, SameStreamSameNumbers) {
  Rng a = Rng::stream(42, 3, "fading");
  Rng b = Rng::stream(42, 3, "fading");
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a(), b());
}

TEST(Rng, StreamsDifferByRunAndPurpose) {
  Rng base = Rng::stream(42, 3, "fading");
  Rng otherRun = Rng::stream(42, 4, "fading");
  Rng otherPurpose = Rng::stream(42, 3, "deployment");
  Rng otherSeed = Rng::stream(43, 3, "fading");
  const auto first = base();
  EXPECT_NE(first, otherRun());
  EXPECT_NE(first, otherPurpose());
  EXPECT_NE(first, otherSeed());
}

TEST(Rng, UniformRanges) {
  Rng rng(7);
  double minimum = 1.0;
  double maximum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.uniform01();
    const double v = rng.uniformPositive();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ASSERT_GT(v, 0.0);
    ASSERT_LE(v, 1.0);
    minimum = std::min(minimum, u);
    maximum = std::max(maximum, u);
  }
  EXPECT_LT(minimum, 1e-3);
  EXPECT_GT(maximum, 1.0 - 1e-3);
}

TEST(Rng, UniformIndexIsUnbiased) {
  Rng rng(11);
  std::vector<int> counts(7, 0);
  const int draws = 70000;
  for (int i = 0; i < draws; ++i) ++counts[rng.uniformIndex(7)];
  // Each count ~ Binomial(70000, 1/7): sd ~ 92.6; 5 sd bound.
  for (int c : counts) EXPECT_NEAR(c, draws / 7.0, 5 * 92.6);
}

TEST(Rng, NormalMoments) {
  Rng rng(5);
  const int n = 200000;
  double sum = 0.0;
  double sumSquares = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x;
    sumSquares += x * x;
  }
  const double mean = sum / n;
  const double variance = sumSquares / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(variance, 1.0, 5.0 * std::sqrt(2.0 / n));
}

// Nakagami-m power gain h ~ Gamma(m, Omega/m): E[h] = Omega, Var[h] = Omega^2/m.
// Bounds: 5 standard errors; the variance's standard error uses the gamma
// kurtosis (excess 6/m): SE = sigma^2 sqrt((2 + 6/m)/n).
class NakagamiMoments : public ::testing::TestWithParam<double> {};

// Draws of Gamma(m, 1/m): positive, finite, mean 1 and variance 1/m within the bounds.
void expectNakagamiMoments(const std::vector<double>& draws, double m) {
  const auto n = static_cast<double>(draws.size());
  double sum = 0.0;
  for (double h : draws) {
    ASSERT_GT(h, 0.0);
    ASSERT_TRUE(std::isfinite(h));
    sum += h;
  }
  const double mean = sum / n;
  double squares = 0.0;
  for (double h : draws) squares += (h - mean) * (h - mean);
  const double variance = squares / (n - 1);
  const double expectedVariance = 1.0 / m;
  EXPECT_NEAR(mean, 1.0, 5.0 * std::sqrt(expectedVariance / n)) << "m = " << m;
  EXPECT_NEAR(variance, expectedVariance, 5.0 * expectedVariance * std::sqrt((2.0 + 6.0 / m) / n)) << "m = " << m;
}

TEST_P(NakagamiMoments, MeanAndVarianceWithinStatisticalBound) {
  const double m = GetParam();
  const GammaSampler sampler(m, 1.0 / m);  // Omega = 1
  Rng rng = Rng::stream(2024, 0, "nakagami-test");
  std::vector<double> draws(400000);
  sampler.fill(rng, draws);
  expectNakagamiMoments(draws, m);
}

INSTANTIATE_TEST_SUITE_P(Shapes, NakagamiMoments, ::testing::Values(0.5, 1.0, 2.0, 5.0, 2.5));

// The bulk paths (eight xoshiro lanes; paired: two 32-bit uniforms per
// 64-bit output) draw the same distribution: the same moment bounds, on a
// span whose length is not a multiple of the lanes.
void expectBulkMoments(double m, void (GammaSampler::*fill)(Rng&, std::span<double>) const, const char* purpose) {
  const GammaSampler sampler(m, 1.0 / m);
  Rng rng = Rng::stream(2025, 0, purpose);
  std::vector<double> draws(400003);
  (sampler.*fill)(rng, draws);
  expectNakagamiMoments(draws, m);
}

TEST_P(NakagamiMoments, BulkDrawsHaveTheSameMoments) {
  expectBulkMoments(GetParam(), &GammaSampler::fillBulk, "nakagami-bulk-test");
}

TEST_P(NakagamiMoments, PairedBulkDrawsHaveTheSameMoments) {
  expectBulkMoments(GetParam(), &GammaSampler::fillBulkPaired, "nakagami-paired-test");
}

// Lane l of WideRng(7) is seeded by splitmix64 outputs 4l..4l+3 of the
// seed, which is Rng(7 + 4 l golden): entry 8k + l of `fill` must be
// value(the k-th output of that generator).
template <class Fill, class Value>
void expectLanesFollowTheScalarGenerator(Fill fill, Value value) {
  constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;
  constexpr std::size_t kPerLane = 50;
  WideRng wide(7);
  std::vector<double> values(WideRng::kLanes * kPerLane);
  fill(wide, values);
  for (std::size_t l = 0; l < WideRng::kLanes; ++l) {
    Rng scalar(7 + 4 * l * kGolden);
    for (std::size_t k = 0; k < kPerLane; ++k) {
      ASSERT_EQ(values[k * WideRng::kLanes + l], value(scalar())) << "lane " << l << ", draw " << k;
    }
  }
}

TEST(WideRng, PairProductsAreProductsOfTheOutputsHalves) {
  // Each output's high and low 32 bits h as (h + 1/2) / 2^32, multiplied.
  expectLanesFollowTheScalarGenerator(
      [](WideRng& w, std::vector<double>& v) { w.fillUniformPairProducts(v.data(), v.size()); },
      [](std::uint64_t r) {
        const double u = (static_cast<double>(r >> 32) + 0.5) * 0x1p-32;
        const double v = (static_cast<double>(r & 0xffffffffULL) + 0.5) * 0x1p-32;
        return u * v;
      });
  std::vector<double> many(200003);
  WideRng(9).fillUniformPairProducts(many.data(), many.size());
  double sum = 0.0;
  for (double x : many) {
    ASSERT_GT(x, 0.0);
    ASSERT_LT(x, 1.0);
    sum += x;
  }
  // E[uv] = 1/4, Var[uv] = 1/9 - 1/16 = 7/144.
  EXPECT_NEAR(sum / static_cast<double>(many.size()), 0.25,
              5.0 * std::sqrt(7.0 / 144.0 / static_cast<double>(many.size())));
}

TEST(WideRng, SeededLanesAreDistinctUniformAndDeterministic) {
  WideRng a(7);
  WideRng b(7);
  WideRng c(8);
  std::vector<double> x(8003), y(8003), z(8003);
  a.fillUniformPositive(x.data(), x.size());
  b.fillUniformPositive(y.data(), y.size());
  c.fillUniformPositive(z.data(), z.size());
  EXPECT_EQ(x, y);
  EXPECT_NE(x, z);
  // Every lane its own sequence: no two lanes give the same first values.
  for (std::size_t l = 0; l < WideRng::kLanes; ++l) {
    for (std::size_t k = l + 1; k < WideRng::kLanes; ++k) EXPECT_NE(x[l], x[k]);
  }
  double sum = 0.0;
  for (double u : x) {
    ASSERT_GT(u, 0.0);
    ASSERT_LE(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / static_cast<double>(x.size()), 0.5, 5.0 * std::sqrt(1.0 / 12.0 / static_cast<double>(x.size())));
}

TEST(WideRng, EachLaneIsTheScalarGeneratorOfItsSeed) {
  // Its uniforms are 2 - u(52 high bits of the output).
  expectLanesFollowTheScalarGenerator(
      [](WideRng& w, std::vector<double>& v) { w.fillUniformPositive(v.data(), v.size()); },
      [](std::uint64_t r) { return 2.0 - std::bit_cast<double>((r >> 12) | 0x3ff0000000000000ULL); });
}

TEST(GammaSampler, BulkTakesOneValueOfTheStream) {
  const GammaSampler sampler(2.0, 0.5);
  Rng a(5);
  Rng b(5);
  std::vector<double> draws(1000);
  sampler.fillBulk(a, draws);
  b();
  EXPECT_EQ(a.state(), b.state());
}

TEST(GammaSampler, IntegerShapeUsesProductMethod) {
  EXPECT_TRUE(GammaSampler(2.0, 0.5).usesProductMethod());
  EXPECT_TRUE(GammaSampler(5.0, 0.2).usesProductMethod());
  EXPECT_FALSE(GammaSampler(0.5, 2.0).usesProductMethod());
  EXPECT_FALSE(GammaSampler(2.5, 0.4).usesProductMethod());
}

TEST(GammaSampler, FillMatchesSequentialDraws) {
  for (double shape : {2.0, 0.5}) {
    const GammaSampler sampler(shape, 1.0 / shape);
    Rng a(99);
    Rng b(99);
    std::vector<double> filled(257);
    sampler.fill(a, filled);
    for (double value : filled) EXPECT_NEAR(value, sampler(b), 1e-12 * std::max(1.0, value)) << "shape " << shape;
  }
}

TEST(GammaSampler, GeneralMethodAgreesInDistributionForIntegerShape) {
  const GammaSampler sampler(2.0, 0.5);
  Rng rng(123);
  const int n = 200000;
  double sum = 0.0;
  double sumSquares = 0.0;
  for (int i = 0; i < n; ++i) {
    const double h = sampler.drawGeneral(rng);
    sum += h;
    sumSquares += h * h;
  }
  const double mean = sum / n;
  const double variance = sumSquares / n - mean * mean;
  EXPECT_NEAR(mean, 1.0, 5.0 * std::sqrt(0.5 / n));
  EXPECT_NEAR(variance, 0.5, 5.0 * 0.5 * std::sqrt(5.0 / n));
}

TEST(GammaSampler, RejectsBadParameters) {
  EXPECT_THROW(GammaSampler(0.0, 1.0), swarmtrack::InternalError);
  EXPECT_THROW(GammaSampler(1.0, -1.0), swarmtrack::InternalError);
  EXPECT_THROW(GammaSampler(std::nan(""), 1.0), swarmtrack::InternalError);
}
