#pragma once
// The bounding box of many points, and the size from which such per-point
// loops run on the OpenMP threads.

#include <cstddef>

namespace swarmtrack {

/// From this many elements a loop whose elements are independent of each
/// other runs on the OpenMP threads (below it the threads cost more than
/// they save).
inline constexpr std::size_t kThreadedLoopsFrom = 16384;

/// The smallest and largest coordinates of the n >= 1 points (columns x, y,
/// z) into lo and hi. Min and max are exact, so the box is the same on any
/// number of threads. False when a coordinate is not finite (lo and hi are
/// then meaningless).
bool boundingBox(const double* x, const double* y, const double* z, std::size_t n, double lo[3], double hi[3]);

}  // namespace swarmtrack
