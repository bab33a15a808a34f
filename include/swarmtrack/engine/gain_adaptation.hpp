#pragma once
// Repulsion gain adaptation at the end of a slot (eqs. 31-33, SPEC §6 2d).

#include "swarmtrack/engine/config.hpp"
#include "swarmtrack/planning/planner.hpp"

namespace swarmtrack {

/// k_rep(λ+1) = k_rep(λ) + (Ī^U − I_th^U)/I_th^U when Ī^U > I_th^U (eq. 32),
/// k_jam likewise from Ī^J (eq. 33); both capped at k_max unless it is none.
/// `averageUav`, `averageJam` are the slot averages of eq. (31), W.
PlannerGains adaptGains(const PlannerGains& gains, double averageUav, double averageJam,
                        const config::EngineConfig& engine);

}  // namespace swarmtrack
