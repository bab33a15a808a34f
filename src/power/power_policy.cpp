// The power policy registry. Each variant's file defines its entry (name,
// description, factory) as `PowerPolicyRegistry::Entry <variant>Entry()`;
// the list below declares and registers them, so a new policy is one new
// file plus one X(...) here. The order is the order `swarmtrack list` prints.
#include "swarmtrack/power/power_policy.hpp"

#define SWARMTRACK_POWER_POLICIES(X) X(jamfg) X(mfgNojam) X(fractional) X(uniform)

namespace swarmtrack {

namespace power_variants {
#define SWARMTRACK_DECLARE_POWER_POLICY(variant) PowerPolicyRegistry::Entry variant##Entry();
SWARMTRACK_POWER_POLICIES(SWARMTRACK_DECLARE_POWER_POLICY)
#undef SWARMTRACK_DECLARE_POWER_POLICY
}  // namespace power_variants

const PowerPolicyRegistry& powerPolicyRegistry() {
#define SWARMTRACK_LIST_POWER_POLICY(variant) power_variants::variant##Entry(),
  static const PowerPolicyRegistry registry{SWARMTRACK_POWER_POLICIES(SWARMTRACK_LIST_POWER_POLICY)};
#undef SWARMTRACK_LIST_POWER_POLICY
  return registry;
}

std::span<const std::string_view> powerPolicyNames() { return powerPolicyRegistry().names(); }

std::unique_ptr<PowerPolicy> makePowerPolicy(const config::PowerConfig& power, const config::ChannelConfig& channel) {
  return powerPolicyRegistry().make(power.policy, power, channel);
}

}  // namespace swarmtrack
