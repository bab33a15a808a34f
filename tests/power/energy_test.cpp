// Energy bookkeeping in execution (SPEC §5, P1k).
#include "swarmtrack/power/energy.hpp"

#include "swarmtrack/core/check.hpp"
#include "swarmtrack/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace swarmtrack {
namespace {

TEST(Energy, BudgetsAreUniformOnZeroToE0) {
  Rng rng = Rng::stream(1, 0, "energy-budgets");
  const std::size_t n = 20000;
  const std::vector<double> budgets = drawEnergyBudgets(n, 1.0, rng);
  double sum = 0.0;
  double sumSquares = 0.0;
  for (double b : budgets) {
    ASSERT_GT(b, 0.0);
    ASSERT_LE(b, 1.0);
    sum += b;
    sumSquares += b * b;
  }
  // Mean 1/2 and variance 1/12; bounds are 5 standard errors.
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(sumSquares / n - mean * mean, 1.0 / 12.0, 5.0 * std::sqrt(1.0 / 180.0 / n));
}

TEST(Energy, PerSlotResetsAndCarryKeeps) {
  config::PowerConfig power;
  power.execution_noise = false;
  Rng rng(1);
  const std::vector<double> budgets = {0.2, 0.9};
  const std::vector<double> powers = {0.1, 0.05};
  for (const auto& mode : config::kEnergyBookkeepingNames) {
    power.energy = mode.value;
    EnergyBook book(power, budgets);
    book.beginSlot();
    for (int step = 0; step < 10; ++step) book.step(powers, 0.1, rng);
    EXPECT_NEAR(book.energies()[0], 0.1, 1e-15);
    EXPECT_NEAR(book.energies()[1], 0.85, 1e-15);
    EXPECT_NEAR(book.consumed(), 0.15, 1e-15);
    book.beginSlot();
    EXPECT_NEAR(book.energies()[0], mode.value == config::EnergyBookkeeping::kPerSlot ? 0.2 : 0.1, 1e-15) << mode.name;
  }
}

TEST(Energy, ConsumptionNeverGoesBelowZero) {
  config::PowerConfig power;
  power.execution_noise = false;
  Rng rng(1);
  EnergyBook book(power, {0.005});
  book.step(std::vector<double>{0.1}, 0.1, rng);  // asks 0.01 J of 0.005 J
  EXPECT_EQ(book.energies()[0], 0.0);
  EXPECT_NEAR(book.consumed(), 0.005, 1e-18);
}

TEST(Energy, ExecutionNoiseHasVarianceNuSquaredDt) {
  config::PowerConfig power;  // nu = 0.01, noise on
  const std::size_t n = 20000;
  EnergyBook book(power, std::vector<double>(n, 0.5));
  Rng rng = Rng::stream(3, 0, "energy");
  book.step(std::vector<double>(n, 0.05), 0.1, rng);
  double sum = 0.0;
  double sumSquares = 0.0;
  for (double e : book.energies()) {
    sum += e;
    sumSquares += e * e;
  }
  const double mean = sum / n;
  const double variance = sumSquares / n - mean * mean;
  const double expected = 0.01 * 0.01 * 0.1;  // ν² Δt
  EXPECT_NEAR(mean, 0.5 - 0.005, 5.0 * std::sqrt(expected / n));
  EXPECT_NEAR(variance, expected, 5.0 * expected * std::sqrt(2.0 / n));
  // Off: deterministic.
  power.execution_noise = false;
  EnergyBook quiet(power, std::vector<double>(3, 0.5));
  quiet.step(std::vector<double>(3, 0.05), 0.1, rng);
  for (double e : quiet.energies()) EXPECT_EQ(e, 0.5 - 0.005);
  EXPECT_EQ(stepEnergy(0.999, 0.0, 0.1, 0.0, 1.0, nullptr), 0.999);
}

TEST(Energy, RejectsBudgetsOutsideTheRange) {
  // The engine draws budgets in (0, e0]: one outside [0, e0] is a bug.
  EXPECT_THROW(EnergyBook(config::PowerConfig{}, {1.5}), InternalError);
  EXPECT_THROW(EnergyBook(config::PowerConfig{}, {-0.1}), InternalError);
  EnergyBook book(config::PowerConfig{}, {0.5, 0.5});
  Rng rng(1);
  EXPECT_THROW(book.step(std::vector<double>(3, 0.1), 0.1, rng), InternalError);
}

}  // namespace
}  // namespace swarmtrack
