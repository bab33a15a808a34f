#pragma once
// Collision counting (SPEC §1): counted, never ignored.
//   UAV–UAV     closer than r_collide (each pair once; an all-pairs scan of
//               the coordinate columns below 512 UAVs, a cell list above)
//   UAV–box     the UAV is in the closed box (distance 0: on the surface or inside)
//   UAV–jammer  closer than r_collide
// One call counts one instant; the engine sums over steps, so a pair that
// stays in contact for k steps counts k times.

#include "swarmtrack/core/types.hpp"
#include "swarmtrack/world/box.hpp"
#include "swarmtrack/world/cell_list.hpp"
#include "swarmtrack/world/obstacle.hpp"

#include <vector>

namespace swarmtrack {

struct CollisionCounts {
  int uavUav = 0;       ///< pairs of UAVs closer than r_collide
  int uavObstacle = 0;  ///< (UAV, box) pairs with the UAV in the box
  int uavJammer = 0;    ///< (UAV, jammer) pairs closer than r_collide

  [[nodiscard]] int total() const { return uavUav + uavObstacle + uavJammer; }
  CollisionCounts& operator+=(const CollisionCounts& other) {
    uavUav += other.uavUav;
    uavObstacle += other.uavObstacle;
    uavJammer += other.uavJammer;
    return *this;
  }
  bool operator==(const CollisionCounts&) const = default;
};

/// Counts the collisions of one configuration. `scratch` is rebuilt over
/// `uavs` (cell size r_collide) when the cell list is used, and kept by the
/// caller to avoid allocation.
/// When `perUav` is given (resized to N), perUav[i] += the collisions UAV i is
/// part of (a UAV pair counts for both UAVs).
CollisionCounts countCollisions(const Points& uavs, const Obstacles& obstacles, const Points& jammers, double rCollide,
                                CellList& scratch, std::vector<int>* perUav = nullptr);

}  // namespace swarmtrack
