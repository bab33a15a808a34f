// The power policy registry: name → factory, in one table.
#include "swarmtrack/power/power_policy.hpp"

#include "variants.hpp"

#include <stdexcept>

namespace swarmtrack {

namespace {

struct Entry {
  PowerPolicyInfo info;
  std::unique_ptr<PowerPolicy> (*make)(const config::PowerConfig&, const config::ChannelConfig&);
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = {
      {{"jamfg", power_variants::kJamfgDescription}, &power_variants::makeJamfg},
      {{"mfg_nojam", power_variants::kMfgNojamDescription}, &power_variants::makeMfgNojam},
      {{"fractional", power_variants::kFractionalDescription}, &power_variants::makeFractional},
      {{"uniform", power_variants::kUniformDescription}, &power_variants::makeUniform},
  };
  return table;
}

}  // namespace

const std::vector<PowerPolicyInfo>& powerPolicies() {
  static const std::vector<PowerPolicyInfo> infos = [] {
    std::vector<PowerPolicyInfo> out;
    for (const auto& entry : entries()) out.push_back(entry.info);
    return out;
  }();
  return infos;
}

std::span<const std::string_view> powerPolicyNames() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> out;
    for (const auto& entry : entries()) out.push_back(entry.info.name);
    return out;
  }();
  return names;
}

std::unique_ptr<PowerPolicy> makePowerPolicy(const config::PowerConfig& power, const config::ChannelConfig& channel) {
  for (const auto& entry : entries()) {
    if (entry.info.name == power.policy) return entry.make(power, channel);
  }
  throw std::invalid_argument("unknown power policy '" + power.policy + "'");
}

}  // namespace swarmtrack
