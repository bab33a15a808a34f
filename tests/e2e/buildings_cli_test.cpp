// Buildings through the CLI: invalid GeoJSON geometry exits 2 naming the
// file and the feature; `scenario` writes the town's shapes.json for the viewer.
#include "cli_runner.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>
#include <string>

using swarmtrack::testing::readText;
using swarmtrack::testing::runCli;
using swarmtrack::testing::scratchDirectory;
using swarmtrack::testing::writeText;

namespace {

const std::string kGood =
    R"({"type": "Feature", "properties": {"height": 20}, "geometry": {"type": "Polygon", "coordinates": )"
    R"([[[8.0, 47.0], [8.0002, 47.0], [8.0002, 47.0002], [8.0, 47.0002], [8.0, 47.0]]]}})";

std::string featureWith(const std::string& ring) {
  return R"({"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [[)" + ring + "]]}}";
}

TEST(CliBuildings, InvalidGeometryExitsTwoWithItsFeatureNumber) {
  const auto dir = scratchDirectory("buildings-invalid");
  const std::map<std::string, std::string> cases{
      {"self-intersection: edges 0 and 2 meet",
       featureWith("[8.0, 47.0], [8.001, 47.001], [8.001, 47.0], [8.0, 47.001], [8.0, 47.0]")},
      {"fewer than 3 corners", featureWith("[8.0, 47.0], [8.001, 47.001], [8.0, 47.0]")},
      {"corner 1 is not a [lon, lat] pair of numbers",
       featureWith("[8.0, 47.0], [\"NaN\", 47.001], [8.001, 47.0], [8.0, 47.0]")},
      // A bare NaN is not JSON at all: the parser refuses the file.
      {"not JSON", featureWith("[8.0, 47.0], [NaN, 47.001], [8.001, 47.0], [8.0, 47.0]")},
  };
  int k = 0;
  for (const auto& [reason, bad] : cases) {
    const std::string name = "bad" + std::to_string(k++) + ".geojson";
    writeText(dir / name, R"({"type": "FeatureCollection", "features": [)" + kGood + ", " + kGood + ", " + bad + "]}");
    writeText(dir / "town.yaml", "world:\n  buildings: {geojson: " + name + ", origin: [8.0, 47.0]}\n");
    const auto result =
        runCli("scenario '" + (dir / "town.yaml").string() + "' --out '" + (dir / "out").string() + "'", dir);
    EXPECT_EQ(result.exitCode, 2) << reason << ": " << result.err;
    const std::string file = (dir / name).string();
    const std::string expected = reason == "not JSON" ? file + ": not JSON" : file + ": feature 2: " + reason;
    EXPECT_NE(result.err.find(expected), std::string::npos) << result.err;
  }
}

TEST(CliBuildings, ScenarioWritesTheTownsShapesForTheViewer) {
  const auto dir = scratchDirectory("buildings-shapes");
  const auto result = runCli("scenario '" + std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/town.yaml' --out '" +
                                 (dir / "out").string() + "'",
                             dir);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto shapes = nlohmann::json::parse(readText(dir / "out" / "shapes.json"));
  ASSERT_TRUE(shapes.is_array());
  std::map<std::string, int> kinds;
  for (const auto& s : shapes) ++kinds[s.at("kind").get<std::string>()];
  EXPECT_EQ(kinds["cylinder"], 1);
  EXPECT_EQ(kinds["prism"], 36);
  const auto& silo = shapes.at(0);
  EXPECT_EQ(silo.at("radius").get<double>(), 7.0);
  EXPECT_EQ(silo.at("centre").size(), 2u);
  const auto& prism = shapes.at(1);
  EXPECT_GE(prism.at("footprint").size(), 4u);
  EXPECT_EQ(prism.at("top").get<double>(), 45.0);
}

}  // namespace
