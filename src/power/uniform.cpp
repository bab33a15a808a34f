// uniform: every UAV at min(p_max, e0/T), the rate that spends one budget e0
// in one slot T (SPEC §5; it equals p_max at the defaults, 1 J / 10 s = 0.1 W).
#include "swarmtrack/channel/gain.hpp"
#include "swarmtrack/core/check.hpp"
#include "swarmtrack/power/power_policy.hpp"

#include <algorithm>
#include <stdexcept>

namespace swarmtrack::power_variants {

namespace {

constexpr std::string_view kName = "uniform";
constexpr std::string_view kDescription = "uniform power: p = min(p_max, e0/T), which equals p_max at the defaults";

class UniformPolicy final : public PowerPolicy {
 public:
  UniformPolicy(const config::PowerConfig& power, const config::ChannelConfig& channel)
      : pMax_(channel.p_max), energyMax_(power.energy_max) {}

  [[nodiscard]] std::string_view name() const override { return kName; }
  [[nodiscard]] std::string_view description() const override { return kDescription; }

  SlotReport planSlot(const SlotGeometry& geometry, const std::vector<double>& /*energies*/) override {
    SWARMTRACK_CHECK(!geometry.linkGain.empty(), "uniform: slot has no sub-slots");
    stepDuration_ = geometry.stepDuration;
    const double slotDuration = geometry.stepDuration * static_cast<double>(geometry.linkGain.size());
    level_ = std::min(pMax_, energyMax_ / slotDuration);
    planned_ = true;
    return SlotReport{};
  }

  [[nodiscard]] double transmitPower(int /*subslot*/, double energy, double linkGain, double /*interferenceUav*/,
                                     double /*jamming*/) const override {
    if (!planned_) throw std::logic_error("uniform: transmitPower() before planSlot()");
    if (!(linkGain > 0.0) || !(energy > 0.0)) return 0.0;
    return std::clamp(level_, 0.0, std::min(pMax_, energy / stepDuration_));
  }

 private:
  double pMax_;
  double energyMax_;
  double stepDuration_ = 0.1;
  double level_ = 0.0;
  bool planned_ = false;
};

std::unique_ptr<PowerPolicy> make(const config::PowerConfig& power, const config::ChannelConfig& channel) {
  return std::make_unique<UniformPolicy>(power, channel);
}

}  // namespace

PowerPolicyRegistry::Entry uniformEntry() { return {kName, kDescription, &make}; }

}  // namespace swarmtrack::power_variants
