#include "swarmtrack/core/statistics.hpp"

#include <array>
#include <cmath>

namespace swarmtrack {

double studentT975(int df) {
  // Exact table to 30 degrees of freedom, then the Cornish-Fisher expansion to
  // third order (error < 1e-5 beyond 30).
  static constexpr std::array<double, 30> table = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                                   2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                                   2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                                   2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (df <= 0) return 0.0;
  if (df <= 30) return table[static_cast<std::size_t>(df - 1)];
  const double z = 1.959963984540054;
  const double z3 = z * z * z;
  const double z5 = z3 * z * z;
  const double z7 = z5 * z * z;
  const double v = df;
  return z + (z3 + z) / (4 * v) + (5 * z5 + 16 * z3 + 3 * z) / (96 * v * v) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * v * v * v);
}

MeanInterval meanInterval(std::span<const double> values) {
  MeanInterval result;
  result.count = static_cast<int>(values.size());
  if (values.empty()) return result;
  double sum = 0.0;
  for (double v : values) sum += v;
  result.mean = sum / static_cast<double>(values.size());
  if (values.size() < 2) {
    result.low = result.high = result.mean;
    return result;
  }
  double squares = 0.0;
  for (double v : values) squares += (v - result.mean) * (v - result.mean);
  result.sd = std::sqrt(squares / static_cast<double>(values.size() - 1));
  const double half = studentT975(result.count - 1) * result.sd / std::sqrt(static_cast<double>(values.size()));
  result.low = result.mean - half;
  result.high = result.mean + half;
  return result;
}

}  // namespace swarmtrack
