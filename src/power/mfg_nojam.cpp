// mfg_nojam: the [06] baseline, the MFG of jamfg with the jamming mean field
// Ī^J dropped from cost (eq. 20) and policy (eq. 21).
#include "swarmtrack/power/mfg_policy.hpp"

namespace swarmtrack::power_variants {

namespace {

constexpr std::string_view kName = "mfg_nojam";
constexpr std::string_view kDescription =
    "MFG without jamming awareness ([06] baseline): the same game with the jamming mean field dropped";

class MfgNojamPolicy final : public MfgPowerPolicy {
 public:
  MfgNojamPolicy(const config::PowerConfig& power, const config::ChannelConfig& channel)
      : MfgPowerPolicy(power, channel, /*jammingAware=*/false) {}
  [[nodiscard]] std::string_view name() const override { return kName; }
  [[nodiscard]] std::string_view description() const override { return kDescription; }
};

std::unique_ptr<PowerPolicy> make(const config::PowerConfig& power, const config::ChannelConfig& channel) {
  return std::make_unique<MfgNojamPolicy>(power, channel);
}

}  // namespace

PowerPolicyRegistry::Entry mfgNojamEntry() { return {kName, kDescription, &make}; }

}  // namespace swarmtrack::power_variants
