#pragma once
// The multi-agent environment's parameters (swarmtrack.env, docs/python.md):
// the reward weights and the observation's size. The engine does not read
// them; they live in the scenario so that an experiment is one file.

#include "swarmtrack/core/config/archive.hpp"

namespace swarmtrack::config {

struct EnvConfig {
  double reward_sinr = 1.0;      ///< reward for a link at or above the SINR threshold this step
  double reward_energy = 1.0;    ///< weight of the energy spent this step, per energy_max
  double reward_distance = 0.1;  ///< weight of the distance to the target, per d_max
  int neighbours = 4;            ///< nearest UAVs in each observation
  bool heading = false;          ///< actions carry a heading change (else the planner flies)
  double max_turn = 0.5;         ///< largest heading change per step, rad

  template <class A>
  void visit(A& a) {
    a.field("reward_sinr", reward_sinr, "reward for SINR at or above the threshold", nonNegative());
    a.field("reward_energy", reward_energy, "weight of energy spent per step (per e0)", nonNegative());
    a.field("reward_distance", reward_distance, "weight of the distance to the target (per d_max)", nonNegative());
    a.field("neighbours", neighbours, "nearest UAVs observed", atLeast(0));
    a.field("heading", heading, "actions carry a heading change");
    a.field("max_turn", max_turn, "largest heading change per step, rad", nonNegative());
  }
  bool operator==(const EnvConfig&) const = default;
};

}  // namespace swarmtrack::config
