// mfg_nojam: the [06] baseline, the MFG of jamfg with the jamming mean field
// Ī^J dropped from cost (eq. 20) and policy (eq. 21).
#include "swarmtrack/power/mfg_policy.hpp"
#include "variants.hpp"

namespace swarmtrack::power_variants {

namespace {

class MfgNojamPolicy final : public MfgPowerPolicy {
 public:
  MfgNojamPolicy(const config::PowerConfig& power, const config::ChannelConfig& channel)
      : MfgPowerPolicy(power, channel, /*jammingAware=*/false) {}
  [[nodiscard]] std::string_view name() const override { return "mfg_nojam"; }
  [[nodiscard]] std::string_view description() const override { return kMfgNojamDescription; }
};

}  // namespace

std::unique_ptr<PowerPolicy> makeMfgNojam(const config::PowerConfig& power, const config::ChannelConfig& channel) {
  return std::make_unique<MfgNojamPolicy>(power, channel);
}

}  // namespace swarmtrack::power_variants
