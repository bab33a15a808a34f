#pragma once
// Replay frames of one run for the browser viewer (`run --frames`,
// `swarmtrack view`). The binary layout is in docs/viewer.md: per kept step,
// positions quantised to 16 bits in the run's bounding box and one byte each
// for SINR (dB), transmit power and energy.

#include "swarmtrack/engine/engine.hpp"
#include "swarmtrack/engine/scenario.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace swarmtrack {

/// Keeps every `every`-th step (and step 0 and the last step) of a run, fed
/// through `RunOptions::onStep`, then writes `frames.bin` and `frames.json`.
class FrameRecorder {
 public:
  explicit FrameRecorder(int every);
  /// Copies the step's state when it is kept (the last one seen is kept aside).
  void record(const StepView& view);
  /// Frames kept so far (the pending last step included).
  [[nodiscard]] std::size_t frameCount() const;
  /// The binary frames file (docs/viewer.md, "frames.bin").
  [[nodiscard]] std::string encode() const;
  /// What the viewer needs besides the frames: sizes, channel constants, obstacles.
  [[nodiscard]] nlohmann::json metadata(const Scenario& scenario, const RunSummary& summary) const;
  /// Writes `frames.bin` and `frames.json` into `directory`.
  void write(const std::filesystem::path& directory, const Scenario& scenario, const RunSummary& summary) const;

  struct Frame {
    int step = 0;
    double kRep = 0.0;
    double medianInterference = 0.0;            ///< median I^U over links with a receiver, W
    std::vector<float> uavs, targets, jammers;  ///< xyz interleaved, m
    std::vector<std::int32_t> receiver;         ///< -1: none
    std::vector<std::int32_t> target;
    std::vector<float> sinrDb;  ///< NaN: silent or no receiver
    std::vector<float> power;   ///< W
    std::vector<float> energy;  ///< J
  };

 private:
  [[nodiscard]] std::vector<const Frame*> frames() const;
  int every_;
  std::vector<Frame> kept_;
  Frame last_;                        ///< the latest step's frame (kept or not)
  std::vector<double> interference_;  ///< scratch of record()
  bool lastPending_ = false;
};

}  // namespace swarmtrack
