#pragma once
// A scenario: the resolved config and what is derived from it once (the
// obstacles). Immutable during a run; the engine steps a WorldState.

#include "swarmtrack/engine/scenario_config.hpp"
#include "swarmtrack/world/obstacle.hpp"
#include "swarmtrack/world/world.hpp"

#include <vector>

namespace swarmtrack {

struct Scenario {
  config::ScenarioConfig config;
  Obstacles obstacles;  ///< world.obstacles and world.buildings

  explicit Scenario(config::ScenarioConfig cfg);
  [[nodiscard]] int uavCount() const { return config.world.uavs; }
  [[nodiscard]] int targetCount() const { return config.world.targets; }
  [[nodiscard]] double stepDuration() const { return config.time.stepDuration(); }
};

/// The initial world of run `run` of `seed` (see world.hpp).
inline WorldState makeInitialState(const Scenario& scenario, std::uint64_t seed, std::uint64_t run) {
  return makeInitialState(scenario.config.world, seed, run);
}

}  // namespace swarmtrack
