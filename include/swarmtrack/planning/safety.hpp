#pragma once
// The safety layer (planning.safety: project). Whatever a planner proposes,
// no move enters a building, and no UAV ends a step within r_collide of a
// jammer or of another UAV's new position. The engine applies it after every
// planner step, the slot's prediction dry run included, so prediction reuse
// stays exact.
//
// Per UAV, in index order:
//   1. boxes: a move that would come within `clearance` of a box ends at
//      the nearest point a straight move reaches: on the nearest face plane
//      of that box that the start lies behind (the largest progress the box
//      allows); collide and slide when that does not settle;
//   2. balls of radius r_collide + clearance around every jammer and every
//      other UAV (a lower index: its new position; a higher one: its current
//      position, which it may always keep): an end point inside one is pushed
//      out radially and step 1 is repeated from the start;
//   3. if that fails, the move is shortened (1/2, 1/4, 1/8, then none).
// A UAV that stands inside a ball (a jammer moved into it) backs out by at
// most the step length. Keeping its current position is always safe for a
// UAV that stands clear, so every later UAV has a safe choice.
//
// Prisms and cylinders (world/obstacle.hpp): after step 1, an end point
// within clearance / 2 of one, or a move that crosses one, is put at the
// nearest point of its surface plus `clearance` along the way out (a slide
// along the wall), a few rounds, the move kept within L; a move that still
// does not settle stays where it is. Box-only worlds skip this part.

#include "swarmtrack/core/types.hpp"
#include "swarmtrack/world/box.hpp"
#include "swarmtrack/world/cell_list.hpp"
#include "swarmtrack/world/neighbour_lists.hpp"
#include "swarmtrack/world/obstacle.hpp"

#include <vector>

namespace swarmtrack::planning {

struct SafetySettings {
  double collisionRadius = 0.5;  ///< r_collide, m
  double clearance = 0.01;       ///< kept from every box, and added to r_collide, m
  double maxStep = 0.5;          ///< L: no move is made longer, m
  /// From this many UAVs the ends are first computed on the OpenMP threads
  /// against the proposed moves, then kept or recomputed in index order
  /// (the same ends as the plain in-order pass below it).
  int threadedFrom = 4096;
};

/// What one call did.
struct SafetyReport {
  int changed = 0;     ///< moves the layer changed
  int unresolved = 0;  ///< UAVs left inside a ball: no safe point within reach
};

/// Storage reused between calls.
struct SafetyScratch {
  NeighbourLists neighbours;  ///< each UAV's candidates: current positions within r_collide + clearance + 2 L
  CellList jammerCells;       ///< the jammers
  Points ends;                ///< each UAV's end against the proposed moves of all others
  std::vector<unsigned char> endUnresolved, moved;
};

/// The end point of the move from `from` (outside every box's clearance
/// band) towards `to`: stopped `clearance` before the first box it would
/// reach, sliding along the face, edge or corner it meets.
/// Only the box kind of `boxes` is seen here.
Vec3 slideAlongBoxes(const Vec3& from, const Vec3& to, const Obstacles& boxes, double clearance);

/// Makes the proposed moves current -> next safe, rewriting `next` (N x 3).
/// `candidates` (may be null): neighbour lists of `current` that the planner
/// built; when their radius reaches the layer's, its own are cut from them
/// (the same lists) instead of built.
SafetyReport applySafety(const Points& current, Points& next, const Obstacles& boxes, const Points& jammers,
                         const SafetySettings& settings, SafetyScratch& scratch,
                         const NeighbourLists* candidates = nullptr);

}  // namespace swarmtrack::planning
