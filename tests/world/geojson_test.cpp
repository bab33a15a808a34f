// GeoJSON footprints: the local frame (a square of 100 m at 45 degrees north,
// its corners computed by hand), the height rules, holes, MultiPolygons, and
// the reasons invalid geometry is refused with.
#include "swarmtrack/world/geojson.hpp"

#include "swarmtrack/core/config/archive.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace swarmtrack {
namespace {

// At latitude 45 deg on WGS 84 (a = 6378137 m, f = 1/298.257223563,
// e^2 = f (2 - f)): meridian radius M = a (1 - e^2) / (1 - e^2 sin^2)^1.5 =
// 6 367 381.8 m, prime vertical N = a / (1 - e^2 sin^2)^0.5 = 6 388 838.3 m.
// 100 m north = 100 / M rad = 0.00089983 deg; 100 m east = 100 / (N cos 45)
// rad = 0.00126828 deg.
constexpr double kLon0 = 7.0;
constexpr double kLat0 = 45.0;
constexpr double kNorth100 = 0.00089983;
constexpr double kEast100 = 0.00126828;

config::BuildingsConfig buildings() {
  config::BuildingsConfig b;
  b.origin = {kLon0, kLat0};
  b.default_height = 10.0;
  return b;
}

std::string ring(const std::string& corners) { return "[[" + corners + "]]"; }

std::string square(double lon, double lat) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "[%.10f, %.10f], [%.10f, %.10f], [%.10f, %.10f], [%.10f, %.10f], [%.10f, %.10f]", lon,
                lat, lon + kEast100, lat, lon + kEast100, lat + kNorth100, lon, lat + kNorth100, lon, lat);
  return buf;
}

std::string feature(const std::string& geometry, const std::string& properties = "{}") {
  return R"({"type": "Feature", "properties": )" + properties + R"(, "geometry": )" + geometry + "}";
}

std::string collection(const std::vector<std::string>& features) {
  std::string text = R"({"type": "FeatureCollection", "features": [)";
  for (std::size_t k = 0; k < features.size(); ++k) text += (k ? ", " : "") + features[k];
  return text + "]}";
}

std::string polygon(const std::string& rings) { return R"({"type": "Polygon", "coordinates": )" + rings + "}"; }

TEST(GeoJson, A100MetreSquareLandsOnItsHandComputedCorners) {
  const auto prisms = parseGeoJsonBuildings(
      collection({feature(polygon(ring(square(kLon0, kLat0))), R"({"height": 12})")}), "square.geojson", buildings());
  ASSERT_EQ(prisms.size(), 1u);
  const auto& f = prisms[0].footprint();
  ASSERT_EQ(f.size(), 4u);
  const std::vector<Vec2> expected{Vec2(0, 0), Vec2(100, 0), Vec2(100, 100), Vec2(0, 100)};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(f[k].x(), expected[k].x(), 0.01) << "corner " << k;
    EXPECT_NEAR(f[k].y(), expected[k].y(), 0.01) << "corner " << k;
  }
  EXPECT_EQ(prisms[0].base(), 0.0);
  EXPECT_EQ(prisms[0].top(), 12.0);
}

TEST(GeoJson, TenKilometresOutDistancesStayWithinATenthOfAPercent) {
  const Vec2 north = eastNorth(kLon0, kLat0 + 100.0 * kNorth100, kLon0, kLat0);
  const Vec2 east = eastNorth(kLon0 + 100.0 * kEast100, kLat0, kLon0, kLat0);
  EXPECT_NEAR(north.norm(), 10000.0, 10.0);
  EXPECT_NEAR(east.norm(), 10000.0, 10.0);
  EXPECT_NEAR(north.x(), 0.0, 1e-6);
}

TEST(GeoJson, HeightsFromHeightThenLevelsThenTheDefault) {
  const std::string sq = polygon(ring(square(kLon0, kLat0)));
  const auto prisms =
      parseGeoJsonBuildings(collection({feature(sq, R"({"height": "21.5", "building:levels": 4})"),
                                        feature(sq, R"({"building:levels": "4"})"),
                                        feature(sq, R"({"building": "yes", "min_height": 3})"), feature(sq, "null")}),
                            "heights.geojson", buildings());
  ASSERT_EQ(prisms.size(), 4u);
  EXPECT_EQ(prisms[0].top(), 21.5);
  EXPECT_EQ(prisms[1].top(), 12.0);
  EXPECT_EQ(prisms[2].base(), 3.0);
  EXPECT_EQ(prisms[2].top(), 10.0);
  EXPECT_EQ(prisms[3].top(), 10.0);
}

TEST(GeoJson, HolesAreDroppedMultiPolygonsSplitPointsSkipped) {
  const std::string outer = "[" + square(kLon0, kLat0) + "]";
  const std::string hole = "[" + square(kLon0 + 0.3 * kEast100, kLat0 + 0.3 * kNorth100) + "]";
  const std::string far = "[" + square(kLon0 + 3 * kEast100, kLat0) + "]";
  const auto prisms = parseGeoJsonBuildings(
      collection({feature(polygon("[" + outer + ", " + hole + "]")),
                  feature(R"({"type": "MultiPolygon", "coordinates": [[)" + outer + "], [" + far + "]]}"),
                  feature(R"({"type": "Point", "coordinates": [7.0, 45.0]})")}),
      "holes.geojson", buildings());
  ASSERT_EQ(prisms.size(), 3u);
  EXPECT_TRUE(prisms[0].contains(Vec3(50, 50, 5))) << "the hole is filled: the outer ring is the building";
  EXPECT_NEAR(prisms[2].footprint()[0].x(), 300.0, 0.1);
}

std::string errorOf(const std::string& text) {
  try {
    parseGeoJsonBuildings(text, "bad.geojson", buildings());
  } catch (const config::ConfigError& error) {
    return error.what();
  }
  return "no error";
}

TEST(GeoJson, InvalidGeometryNamesTheFileTheFeatureAndTheReason) {
  const std::string good = feature(polygon(ring(square(kLon0, kLat0))));
  const std::string bowtie =
      feature(polygon(ring("[7.0, 45.0], [7.001, 45.001], [7.001, 45.0], [7.0, 45.001], [7.0, 45.0]")));
  const std::string two = feature(polygon(ring("[7.0, 45.0], [7.001, 45.001], [7.0, 45.0]")));
  const std::string nan = feature(polygon(ring("[7.0, 45.0], [\"NaN\", 45.001], [7.001, 45.0], [7.0, 45.0]")));
  const std::string nulled = feature(polygon(ring("[7.0, 45.0], [null, 45.001], [7.001, 45.0], [7.0, 45.0]")));
  EXPECT_EQ(errorOf(collection({good, bowtie})), "bad.geojson: feature 1: self-intersection: edges 0 and 2 meet");
  EXPECT_EQ(errorOf(collection({good, good, two})), "bad.geojson: feature 2: fewer than 3 corners");
  EXPECT_EQ(errorOf(collection({nan})), "bad.geojson: feature 0: corner 1 is not a [lon, lat] pair of numbers");
  EXPECT_EQ(errorOf(collection({good, nulled})),
            "bad.geojson: feature 1: corner 1 is not a [lon, lat] pair of numbers");
  EXPECT_EQ(errorOf(collection({feature(polygon(ring(square(kLon0, kLat0))), R"({"height": -4})")})),
            "bad.geojson: feature 0: height must be a finite number >= 0");
  EXPECT_EQ(errorOf("[1, 2]"), "bad.geojson: not a GeoJSON FeatureCollection (type and a features list)");
}

}  // namespace
}  // namespace swarmtrack
