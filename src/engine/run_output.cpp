#include "swarmtrack/engine/run_output.hpp"

#include <algorithm>

namespace swarmtrack {

nlohmann::json summaryToJson(const RunSummary& s) {
  return {{"scenario", s.scenario},
          {"seed", s.seed},
          {"completion_step", s.completionStep},
          {"completed", s.completed},
          {"steps", s.steps},
          {"average_switches", s.averageSwitches},
          {"reassociations", s.reassociations},
          {"collisions_uav_uav", s.collisionsUavUav},
          {"collisions_uav_obstacle", s.collisionsUavObstacle},
          {"collisions_uav_jammer", s.collisionsUavJammer},
          {"mean_interference_w", s.meanInterference},
          {"mean_interference_dbm", s.meanInterferenceDbm},
          {"mean_jamming_w", s.meanJamming},
          {"mean_jamming_dbm", s.meanJammingDbm},
          {"mean_sinr_db", s.meanSinrDb},
          {"mean_outage", s.meanOutage},
          {"final_k_rep", s.finalKRep},
          {"final_k_jam", s.finalKJam}};
}

RunSummary summaryFromJson(const nlohmann::json& j) {
  RunSummary s;
  s.scenario = j.at("scenario").get<std::string>();
  s.seed = j.at("seed").get<std::uint64_t>();
  s.completionStep = j.at("completion_step").get<int>();
  s.completed = j.at("completed").get<bool>();
  s.steps = j.at("steps").get<int>();
  s.averageSwitches = j.at("average_switches").get<double>();
  s.reassociations = j.at("reassociations").get<int>();
  s.collisionsUavUav = j.at("collisions_uav_uav").get<int>();
  s.collisionsUavObstacle = j.at("collisions_uav_obstacle").get<int>();
  s.collisionsUavJammer = j.at("collisions_uav_jammer").get<int>();
  s.safetyChanges = j.value("safety_changes", 0);
  s.meanInterference = j.at("mean_interference_w").get<double>();
  s.meanInterferenceDbm = j.at("mean_interference_dbm").get<double>();
  s.meanJamming = j.at("mean_jamming_w").get<double>();
  s.meanJammingDbm = j.at("mean_jamming_dbm").get<double>();
  s.meanSinrDb = j.at("mean_sinr_db").get<double>();
  s.meanOutage = j.at("mean_outage").get<double>();
  s.finalKRep = j.at("final_k_rep").get<double>();
  s.finalKJam = j.at("final_k_jam").get<double>();
  return s;
}

namespace {

// A run whose I^U came from the interference tree: steps.csv adds its near and far field.
bool usedTree(const RunResult& result) {
  return std::any_of(result.steps.begin(), result.steps.end(), [](const StepRecord& r) { return r.channel.tree; });
}

// steps.csv's columns: the safety layer's and the tree's only where they were used.
std::vector<std::string> stepsColumns(bool safetyLayer, bool tree) {
  std::vector<std::string> columns{"step",
                                   "time_s",
                                   "mean_interference_w",
                                   "mean_interference_dbm",
                                   "mean_interference_uav_w",
                                   "mean_jamming_w",
                                   "mean_sinr_db",
                                   "mean_sinr_linear",
                                   "outage_fraction",
                                   "silent_fraction",
                                   "mean_power_w",
                                   "mean_energy_j",
                                   "k_rep",
                                   "k_jam",
                                   "mean_target_distance_m",
                                   "within_reach",
                                   "reassociated",
                                   "switches",
                                   "collisions_uav_uav",
                                   "collisions_uav_obstacle",
                                   "collisions_uav_jammer"};
  if (safetyLayer) columns.emplace_back("safety_changes");
  if (tree) columns.insert(columns.end(), {"mean_interference_near_w", "mean_interference_far_w"});
  return columns;
}

// steps.csv: one row per step.
io::CsvTable stepsTable(const RunResult& result) {
  const bool tree = usedTree(result);
  io::CsvTable steps(stepsColumns(result.safetyLayer, tree));
  for (const auto& r : result.steps) {
    std::vector<std::string> cells;
    for (double v : {static_cast<double>(r.step),
                     r.time,
                     r.channel.meanInterference,
                     r.channel.meanInterferenceDbm,
                     r.channel.meanInterferenceUav,
                     r.channel.meanJamming,
                     r.channel.meanSinrDb,
                     r.channel.meanSinrLinear,
                     r.channel.outageFraction,
                     r.channel.silentFraction,
                     r.meanPower,
                     r.meanEnergy,
                     r.kRep,
                     r.kJam,
                     r.meanTargetDistance,
                     r.withinReach,
                     static_cast<double>(r.reassociated),
                     static_cast<double>(r.switches),
                     static_cast<double>(r.collisionsUavUav),
                     static_cast<double>(r.collisionsUavObstacle),
                     static_cast<double>(r.collisionsUavJammer)}) {
      cells.push_back(io::formatCell(v));
    }
    if (result.safetyLayer) cells.push_back(io::formatCell(static_cast<double>(r.safetyChanges)));
    // SINR is a mean over transmitting links: a step where no link transmits has none (empty cells).
    if (r.channel.transmitting == 0) cells[6] = cells[7] = "";
    if (tree) {
      cells.push_back(io::formatCell(r.channel.meanInterferenceNear));
      cells.push_back(io::formatCell(r.channel.meanInterferenceFar));
    }
    steps.rowText(cells);
  }
  return steps;
}

}  // namespace

nlohmann::json runSummaryJson(const RunResult& result) {
  nlohmann::json summary = summaryToJson(result.summary);
  if (result.safetyLayer) summary["safety_changes"] = result.summary.safetyChanges;
  nlohmann::json slotNotes = nlohmann::json::array();
  for (const auto& r : result.slots) {
    if (!r.power.note.empty()) slotNotes.push_back({{"slot", r.slot}, {"channel", r.channel}, {"note", r.power.note}});
  }
  summary["slot_notes"] = slotNotes;
  return summary;
}

void writeRun(const std::filesystem::path& directory, const RunResult& result, const std::string& failure) {
  const io::CsvTable steps = stepsTable(result);
  io::CsvTable slots({"slot", "channel", "kappa", "iterations", "residual", "mass_error", "converged",
                      "mean_interference_uav_w", "mean_jamming_w", "k_rep_next", "k_jam_next"});
  for (const auto& r : result.slots) {
    slots.row({static_cast<double>(r.slot), static_cast<double>(r.channel), r.power.kappa,
               static_cast<double>(r.power.iterations), r.power.residual, r.power.massError,
               r.power.converged ? 1.0 : 0.0, r.meanInterferenceUav, r.meanJamming, r.kRepNext, r.kJamNext});
  }
  io::CsvTable associations({"step", "switches", "initial"});
  for (const auto& e : result.associations) {
    associations.row({static_cast<double>(e.step), static_cast<double>(e.switches), e.initial ? 1.0 : 0.0});
  }
  nlohmann::json summary = runSummaryJson(result);
  if (!failure.empty()) {
    summary["status"] = "failed";
    summary["error"] = failure;
  }

  steps.write(directory / "steps.csv");
  slots.write(directory / "slots.csv");
  associations.write(directory / "associations.csv");
  if (!result.trajectories.empty()) {
    io::CsvTable trajectories({"step", "uav", "x", "y", "z", "target"});
    for (const auto& t : result.trajectories) {
      trajectories.row({static_cast<double>(t.step), static_cast<double>(t.uav), t.position.x(), t.position.y(),
                        t.position.z(), static_cast<double>(t.target)});
    }
    trajectories.write(directory / "trajectories.csv");
    io::CsvTable targets({"step", "target", "x", "y", "z"});
    for (const auto& t : result.targetTrack) {
      targets.row(
          {static_cast<double>(t.step), static_cast<double>(t.uav), t.position.x(), t.position.y(), t.position.z()});
    }
    targets.write(directory / "targets.csv");
  }
  io::writeJson(directory / "timing.json", {{"wall_seconds", result.summary.wallSeconds}});
  // The summary last: its presence marks a finished run (sweeps resume on it).
  io::writeJson(directory / "summary.json", summary);
}

}  // namespace swarmtrack
