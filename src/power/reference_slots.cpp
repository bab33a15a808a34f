#include "swarmtrack/power/reference_slots.hpp"

#include "swarmtrack/core/check.hpp"

#include <cmath>
#include <numbers>

namespace swarmtrack {

JammedCells makeJammedCells(int cells, int uavsPerCell, double radius, double ringRadius, double altitude) {
  SWARMTRACK_CHECK(cells >= 1 && uavsPerCell >= 1 && radius > 0.0, "makeJammedCells: bad sizes");
  JammedCells world;
  world.uavs.resize(cells * uavsPerCell, 3);
  world.jammers.resize(cells, 3);
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));  // golden angle
  for (int c = 0; c < cells; ++c) {
    const double angle = 2.0 * std::numbers::pi * c / cells;
    const Vec3 centre(ringRadius * std::cos(angle), ringRadius * std::sin(angle), altitude);
    world.jammers.row(c) = centre.transpose();
    for (int k = 0; k < uavsPerCell; ++k) {
      // Fibonacci sphere: z uniform in (-1, 1), azimuth advancing by the golden angle.
      const double z = 1.0 - (2.0 * k + 1.0) / uavsPerCell;
      const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double phi = golden * k;
      const Vec3 offset(r * std::cos(phi), r * std::sin(phi), z);
      world.uavs.row(c * uavsPerCell + k) = (centre + radius * offset).transpose();
    }
  }
  return world;
}

}  // namespace swarmtrack
