#pragma once
// The named purposes of a run's random streams: Rng::stream(seed, run,
// purpose). One list, so that an experiment that re-draws what the engine
// drew (e.g. the energy budgets) names the same stream.

#include <string_view>

namespace swarmtrack::streams {

inline constexpr std::string_view kDeployment = "deployment";  ///< initial UAV positions
inline constexpr std::string_view kTargets = "targets";        ///< target headings
inline constexpr std::string_view kAssociation = "association";
inline constexpr std::string_view kPlanner = "planner";
inline constexpr std::string_view kFading = "fading";             ///< small-scale fading draws
inline constexpr std::string_view kEnergy = "energy";             ///< energy budgets e_i(0)
inline constexpr std::string_view kEnergyNoise = "energy-noise";  ///< nu dW in execution
inline constexpr std::string_view kProbes = "probes";             ///< Proposition 1 probe pairs (`scenario`)
/// One planner flown alone (Fig. 13); not the engine's `planner` stream.
inline constexpr std::string_view kSingleFlight = "planning";

}  // namespace swarmtrack::streams
