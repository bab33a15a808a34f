#pragma once
// Summary statistics for Monte-Carlo results.

#include <span>

namespace swarmtrack {

/// Mean with a two-sided 95 % confidence interval (Student t for small n).
struct MeanInterval {
  double mean = 0.0;
  double low = 0.0;   ///< lower end of the 95 % interval
  double high = 0.0;  ///< upper end
  double sd = 0.0;    ///< sample standard deviation
  int count = 0;
};

MeanInterval meanInterval(std::span<const double> values);

/// Two-sided 97.5 % quantile of Student's t with `df` degrees of freedom.
double studentT975(int df);

}  // namespace swarmtrack
