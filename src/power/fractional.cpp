// fractional: fractional power control, p = min(p_max, p_max (g/g_ref)^(-s))
// with g the UAV's own link gain and g_ref the mean gain Ω d_ref^-α at
// `fractional.reference_distance` (10 m). No game, nothing to plan.
#include "swarmtrack/channel/gain.hpp"
#include "swarmtrack/power/power_policy.hpp"

#include <algorithm>
#include <cmath>

namespace swarmtrack::power_variants {

namespace {

constexpr std::string_view kName = "fractional";
constexpr std::string_view kDescription =
    "fractional power control: p = min(p_max, p_max (g/g_ref)^-s), g_ref = mean gain at 10 m, s = 0.5";

class FractionalPolicy final : public PowerPolicy {
 public:
  FractionalPolicy(const config::PowerConfig& power, const config::ChannelConfig& channel)
      : params_(ChannelParams::fromConfig(channel)),
        exponent_(power.fractional.exponent),
        referenceGain_(params_.nakagamiOmega *
                       pathGain(power.fractional.reference_distance, params_.alpha, params_.dRef)) {}

  [[nodiscard]] std::string_view name() const override { return kName; }
  [[nodiscard]] std::string_view description() const override { return kDescription; }

  SlotReport planSlot(const SlotGeometry& geometry, const std::vector<double>& /*energies*/) override {
    stepDuration_ = geometry.stepDuration;
    return SlotReport{};
  }

  [[nodiscard]] double transmitPower(int /*subslot*/, double energy, double linkGain, double /*interferenceUav*/,
                                     double /*jamming*/) const override {
    if (!(linkGain > 0.0) || !(energy > 0.0)) return 0.0;
    const double p = std::min(params_.pMax, params_.pMax * std::pow(linkGain / referenceGain_, -exponent_));
    return std::clamp(p, 0.0, std::min(params_.pMax, energy / stepDuration_));
  }

 private:
  ChannelParams params_;
  double exponent_;
  double referenceGain_;
  double stepDuration_ = 0.1;
};

std::unique_ptr<PowerPolicy> make(const config::PowerConfig& power, const config::ChannelConfig& channel) {
  return std::make_unique<FractionalPolicy>(power, channel);
}

}  // namespace

PowerPolicyRegistry::Entry fractionalEntry() { return {kName, kDescription, &make}; }

}  // namespace swarmtrack::power_variants
