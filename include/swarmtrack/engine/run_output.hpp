#pragma once
// Writing a run's results: JSON for summaries, CSV for series, all atomically.

#include "swarmtrack/engine/engine.hpp"
#include "swarmtrack/io/output.hpp"

#include <filesystem>
#include <optional>
#include <string>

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

/// The same files written as the run goes (RunOptions::records = this): each
/// CSV row is appended to an unnamed temporary file in `directory` as its
/// record is made, and publish() links the files in at the end, then writes
/// timing.json and summary.json (last) from the result, as writeRun does. So
/// a run's memory does not grow with its steps, and the files are
/// byte-identical to writeRun's. Nothing is made before the first record;
/// destroyed unpublished (an error, a kill), it leaves no file.
/// `safetyLayer`: planning.safety is project (steps.csv's safety_changes).
class StreamedRun final : public RecordSink {
 public:
  StreamedRun(const std::filesystem::path& directory, bool safetyLayer);
  ~StreamedRun() override;
  StreamedRun(const StreamedRun&) = delete;
  StreamedRun& operator=(const StreamedRun&) = delete;
  void step(const StepRecord& record) override;
  void slot(const SlotRecord& record) override;
  void association(const AssociationEvent& event) override;
  void trajectory(const TrajectorySample& sample) override;
  void target(const TrajectorySample& sample) override;
  /// Links the streamed files in; writes timing.json and summary.json
  /// (with "status": "failed" and `failure` when not empty).
  void publish(const RunResult& result, const std::string& failure = "");

 private:
  bool safetyLayer_;
  bool tree_ = false;
  bool hasTrajectories_ = false;
  std::optional<io::CsvTable> steps_;  ///< made at the first step (its columns depend on the tree)
  io::CsvTable slots_;
  io::CsvTable associations_;
  io::CsvTable trajectories_;
  io::CsvTable targets_;
  std::filesystem::path directory_;
  io::StreamedFile stepsFile_;
  io::StreamedFile slotsFile_;
  io::StreamedFile associationsFile_;
  io::StreamedFile trajectoriesFile_;
  io::StreamedFile targetsFile_;
};

}  // namespace swarmtrack
