#include "swarmtrack/engine/run_output.hpp"

#include <algorithm>
#include <optional>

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

// One row of steps.csv.
std::vector<std::string> stepCells(const StepRecord& r, bool safetyLayer, bool tree) {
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
  if (safetyLayer) cells.push_back(io::formatCell(static_cast<double>(r.safetyChanges)));
  // SINR is a mean over transmitting links: a step where no link transmits has none (empty cells).
  if (r.channel.transmitting == 0) cells[6] = cells[7] = "";
  if (tree) {
    cells.push_back(io::formatCell(r.channel.meanInterferenceNear));
    cells.push_back(io::formatCell(r.channel.meanInterferenceFar));
  }
  return cells;
}

// steps.csv: one row per step.
io::CsvTable stepsTable(const RunResult& result) {
  const bool tree = usedTree(result);
  io::CsvTable steps(stepsColumns(result.safetyLayer, tree));
  for (const auto& r : result.steps) steps.rowText(stepCells(r, result.safetyLayer, tree));
  return steps;
}

const std::vector<std::string> kSlotColumns{"slot",           "channel",    "kappa",     "iterations",
                                            "residual",       "mass_error", "converged", "mean_interference_uav_w",
                                            "mean_jamming_w", "k_rep_next", "k_jam_next"};
const std::vector<std::string> kAssociationColumns{"step", "switches", "initial"};
const std::vector<std::string> kTrajectoryColumns{"step", "uav", "x", "y", "z", "target"};
const std::vector<std::string> kTargetColumns{"step", "target", "x", "y", "z"};

std::vector<double> slotRow(const SlotRecord& r) {
  return {static_cast<double>(r.slot),
          static_cast<double>(r.channel),
          r.power.kappa,
          static_cast<double>(r.power.iterations),
          r.power.residual,
          r.power.massError,
          r.power.converged ? 1.0 : 0.0,
          r.meanInterferenceUav,
          r.meanJamming,
          r.kRepNext,
          r.kJamNext};
}

std::vector<double> associationRow(const AssociationEvent& e) {
  return {static_cast<double>(e.step), static_cast<double>(e.switches), e.initial ? 1.0 : 0.0};
}

std::vector<double> trajectoryRow(const TrajectorySample& t) {
  return {static_cast<double>(t.step),  static_cast<double>(t.uav), t.position.x(), t.position.y(), t.position.z(),
          static_cast<double>(t.target)};
}

std::vector<double> targetRow(const TrajectorySample& t) {
  return {static_cast<double>(t.step), static_cast<double>(t.uav), t.position.x(), t.position.y(), t.position.z()};
}

}  // namespace

nlohmann::json runSummaryJson(const RunResult& result) {
  nlohmann::json summary = summaryToJson(result.summary);
  if (result.safetyLayer) summary["safety_changes"] = result.summary.safetyChanges;
  nlohmann::json slotNotes = nlohmann::json::array();
  for (const auto& e : result.notes.entries) {
    slotNotes.push_back({{"slot", e.slot}, {"channel", e.channel}, {"note", result.notes.texts[e.text]}});
  }
  summary["slot_notes"] = slotNotes;
  return summary;
}

namespace {

// summary.json's content, with the failure when the watchdog stopped the run.
nlohmann::json summaryWithStatus(const RunResult& result, const std::string& failure) {
  nlohmann::json summary = runSummaryJson(result);
  if (!failure.empty()) {
    summary["status"] = "failed";
    summary["error"] = failure;
  }
  return summary;
}

}  // namespace

void writeRun(const std::filesystem::path& directory, const RunResult& result, const std::string& failure) {
  const io::CsvTable steps = stepsTable(result);
  io::CsvTable slots(kSlotColumns);
  for (const auto& r : result.slots) slots.row(slotRow(r));
  io::CsvTable associations(kAssociationColumns);
  for (const auto& e : result.associations) associations.row(associationRow(e));
  const nlohmann::json summary = summaryWithStatus(result, failure);

  steps.write(directory / "steps.csv");
  slots.write(directory / "slots.csv");
  associations.write(directory / "associations.csv");
  if (!result.trajectories.empty()) {
    io::CsvTable trajectories(kTrajectoryColumns);
    for (const auto& t : result.trajectories) trajectories.row(trajectoryRow(t));
    trajectories.write(directory / "trajectories.csv");
    io::CsvTable targets(kTargetColumns);
    for (const auto& t : result.targetTrack) targets.row(targetRow(t));
    targets.write(directory / "targets.csv");
  }
  io::writeJson(directory / "timing.json", {{"wall_seconds", result.summary.wallSeconds}});
  // The summary last: its presence marks a finished run (sweeps resume on it).
  io::writeJson(directory / "summary.json", summary);
}

StreamedRun::StreamedRun(const std::filesystem::path& directory, bool safetyLayer)
    : safetyLayer_(safetyLayer),
      slots_(kSlotColumns),
      associations_(kAssociationColumns),
      trajectories_(kTrajectoryColumns),
      targets_(kTargetColumns),
      directory_(directory),
      stepsFile_(directory / "steps.csv"),
      slotsFile_(directory / "slots.csv"),
      associationsFile_(directory / "associations.csv"),
      trajectoriesFile_(directory / "trajectories.csv"),
      targetsFile_(directory / "targets.csv") {}

StreamedRun::~StreamedRun() = default;

void StreamedRun::step(const StepRecord& record) {
  if (!steps_) {  // the tree's columns: the run uses the tree at every step or at none (its N is fixed)
    tree_ = record.channel.tree;
    steps_.emplace(stepsColumns(safetyLayer_, tree_));
  }
  steps_->rowText(stepCells(record, safetyLayer_, tree_));
  stepsFile_.append(steps_->take());
}

void StreamedRun::slot(const SlotRecord& record) { slotsFile_.append(slots_.row(slotRow(record)).take()); }

void StreamedRun::association(const AssociationEvent& event) {
  associationsFile_.append(associations_.row(associationRow(event)).take());
}

void StreamedRun::trajectory(const TrajectorySample& sample) {
  hasTrajectories_ = true;
  trajectoriesFile_.append(trajectories_.row(trajectoryRow(sample)).take());
}

void StreamedRun::target(const TrajectorySample& sample) {
  targetsFile_.append(targets_.row(targetRow(sample)).take());
}

void StreamedRun::publish(const RunResult& result, const std::string& failure) {
  if (!steps_) steps_.emplace(stepsColumns(safetyLayer_, false));  // no step: the header alone
  stepsFile_.append(steps_->take());
  slotsFile_.append(slots_.take());
  associationsFile_.append(associations_.take());
  const nlohmann::json summary = summaryWithStatus(result, failure);
  stepsFile_.publish();
  slotsFile_.publish();
  associationsFile_.publish();
  if (hasTrajectories_) {
    trajectoriesFile_.append(trajectories_.take());
    targetsFile_.append(targets_.take());
    trajectoriesFile_.publish();
    targetsFile_.publish();
  }
  io::writeJson(directory_ / "timing.json", {{"wall_seconds", result.summary.wallSeconds}});
  // The summary last: its presence marks a finished run (sweeps resume on it).
  io::writeJson(directory_ / "summary.json", summary);
}

}  // namespace swarmtrack
