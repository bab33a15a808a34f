// jamfg: the paper's JA-MFG power control (§III-C, eqs. 17-29, Algorithm 3).
#include "swarmtrack/power/mfg_policy.hpp"

namespace swarmtrack::power_variants {

namespace {

constexpr std::string_view kName = "jamfg";
constexpr std::string_view kDescription =
    "JA-MFG (paper §III-C, Algorithm 3): mean-field game with inter-UAV interference and jamming mean fields";

class JamfgPolicy final : public MfgPowerPolicy {
 public:
  JamfgPolicy(const config::PowerConfig& power, const config::ChannelConfig& channel)
      : MfgPowerPolicy(power, channel, /*jammingAware=*/true) {}
  [[nodiscard]] std::string_view name() const override { return kName; }
  [[nodiscard]] std::string_view description() const override { return kDescription; }
};

std::unique_ptr<PowerPolicy> make(const config::PowerConfig& power, const config::ChannelConfig& channel) {
  return std::make_unique<JamfgPolicy>(power, channel);
}

}  // namespace

PowerPolicyRegistry::Entry jamfgEntry() { return {kName, kDescription, &make}; }

}  // namespace swarmtrack::power_variants
