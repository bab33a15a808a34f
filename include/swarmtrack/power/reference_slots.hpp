#pragma once
// Constructed geometries for the power-control experiments and tests (F6-9).

#include "swarmtrack/core/types.hpp"

namespace swarmtrack {

/// A jamming-dominated slot (docs/model.md §5, "jamming-dominated slot"):
/// `cells` jammers on a horizontal ring of `ringRadius` at `altitude` (the
/// paper's target start ring, so cells are hundreds of metres apart), each
/// with `uavsPerCell` UAVs on a sphere of `radius` around it (Fibonacci
/// points). Every UAV, hence every receiver, is exactly `radius` from its
/// cell's jammer. With few UAVs per cell the jamming at a receiver exceeds the
/// inter-UAV interference even when every UAV transmits at p_max.
struct JammedCells {
  Points uavs;     ///< cells·uavsPerCell x 3, m
  Points jammers;  ///< cells x 3, m
};

JammedCells makeJammedCells(int cells = 5, int uavsPerCell = 5, double radius = 3.0, double ringRadius = 350.0,
                            double altitude = 30.0);

}  // namespace swarmtrack
