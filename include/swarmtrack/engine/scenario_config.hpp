#pragma once
// The whole scenario: every parameter of SPEC §1-§6 with its default.

#include "swarmtrack/association/config.hpp"
#include "swarmtrack/channel/config.hpp"
#include "swarmtrack/engine/config.hpp"
#include "swarmtrack/engine/env_config.hpp"
#include "swarmtrack/planning/config.hpp"
#include "swarmtrack/power/config.hpp"
#include "swarmtrack/world/config.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace swarmtrack::config {

struct ScenarioConfig {
  std::string name = "paper";  ///< label written into every output
  std::uint64_t seed = 1;      ///< default seed (the CLI's --seed overrides it)
  WorldConfig world;
  TimeConfig time;
  ChannelConfig channel;
  AssociationConfig association;
  PlanningConfig planning;
  PowerConfig power;
  EngineConfig engine;
  EnvConfig env;  ///< swarmtrack.env only (Python)

  template <class A>
  void visit(A& a) {
    a.field("name", name, "scenario label");
    a.field("seed", seed, "default seed");
    a.field("world", world, "");
    a.field("time", time, "");
    a.field("channel", channel, "");
    a.field("association", association, "");
    a.field("planning", planning, "");
    a.field("power", power, "");
    a.field("engine", engine, "");
    a.field("env", env, "");
  }
  void validate(const Scope& scope) const {
    const double speed = world.step_length / time.stepDuration();
    if (speed > world.v_max * (1.0 + 1e-12)) {
      scope.fail(
          "world.step_length", world.step_length,
          "L / dt = " + formatNumber(speed) + " m/s exceeds v_max = " + formatNumber(world.v_max) + " m/s (P1g)");
    }
    if (world.deployment.kind == DeploymentKind::kClustered && world.deployment.groups > world.uavs) {
      scope.fail("world.deployment.groups", std::to_string(world.deployment.groups), "more groups than UAVs");
    }
  }
  bool operator==(const ScenarioConfig&) const = default;
};

/// Reads and validates a scenario file (with the files its `base:` names)
/// and the overrides over it, in order; `extra`: names a choice accepts
/// beyond its registry's (user variants). Throws ConfigError.
ScenarioConfig loadScenario(const std::string& file, const std::vector<Override>& overrides = {},
                            const ExtraChoices& extra = {});

}  // namespace swarmtrack::config
