#pragma once
// Dynamic collaboration engine parameters (SPEC §6, Algorithm 4).

#include "swarmtrack/core/config/archive.hpp"

#include <optional>
#include <string>

namespace swarmtrack::config {

/// What a UAV knows of its target.
enum class TargetInfo { kPerfect, kStaleOnOutage };
inline constexpr std::array<Named<TargetInfo>, 2> kTargetInfoNames{
    {{"perfect", TargetInfo::kPerfect}, {"stale_on_outage", TargetInfo::kStaleOnOutage}}};

struct EngineConfig {
  TargetInfo info = TargetInfo::kPerfect;    ///< perfect | stale_on_outage
  double sense_radius = 30.0;                ///< stale_on_outage: a UAV senses its target within this, m
  bool adapt_gains = true;                   ///< eqs. (31)-(33) gain adaptation
  double interference_threshold_uav = 1e-3;  ///< I_th^U, W
  double interference_threshold_jam = 1e-3;  ///< I_th^J, W
  std::optional<double> k_max = 50.0;        ///< cap on k_rep, k_jam (none: eq. 32 literally)
  int trajectory_decimation = 10;            ///< record every n-th step of UAV trajectories
  int trajectory_uav_stride = 1;             ///< record every n-th UAV (large swarms)
  int prediction_stride = 0;                 ///< slot prediction: one move per this many sub-slots (0: auto)
  int prediction_stride_above = 5000;        ///< auto: stride 10 from this many UAVs on, else 1

  template <class A>
  void visit(A& a) {
    a.choice("info", info, kTargetInfoNames, "target knowledge");
    a.field("sense_radius", sense_radius, "target sensing radius, m", nonNegative());
    a.field("adapt_gains", adapt_gains, "adapt k_rep, k_jam each slot (eqs. 31-33)");
    a.field("interference_threshold_uav", interference_threshold_uav, "I_th^U, W", positive());
    a.field("interference_threshold_jam", interference_threshold_jam, "I_th^J, W", positive());
    a.field("k_max", k_max, "cap on adapted gains (none: uncapped)", positive());
    a.field("trajectory_decimation", trajectory_decimation, "record every n-th step", atLeast(1));
    a.field("trajectory_uav_stride", trajectory_uav_stride, "record every n-th UAV's trajectory", atLeast(1));
    a.field("prediction_stride", prediction_stride, "predict one move per this many sub-slots (0: auto)",
            nonNegative());
    a.field("prediction_stride_above", prediction_stride_above, "auto: prediction stride 10 from this N on",
            atLeast(2));
  }
  /// The slot prediction's stride for `uavs` UAVs: prediction_stride, or auto (10 from prediction_stride_above on).
  [[nodiscard]] int predictionStrideFor(int uavs) const {
    if (prediction_stride > 0) return prediction_stride;
    return uavs >= prediction_stride_above ? 10 : 1;
  }
  bool operator==(const EngineConfig&) const = default;
};

}  // namespace swarmtrack::config
