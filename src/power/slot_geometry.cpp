#include "swarmtrack/power/slot_geometry.hpp"

#include "swarmtrack/core/check.hpp"

namespace swarmtrack {

SlotGeometry constantSlotGeometry(double linkGain, double meanGainUav, double meanGainJammer, int population,
                                  int jammers, int subslots, double stepDuration) {
  SWARMTRACK_CHECK(subslots >= 1, "constantSlotGeometry: need at least one sub-slot");
  SlotGeometry geometry;
  geometry.linkGain.assign(static_cast<std::size_t>(subslots), linkGain);
  geometry.meanGainUav.assign(static_cast<std::size_t>(subslots), meanGainUav);
  geometry.meanGainJammer.assign(static_cast<std::size_t>(subslots), meanGainJammer);
  geometry.population = population;
  geometry.jammers = jammers;
  geometry.stepDuration = stepDuration;
  return geometry;
}

SlotGeometry constantSlotGeometry(const MeanFieldGains& gains, int jammers, int subslots, double stepDuration) {
  return constantSlotGeometry(gains.linkGain, gains.meanGainUav, gains.meanGainJammer, gains.population, jammers,
                              subslots, stepDuration);
}

void appendSubslot(SlotGeometry& geometry, const MeanFieldGains& gains) {
  geometry.linkGain.push_back(gains.linkGain);
  geometry.meanGainUav.push_back(gains.meanGainUav);
  geometry.meanGainJammer.push_back(gains.meanGainJammer);
  geometry.population = gains.population;
}

}  // namespace swarmtrack
