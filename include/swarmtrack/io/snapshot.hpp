#pragma once
// JSON and CSV forms of a world state and a channel snapshot.

#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/channel/mean_field.hpp"
#include "swarmtrack/io/output.hpp"
#include "swarmtrack/world/world.hpp"

#include <filesystem>

namespace swarmtrack::io {

nlohmann::json toJson(const Vec3& v);
nlohmann::json pointsToJson(const Points& points);
/// The state, with each obstacle's bounding box as {"min", "max"}.
nlohmann::json worldToJson(const Obstacles& obstacles, const WorldState& state);
/// The obstacles as the viewer draws them, one object each:
/// {"kind":"box","lower":[x,y,z],"upper":[x,y,z]},
/// {"kind":"prism","footprint":[[x,y],...],"base":b,"top":t} (counter-clockwise),
/// {"kind":"cylinder","centre":[x,y],"radius":r,"base":b,"top":t}; metres.
nlohmann::json shapesToJson(const Obstacles& obstacles);
nlohmann::json metricsToJson(const SwarmMetrics& metrics);
nlohmann::json meanGainsToJson(const MeanFieldGains& gains);
nlohmann::json estimateToJson(const MeanGainEstimate& estimate);

/// uavs.csv, targets.csv, jammers.csv, obstacles.csv (each obstacle's
/// bounding box) in `directory`.
void writeWorldCsv(const std::filesystem::path& directory, const Obstacles& obstacles, const WorldState& state);
/// One row per link (transmitter).
CsvTable linksTable(const LinkState& links);

}  // namespace swarmtrack::io
