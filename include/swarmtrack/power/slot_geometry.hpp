#pragma once
// Building a SlotGeometry from channel quantities (SPEC §5: per sub-slot,
// from the slot's predicted trajectory; here also held constant).

#include "swarmtrack/channel/mean_field.hpp"
#include "swarmtrack/power/power_policy.hpp"

namespace swarmtrack {

/// The same representative geometry in every one of `subslots` sub-slots.
SlotGeometry constantSlotGeometry(double linkGain, double meanGainUav, double meanGainJammer, int population,
                                  int jammers, int subslots, double stepDuration);

/// From exact mean gains (g, ḡ^U, ḡ^J, N_c) held over the slot.
SlotGeometry constantSlotGeometry(const MeanFieldGains& gains, int jammers, int subslots, double stepDuration);

/// Appends one sub-slot's gains (for geometry that changes within the slot).
void appendSubslot(SlotGeometry& geometry, const MeanFieldGains& gains);

}  // namespace swarmtrack
