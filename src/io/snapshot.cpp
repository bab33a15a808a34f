#include "swarmtrack/io/snapshot.hpp"

#include <cmath>

namespace swarmtrack::io {

nlohmann::json toJson(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

nlohmann::json pointsToJson(const Points& points) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < points.rows(); ++i) rows.push_back({points(i, 0), points(i, 1), points(i, 2)});
  return rows;
}

nlohmann::json worldToJson(const Obstacles& obstacles, const WorldState& state) {
  nlohmann::json boxes = nlohmann::json::array();
  for (const auto& o : obstacles) boxes.push_back({{"min", toJson(o.bounds().min)}, {"max", toJson(o.bounds().max)}});
  return {{"step", state.step},
          {"uavs", pointsToJson(state.uavs)},
          {"targets", pointsToJson(state.targets)},
          {"target_velocities", pointsToJson(state.targetVelocities)},
          {"jammers", pointsToJson(state.jammers)},
          {"obstacles", boxes}};
}

nlohmann::json shapesToJson(const Obstacles& obstacles) {
  nlohmann::json shapes = nlohmann::json::array();
  for (const Obstacle& o : obstacles) {
    switch (o.kind()) {
      case ObstacleKind::kBox:
        shapes.push_back({{"kind", "box"}, {"lower", toJson(o.bounds().min)}, {"upper", toJson(o.bounds().max)}});
        break;
      case ObstacleKind::kPrism: {
        nlohmann::json footprint = nlohmann::json::array();
        for (const Vec2& v : o.footprint()) footprint.push_back({v.x(), v.y()});
        shapes.push_back({{"kind", "prism"}, {"footprint", footprint}, {"base", o.base()}, {"top", o.top()}});
        break;
      }
      case ObstacleKind::kCylinder:
        shapes.push_back({{"kind", "cylinder"},
                          {"centre", {o.centre().x(), o.centre().y()}},
                          {"radius", o.radius()},
                          {"base", o.base()},
                          {"top", o.top()}});
        break;
    }
  }
  return shapes;
}

nlohmann::json metricsToJson(const SwarmMetrics& metrics) {
  return {{"mean_interference_w", metrics.meanInterference},
          {"mean_interference_dbm", metrics.meanInterferenceDbm},
          {"mean_interference_uav_w", metrics.meanInterferenceUav},
          {"mean_jamming_w", metrics.meanJamming},
          {"mean_sinr_db", metrics.meanSinrDb},
          {"mean_sinr_linear", metrics.meanSinrLinear},
          {"silent_fraction", metrics.silentFraction},
          {"outage_fraction", metrics.outageFraction},
          {"transmitting", metrics.transmitting}};
}

nlohmann::json meanGainsToJson(const MeanFieldGains& gains) {
  return {{"mean_gain_uav", gains.meanGainUav}, {"mean_gain_jammer", gains.meanGainJammer},
          {"link_gain", gains.linkGain},        {"kappa", gains.kappa},
          {"population", gains.population},     {"links", gains.links}};
}

nlohmann::json estimateToJson(const MeanGainEstimate& estimate) {
  return {{"mean_gain_uav", estimate.meanGainUav},
          {"mean_gain_jammer", estimate.meanGainJammer},
          {"relative_error_uav", estimate.relativeErrorUav},
          {"relative_error_jammer", estimate.relativeErrorJammer},
          {"probes", estimate.probes}};
}

namespace {
CsvTable pointsTable(const Points& points) {
  CsvTable table({"id", "x", "y", "z"});
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    table.row({static_cast<double>(i), points(i, 0), points(i, 1), points(i, 2)});
  }
  return table;
}
}  // namespace

void writeWorldCsv(const std::filesystem::path& directory, const Obstacles& obstacles, const WorldState& state) {
  pointsTable(state.uavs).write(directory / "uavs.csv");
  pointsTable(state.jammers).write(directory / "jammers.csv");
  CsvTable targets({"id", "x", "y", "z", "vx", "vy", "vz"});
  for (Eigen::Index i = 0; i < state.targets.rows(); ++i) {
    targets.row({static_cast<double>(i), state.targets(i, 0), state.targets(i, 1), state.targets(i, 2),
                 state.targetVelocities(i, 0), state.targetVelocities(i, 1), state.targetVelocities(i, 2)});
  }
  targets.write(directory / "targets.csv");
  CsvTable boxes({"id", "min_x", "min_y", "min_z", "max_x", "max_y", "max_z"});
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const Box& box = obstacles[k].bounds();
    boxes.row({static_cast<double>(k), box.min.x(), box.min.y(), box.min.z(), box.max.x(), box.max.y(), box.max.z()});
  }
  boxes.write(directory / "obstacles.csv");
}

CsvTable linksTable(const LinkState& links) {
  CsvTable table({"transmitter", "receiver", "distance_m", "mean_gain", "gain", "power_w", "signal_w",
                  "interference_uav_w", "jamming_w", "sinr_db"});
  for (std::size_t i = 0; i < links.size(); ++i) {
    // SINR of a silent link is 0: written as the -300 dB floor, never -inf.
    const double sinrDb = toDb(std::fmax(links.sinr[i], 1e-30));
    table.row({static_cast<double>(i), static_cast<double>(links.receiver[i]), links.distance[i], links.meanGain[i],
               links.gain[i], links.power[i], links.signal[i], links.interferenceUav[i], links.jamming[i], sinrDb});
  }
  return table;
}

}  // namespace swarmtrack::io
