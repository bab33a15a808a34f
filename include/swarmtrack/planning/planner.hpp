#pragma once
// Trajectory planning (SPEC §4, Algorithm 2): one interface per family.
// CONTRACT used by the engine (issue 6); variants may add members, not change these.

#include "swarmtrack/core/rng.hpp"
#include "swarmtrack/core/types.hpp"
#include "swarmtrack/planning/config.hpp"
#include "swarmtrack/world/box.hpp"
#include "swarmtrack/world/neighbour_lists.hpp"

#include <memory>
#include <span>
#include <string_view>
#include <vector>

namespace swarmtrack {

/// Per-slot gains the engine adapts (eqs. 32-33); the planner reads them.
struct PlannerGains {
  double kRep = 10.0;  ///< UAV repulsion gain k_rep(lambda)
  double kJam = 10.0;  ///< jammer repulsion gain k_jam(lambda)
};

/// What a planner sees at one step. Spans/refs stay valid for the call only.
struct PlanningInput {
  const Points* uavs = nullptr;     ///< N x 3 current positions
  const Points* goals = nullptr;    ///< N x 3 goal of every UAV (its target, or its estimate of it)
  const Points* jammers = nullptr;  ///< M x 3 jammer positions
  const std::vector<Box>* obstacles = nullptr;
  PlannerGains gains;
  double stepLength = 0.5;   ///< L, m
  double holdRadius = 10.0;  ///< a UAV within this of its goal holds position (d_max)
};

/// Everything a planner remembers between steps, as a plain copyable value,
/// so the engine can dry-run a slot (predict) from a copy and throw it away.
struct PlannerMemory {
  Points previousDirection;               ///< N x 3 unit direction of the last move (0: none yet)
  std::vector<std::vector<Vec3>> recent;  ///< last W positions of each moving UAV (balance detection)
  std::vector<int> balanceEvents;         ///< per UAV: balance points detected
  std::vector<std::vector<Vec3>> paths;   ///< sampling planners: the planned path per UAV
  std::vector<int> pathCursor;            ///< sampling planners: next waypoint per UAV

  // Added by the planning module (issue 4); all per UAV unless stated.
  std::vector<int> recentHead;       ///< APF: `recent` is a ring of capacity W; index of its oldest entry once full
  std::vector<int> escapeRemaining;  ///< APF: steps left in the current balance-point escape (0: none)
  Points escapeDirection;            ///< APF: N x 3 escape direction e of the current escape (tangent escape)
  std::vector<int> planStatus;       ///< sampling planners: 0 not planned, 1 exact, 2 approximate, 3 failed (holds)
  NeighbourLists neighbours;  ///< scratch: UAV neighbours within d0 (rebuilt each step), kept to avoid re-allocation

  /// Every per-UAV field sized for `uavCount` UAVs and zeroed (no history, no path, no escape).
  static PlannerMemory sized(int uavCount);
};

/// Moves every UAV at most L per step.
class Planner {
 public:
  virtual ~Planner() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// Fresh memory for N UAVs.
  [[nodiscard]] virtual PlannerMemory initialMemory(int uavCount) const = 0;
  /// Writes the next position of every UAV into `next` (N x 3).
  virtual void step(const PlanningInput& input, PlannerMemory& memory, Points& next, Rng& rng) const = 0;
};

/// The planner named by `planning.planner`. Throws std::invalid_argument
/// for an unknown name (and for rrt/rrt_connect when built without OMPL).
std::unique_ptr<Planner> makePlanner(const config::PlanningConfig& config);

/// A registered planner variant: its config name and a one-line description.
struct PlannerInfo {
  std::string_view name;
  std::string_view description;
};

/// Every variant makePlanner knows, in a fixed order.
std::span<const PlannerInfo> plannerCatalog();

}  // namespace swarmtrack
