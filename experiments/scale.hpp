#pragma once
// Scale: one engine step from 10^2 to 10^6 UAVs at the paper's density
// (scenarios/large-*.yaml), time per phase on 1 and 2 threads, peak RSS, the
// growth exponent, and the interference tree's accuracy against the exact
// sum for three theta and three near_cells settings.

#include "report.hpp"
#include "target.hpp"

#include "swarmtrack/engine/engine.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace swarmtrack::experiments::scale {

struct Options {
  std::string out = "results/scale";
  std::string scenario = std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/large-1e4.yaml";  ///< N is set per size
  std::vector<int> sizes{100, 1000, 10000, 100000, 1000000};
  std::vector<int> threads{1, 2};
  int steps = 100;             ///< steps timed per size: one slot, so prediction and MFG are amortised
  int accuracyLimit = 20000;   ///< every receiver is compared up to this N
  int accuracySamples = 2000;  ///< sampled receivers beyond
  std::vector<int> accuracySizes{10000, 100000};
  int fullRunUavs = 10000;  ///< one run to completion at this N (0: none)
  std::uint64_t seed = 1;
  bool noPlot = false;
  /// --report: also write the "Scale" section into this report (docs/results.md), between the
  /// markers <!-- scale:begin/end --> (replaced when present, else before "## Run time per target");
  /// the plot goes to results/scale/ beside it. `repro all` keeps that section when it rewrites the report.
  std::string report;
};

struct Timing {
  int uavs = 0;
  int threads = 0;
  int steps = 0;
  PhaseSeconds phases;
  /// The steps the slot-start phases (prediction, MFG) serve: the sub-slots of the slots begun.
  int slotSteps = 0;
  /// Every phase per step: the live ones over the steps run, the slot-start ones over slotSteps.
  double stepSeconds = 0.0;
  double peakRssBytes = 0.0;
  std::size_t estimateBytesPerUav = 0;
};

/// The slot-start phases' seconds: the prediction (planner, receivers, geometry) and the power plan.
[[nodiscard]] double slotStartSeconds(const PhaseSeconds& p);

struct Accuracy {
  int uavs = 0;
  double theta = 0.0;
  int nearCells = 0;
  int receivers = 0;                                            ///< links compared
  double relMedian = 0.0, relP99 = 0.0, relMax = 0.0;           ///< |I^U tree - exact| / exact, no fading
  double sinrDbMedian = 0.0, sinrDbP99 = 0.0, sinrDbMax = 0.0;  ///< |SINR error|, dB, no fading
  double outageExact = 0.0, outageTree = 0.0;                   ///< no fading
  double outageExactFaded = 0.0, outageTreeFaded = 0.0;         ///< with Nakagami fading (different draws)
  double treeSeconds = 0.0;                                     ///< one tree evaluation of every link
};

struct Result {
  Options options;
  std::vector<Timing> timings;
  std::vector<Accuracy> accuracy;
  double exponent1 = 0.0, exponent2 = 0.0;  ///< fitted over 10^4..10^6 (1 and 2 threads; 0 when too few sizes)
  bool fullRun = false;
  RunSummary full;
  int fullGroups = 0;
};

Result compute(const Options& options);
Checks judge(const Result& result);
std::string markdown(const Result& result, const Checks& checks);
/// scale.md, scale_timings.csv, scale_accuracy.csv, scale.png (log-log).
void write(const Result& result, const Checks& checks, const std::filesystem::path& out);
/// The "Scale" section of the report: a heading, markdown(), the plot linked under results/scale/.
std::string reportSection(const Result& result, const Checks& checks);
/// Puts reportSection into the report at `report` (created when missing), copies scale.png from `out`.
void writeReportSection(const Result& result, const Checks& checks, const std::filesystem::path& out,
                        const std::filesystem::path& report);

Target target();

}  // namespace swarmtrack::experiments::scale
