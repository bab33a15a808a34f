#pragma once
// The rules of the fixed-point iteration in p̄ (MfgSolverSettings::Method),
// one small class each in fixed_point.cpp. Internal to the library.

#include "swarmtrack/power/mfg_solver.hpp"

#include <memory>
#include <span>
#include <vector>

namespace swarmtrack {

/// Anderson keeps at most this many differences (its normal equations are at most this size).
inline constexpr int kMaxAndersonMemory = 20;

/// One rule for the next iterate of x ↦ Φ(x) (x the Y mean powers p̄(y)).
class FixedPointMethod {
 public:
  virtual ~FixedPointMethod() = default;
  /// Forgets what an earlier solve left behind; called before each solve's first iteration.
  virtual void reset() {}
  /// Moves x, the `iteration`-th iterate (from 1), given f = Φ(x) − x and
  /// `residual` = ‖f‖∞. The caller clips the result to [0, p_max].
  virtual void advance(int iteration, double residual, std::span<const double> f, std::vector<double>& x) = 0;
};

/// The rule `settings.method` names, with its parameters from `settings`.
std::unique_ptr<FixedPointMethod> makeFixedPointMethod(const MfgSolverSettings& settings);

}  // namespace swarmtrack
