#include "swarmtrack/engine/gain_adaptation.hpp"

#include <algorithm>

namespace swarmtrack {

PlannerGains adaptGains(const PlannerGains& gains, double averageUav, double averageJam,
                        const config::EngineConfig& engine) {
  PlannerGains next = gains;
  const double thresholdUav = engine.interference_threshold_uav;
  const double thresholdJam = engine.interference_threshold_jam;
  if (averageUav > thresholdUav) next.kRep += (averageUav - thresholdUav) / thresholdUav;  // eq. (32)
  if (averageJam > thresholdJam) next.kJam += (averageJam - thresholdJam) / thresholdJam;  // eq. (33)
  if (engine.k_max) {
    next.kRep = std::min(next.kRep, *engine.k_max);
    next.kJam = std::min(next.kJam, *engine.k_max);
  }
  return next;
}

}  // namespace swarmtrack
