#pragma once
// Channel parameters (SPEC §2, eq. 1). Units: W, m.

#include "swarmtrack/core/config/archive.hpp"

#include <string>

namespace swarmtrack::config {

/// One shared channel, or one orthogonal channel per sub-swarm.
enum class ChannelPlan { kShared, kPerSubswarm };
inline constexpr std::array<Named<ChannelPlan>, 2> kChannelPlanNames{
    {{"shared", ChannelPlan::kShared}, {"per_subswarm", ChannelPlan::kPerSubswarm}}};

/// Small-scale power fading.
enum class Fading { kNakagami, kNone };
inline constexpr std::array<Named<Fading>, 2> kFadingNames{{{"nakagami", Fading::kNakagami}, {"none", Fading::kNone}}};

struct ChannelConfig {
  double path_loss_exponent = 4.0;          ///< alpha
  double d_ref = 1.0;                       ///< distances below this are clamped to it, m
  Fading fading = Fading::kNakagami;        ///< nakagami | none
  double nakagami_m = 2.0;                  ///< Nakagami shape m (>= 0.5)
  double nakagami_omega = 1.0;              ///< Nakagami spread Omega = E[h]
  double noise_power = 1e-8;                ///< sigma^2, W
  double sinr_threshold_db = 3.0;           ///< gamma_th, dB
  double p_max = 0.1;                       ///< maximum UAV transmit power, W
  double jammer_power = 0.4;                ///< p^J, W (jammers always transmit)
  ChannelPlan plan = ChannelPlan::kShared;  ///< shared | per_subswarm
  int probes = 8;                           ///< Proposition 1: probe pairs averaged
  double probe_power_1 = 0.1;               ///< Proposition 1: first UAV probe power, W
  double probe_power_2 = 0.05;              ///< Proposition 1: second UAV probe power, W

  template <class A>
  void visit(A& a) {
    a.field("path_loss_exponent", path_loss_exponent, "alpha (eq. 1)", positive());
    a.field("d_ref", d_ref, "reference distance: gains use max(d, d_ref), m", positive());
    a.choice("fading", fading, kFadingNames, "small-scale power fading h");
    a.field("nakagami_m", nakagami_m, "Nakagami shape m", atLeast(0.5));
    a.field("nakagami_omega", nakagami_omega, "Nakagami spread Omega = E[h]", positive());
    a.field("noise_power", noise_power, "sigma^2, W", nonNegative());
    a.field("sinr_threshold_db", sinr_threshold_db, "gamma_th, dB");
    a.field("p_max", p_max, "maximum UAV transmit power, W", nonNegative());
    a.field("jammer_power", jammer_power, "jamming power p^J, W", nonNegative());
    a.choice("plan", plan, kChannelPlanNames, "channel plan");
    a.field("probes", probes, "Proposition 1 probe pairs averaged", atLeast(1));
    a.field("probe_power_1", probe_power_1, "Proposition 1 first UAV probe power, W", positive());
    a.field("probe_power_2", probe_power_2, "Proposition 1 second UAV probe power, W", positive());
  }
  void validate(const Scope& scope) const {
    if (probe_power_1 == probe_power_2) {
      scope.fail("probe_power_2", probe_power_2, "must differ from probe_power_1 (the two probes must be independent)");
    }
  }
  [[nodiscard]] double sinrThresholdLinear() const { return std::pow(10.0, sinr_threshold_db / 10.0); }
  bool operator==(const ChannelConfig&) const = default;
};

}  // namespace swarmtrack::config
