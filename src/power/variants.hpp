#pragma once
// Factories of the power policy variants, one per file; the table in
// power_policy.cpp lists them by name.

#include "swarmtrack/power/power_policy.hpp"

namespace swarmtrack::power_variants {

std::unique_ptr<PowerPolicy> makeJamfg(const config::PowerConfig& power, const config::ChannelConfig& channel);
std::unique_ptr<PowerPolicy> makeMfgNojam(const config::PowerConfig& power, const config::ChannelConfig& channel);
std::unique_ptr<PowerPolicy> makeFractional(const config::PowerConfig& power, const config::ChannelConfig& channel);
std::unique_ptr<PowerPolicy> makeUniform(const config::PowerConfig& power, const config::ChannelConfig& channel);

inline constexpr std::string_view kJamfgDescription =
    "JA-MFG (paper §III-C, Algorithm 3): mean-field game with inter-UAV interference and jamming mean fields";
inline constexpr std::string_view kMfgNojamDescription =
    "MFG without jamming awareness ([06] baseline): the same game with the jamming mean field dropped";
inline constexpr std::string_view kFractionalDescription =
    "fractional power control: p = min(p_max, p_max (g/g_ref)^-s), g_ref = mean gain at 10 m, s = 0.5";
inline constexpr std::string_view kUniformDescription =
    "uniform power: p = min(p_max, e0/T), which equals p_max at the defaults";

}  // namespace swarmtrack::power_variants
