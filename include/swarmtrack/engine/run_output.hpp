#pragma once
// Writing a run's results: JSON for summaries, CSV for series, all atomically.

#include "swarmtrack/engine/engine.hpp"
#include "swarmtrack/io/output.hpp"

#include <filesystem>

namespace swarmtrack {

nlohmann::json summaryToJson(const RunSummary& summary);
/// The summary back from JSON (sweeps resume from finished runs).
RunSummary summaryFromJson(const nlohmann::json& json);

/// summary.json's content: the summary, safety_changes (with the safety
/// layer) and the slots' notes.
nlohmann::json runSummaryJson(const RunResult& result);

/// Writes summary.json, steps.csv, slots.csv, associations.csv and, when
/// recorded, trajectories.csv and targets.csv to `directory`. Everything in
/// these files is a function of (scenario, seed): wall time goes to
/// timing.json only, so two runs with the same seed are byte-identical.
/// A run the watchdog stopped passes its error as `failure`: summary.json
/// then has "status": "failed" and "error" (a finished run has neither).
void writeRun(const std::filesystem::path& directory, const RunResult& result, const std::string& failure = "");

}  // namespace swarmtrack
