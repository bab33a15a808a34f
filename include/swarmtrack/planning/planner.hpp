#pragma once
// Trajectory planning (SPEC §4, Algorithm 2): the planner family (one
// interface, one registry). A planner is immutable after construction; all
// it remembers between steps is its PlannerState, which the engine copies to
// dry-run a slot (predict) and throws away.

#include "swarmtrack/core/registry.hpp"
#include "swarmtrack/core/rng.hpp"
#include "swarmtrack/core/types.hpp"
#include "swarmtrack/planning/config.hpp"
#include "swarmtrack/world/box.hpp"
#include "swarmtrack/world/obstacle.hpp"

#include <memory>
#include <string_view>
#include <vector>

namespace swarmtrack {

class NeighbourLists;

/// Per-slot gains the engine adapts (eqs. 32-33); the planner reads them.
struct PlannerGains {
  double kRep = 10.0;  ///< UAV repulsion gain k_rep(lambda)
  double kJam = 10.0;  ///< jammer repulsion gain k_jam(lambda)
};

/// What a planner sees at one step. Spans/refs stay valid for the call only.
struct PlanningInput {
  const Points* uavs = nullptr;          ///< N x 3 current positions
  const Points* goals = nullptr;         ///< N x 3 goal of every UAV (its target, or its estimate of it)
  const Points* jammers = nullptr;       ///< M x 3 jammer positions
  const Obstacles* obstacles = nullptr;  ///< buildings (world/obstacle.hpp)
  PlannerGains gains;
  double stepLength = 0.5;                          ///< L, m
  double holdRadius = 10.0;                         ///< a UAV within this of its goal holds (d_max)
  config::HoldRule hold = config::HoldRule::kStay;  ///< how it holds: stay, or follow its goal
  const Points* goalVelocities = nullptr;           ///< N x 3, m/s: how each goal moves (hold: follow; none: stay)
  double stepDuration = 0.1;                        ///< dt, s
  double maxSpeed = 20.0;                           ///< v_max, m/s
  double followRadius = 5.0;                        ///< hold: follow closes in to this distance of the goal, m
};

/// Where UAV i at x goes while it holds near `goal`: x (hold: stay); or
/// (hold: follow) x plus the goal's displacement over one step, plus a move
/// towards the goal while farther than followRadius, in all at most
/// min(L, v_max dt), the goal's displacement first.
Vec3 holdPosition(const PlanningInput& input, Index i, const Vec3& x, const Vec3& goal);

/// Everything one planner variant remembers between steps. Each variant
/// defines its own (ApfState, SamplingState) and accepts only that one.
class PlannerState {
 public:
  virtual ~PlannerState() = default;
  [[nodiscard]] virtual std::unique_ptr<PlannerState> clone() const = 0;
  /// Becomes a copy of `other` (the same variant), reusing this one's storage.
  virtual void assign(const PlannerState& other) = 0;
  /// The neighbour lists of the positions the last step started from, when
  /// the variant built them in that step (the safety layer then cuts its own
  /// from them instead of building them again); null otherwise.
  [[nodiscard]] virtual const NeighbourLists* stepNeighbours() const { return nullptr; }
};

/// Moves every UAV at most L per step.
class Planner {
 public:
  virtual ~Planner() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// Fresh state for N UAVs: no history, no path, no escape.
  [[nodiscard]] virtual std::unique_ptr<PlannerState> initialState(int uavCount) const = 0;
  /// Writes the next position of every UAV into `next` (N x 3). `state` must
  /// come from this planner's initialState (another variant's: InternalError).
  virtual void step(const PlanningInput& input, PlannerState& state, Points& next, Rng& rng) const = 0;
};

/// The planner variants by config name; each variant's file defines its entry.
using PlannerRegistry = Registry<Planner, const config::PlanningConfig&>;
const PlannerRegistry& plannerRegistry();

/// The planner named by `planning.planner`, with its tunables. rrt and
/// rrt_connect throw config::ConfigError when built without OMPL.
std::unique_ptr<Planner> makePlanner(const config::PlanningConfig& config);

}  // namespace swarmtrack
