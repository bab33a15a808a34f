// jamfg: the paper's JA-MFG power control (§III-C, eqs. 17-29, Algorithm 3).
#include "swarmtrack/power/mfg_policy.hpp"
#include "variants.hpp"

namespace swarmtrack::power_variants {

namespace {

class JamfgPolicy final : public MfgPowerPolicy {
 public:
  JamfgPolicy(const config::PowerConfig& power, const config::ChannelConfig& channel)
      : MfgPowerPolicy(power, channel, /*jammingAware=*/true) {}
  [[nodiscard]] std::string_view name() const override { return "jamfg"; }
  [[nodiscard]] std::string_view description() const override { return kJamfgDescription; }
};

}  // namespace

std::unique_ptr<PowerPolicy> makeJamfg(const config::PowerConfig& power, const config::ChannelConfig& channel) {
  return std::make_unique<JamfgPolicy>(power, channel);
}

}  // namespace swarmtrack::power_variants
