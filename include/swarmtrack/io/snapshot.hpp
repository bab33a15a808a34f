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
nlohmann::json worldToJson(const std::vector<Box>& obstacles, const WorldState& state);
nlohmann::json metricsToJson(const SwarmMetrics& metrics);
nlohmann::json meanGainsToJson(const MeanFieldGains& gains);
nlohmann::json estimateToJson(const MeanGainEstimate& estimate);

/// uavs.csv, targets.csv, jammers.csv, obstacles.csv in `directory`.
void writeWorldCsv(const std::filesystem::path& directory, const std::vector<Box>& obstacles, const WorldState& state);
/// One row per link (transmitter).
CsvTable linksTable(const LinkState& links);

}  // namespace swarmtrack::io
