#pragma once
// Building footprints from GeoJSON (RFC 7946) as OpenStreetMap exports
// them: every Polygon and MultiPolygon of a FeatureCollection becomes a
// prism. Heights: the `height` property, else `building:levels` x
// level_height, else default_height; `min_height` is the base. Holes (inner
// rings) are dropped: the outer ring is the building. Other geometry types
// (Point, LineString, null) are skipped. Lon/lat go to a local east-north
// frame around the origin by the WGS 84 tangent plane (docs/buildings.md).

#include "swarmtrack/world/config.hpp"
#include "swarmtrack/world/obstacle.hpp"

#include <string>
#include <vector>

namespace swarmtrack {

/// East and north of (lon, lat) from (lon0, lat0), m: the WGS 84 point
/// projected orthogonally onto the tangent plane at the origin. Distances
/// within 10 km of the origin are off by under 1e-6 of their length.
Vec2 eastNorth(double lon, double lat, double lon0, double lat0);

/// The prisms of the GeoJSON text (`name` is the file named in errors).
/// Throws config::ConfigError "NAME: feature N: reason" (N counts from 0, as
/// the features array does) for a footprint with fewer than 3 corners, a
/// coordinate that is not a finite number, a self-intersection, or a bad
/// height; "NAME: reason" for text that is not a FeatureCollection.
std::vector<Obstacle> parseGeoJsonBuildings(const std::string& text, const std::string& name,
                                            const config::BuildingsConfig& buildings);

/// parseGeoJsonBuildings of the file `buildings.geojson` (as given: the
/// scenario loader makes it relative to the scenario file).
std::vector<Obstacle> loadGeoJsonBuildings(const config::BuildingsConfig& buildings);

}  // namespace swarmtrack
