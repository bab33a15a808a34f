#include "swarmtrack/world/geojson.hpp"

#include "swarmtrack/core/config/archive.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace swarmtrack {

namespace {

constexpr double kSemiMajor = 6378137.0;             // WGS 84 a, m
constexpr double kFlattening = 1.0 / 298.257223563;  // WGS 84 f
constexpr double kDegree = std::numbers::pi / 180.0;

Vec3 ecef(double lon, double lat) {
  const double e2 = kFlattening * (2.0 - kFlattening);
  const double s = std::sin(lat * kDegree);
  const double c = std::cos(lat * kDegree);
  const double n = kSemiMajor / std::sqrt(1.0 - e2 * s * s);  // prime vertical radius
  return {n * c * std::cos(lon * kDegree), n * c * std::sin(lon * kDegree), n * (1.0 - e2) * s};
}

struct FeatureError {
  std::string reason;
};

/// A number property, also when written as text ("12", "12 m", "12.5").
bool numberProperty(const nlohmann::json& properties, const char* key, double& value) {
  if (!properties.is_object() || !properties.contains(key)) return false;
  const nlohmann::json& v = properties.at(key);
  if (v.is_number()) {
    value = v.get<double>();
  } else if (v.is_string()) {
    std::istringstream in(v.get<std::string>());
    if (!(in >> value)) throw FeatureError{std::string(key) + " = '" + v.get<std::string>() + "' is not a number"};
  } else {
    throw FeatureError{std::string(key) + " is not a number"};
  }
  if (!std::isfinite(value) || value < 0.0) throw FeatureError{std::string(key) + " must be a finite number >= 0"};
  return true;
}

struct Heights {
  double base = 0.0;
  double top = 0.0;
};

Heights heightsOf(const nlohmann::json& properties, const config::BuildingsConfig& buildings) {
  Heights h;
  double levels = 0.0;
  if (numberProperty(properties, "height", h.top)) {
  } else if (numberProperty(properties, "building:levels", levels)) {
    h.top = levels * buildings.level_height;
  } else {
    h.top = buildings.default_height;
  }
  numberProperty(properties, "min_height", h.base);
  if (!(h.top > h.base)) {
    throw FeatureError{"height " + config::formatNumber(h.top) + " m is not above min_height " +
                       config::formatNumber(h.base) + " m"};
  }
  return h;
}

/// The outer ring of one polygon's coordinates, projected (inner rings dropped).
Obstacle prismOf(const nlohmann::json& rings, const Heights& h, const config::BuildingsConfig& buildings) {
  if (!rings.is_array() || rings.empty() || !rings[0].is_array()) throw FeatureError{"a polygon without an outer ring"};
  std::vector<std::vector<double>> corners;
  for (const nlohmann::json& position : rings[0]) {
    if (!position.is_array() || position.size() < 2 || !position[0].is_number() || !position[1].is_number()) {
      throw FeatureError{"corner " + std::to_string(corners.size()) + " is not a [lon, lat] pair of numbers"};
    }
    const double lon = position[0].get<double>();
    const double lat = position[1].get<double>();
    if (!std::isfinite(lon) || !std::isfinite(lat) || std::abs(lat) > 90.0) {
      throw FeatureError{"corner " + std::to_string(corners.size()) + " is not a finite lon/lat"};
    }
    const Vec2 local = eastNorth(lon, lat, buildings.origin[0], buildings.origin[1]);
    corners.push_back({local.x(), local.y()});
  }
  const std::string problem = config::footprintProblem(corners);
  if (!problem.empty()) throw FeatureError{problem};
  std::vector<Vec2> footprint;
  for (const auto& c : corners) footprint.emplace_back(c[0], c[1]);
  return Obstacle::prism(std::move(footprint), h.base, h.top);
}

void addFeature(const nlohmann::json& feature, const config::BuildingsConfig& buildings, std::vector<Obstacle>& out) {
  if (!feature.is_object() || !feature.contains("geometry")) throw FeatureError{"not a Feature with a geometry"};
  const nlohmann::json& geometry = feature.at("geometry");
  if (geometry.is_null()) return;
  if (!geometry.is_object() || !geometry.contains("type") || !geometry.contains("coordinates")) {
    if (geometry.is_object() && geometry.value("type", "") == "GeometryCollection") return;
    throw FeatureError{"geometry without type and coordinates"};
  }
  const std::string type = geometry.at("type").is_string() ? geometry.at("type").get<std::string>() : "";
  if (type != "Polygon" && type != "MultiPolygon") return;  // points and lines are not footprints
  const nlohmann::json empty = nlohmann::json::object();
  const Heights h = heightsOf(feature.contains("properties") ? feature.at("properties") : empty, buildings);
  const nlohmann::json& coordinates = geometry.at("coordinates");
  if (type == "Polygon") {
    out.push_back(prismOf(coordinates, h, buildings));
    return;
  }
  if (!coordinates.is_array() || coordinates.empty()) throw FeatureError{"a MultiPolygon without polygons"};
  for (const nlohmann::json& polygon : coordinates) out.push_back(prismOf(polygon, h, buildings));
}

}  // namespace

Vec2 eastNorth(double lon, double lat, double lon0, double lat0) {
  const Vec3 d = ecef(lon, lat) - ecef(lon0, lat0);
  const double sl = std::sin(lon0 * kDegree);
  const double cl = std::cos(lon0 * kDegree);
  const double sp = std::sin(lat0 * kDegree);
  const double cp = std::cos(lat0 * kDegree);
  const double east = -sl * d.x() + cl * d.y();
  const double north = -sp * cl * d.x() - sp * sl * d.y() + cp * d.z();
  return {east, north};
}

std::vector<Obstacle> parseGeoJsonBuildings(const std::string& text, const std::string& name,
                                            const config::BuildingsConfig& buildings) {
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    throw config::ConfigError(name + ": not JSON: " + error.what());
  }
  if (!document.is_object() || document.value("type", "") != "FeatureCollection" || !document.contains("features") ||
      !document.at("features").is_array()) {
    throw config::ConfigError(name + ": not a GeoJSON FeatureCollection (type and a features list)");
  }
  std::vector<Obstacle> prisms;
  const nlohmann::json& features = document.at("features");
  for (std::size_t k = 0; k < features.size(); ++k) {
    try {
      addFeature(features[k], buildings, prisms);
    } catch (const FeatureError& error) {
      throw config::ConfigError(name + ": feature " + std::to_string(k) + ": " + error.reason);
    } catch (const nlohmann::json::exception& error) {
      throw config::ConfigError(name + ": feature " + std::to_string(k) + ": " + error.what());
    }
  }
  return prisms;
}

std::vector<Obstacle> loadGeoJsonBuildings(const config::BuildingsConfig& buildings) {
  std::ifstream in(buildings.geojson, std::ios::binary);
  if (!in) throw config::ConfigError(buildings.geojson + ": cannot read the buildings file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseGeoJsonBuildings(text.str(), buildings.geojson, buildings);
}

}  // namespace swarmtrack
