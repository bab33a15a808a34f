#pragma once
// The watchdog's checks inside the engine (the public part:
// include/swarmtrack/engine/watchdog.hpp).

#include "run_state.hpp"

#include "swarmtrack/engine/watchdog.hpp"

namespace swarmtrack::engine_detail {

/// Throws NumericalFault at the first non-finite state or metric of this step.
void checkFinite(const RunState& state, const StepRecord& record);

/// Fault injection for the tests of the watchdog: with the environment
/// variable SWARMTRACK_INJECT_NAN=S, the power of UAV 0 becomes NaN at step S
/// (before the check). Unset (always, outside those tests), it does nothing.
void injectFault(RunState& state);

}  // namespace swarmtrack::engine_detail
