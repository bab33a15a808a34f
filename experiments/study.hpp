#pragma once
// `repro study`: where each of the paper's claims holds. One
// factor at a time around the paper's point (density, channel plan, jammer
// power, jammer offset, target motion, jammer motion, information, N,
// representative gain), then a two-factor grid over the two factors that
// changed the most verdicts. Every cell runs the four approaches over the
// same seeds through the sweep machinery (runSweep), so a rerun resumes.

#include "common.hpp"
#include "report.hpp"
#include "target.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace swarmtrack::experiments::study {

/// One level of one factor: a name and what it changes in a scenario.
struct Level {
  std::string name;  ///< e.g. "x2", "k_channels_2"
  std::function<void(config::ScenarioConfig&)> apply;
};

/// A factor of the design; `paper` is the index of the paper's level.
struct Factor {
  std::string name;
  std::vector<Level> levels;
  std::size_t paper = 0;
};

/// The design's factors, in report order.
std::vector<Factor> factors();

/// One cell: the paper's point with one level per factor changed.
struct Cell {
  std::string name;                                      ///< folder-safe, e.g. "jammer_power=x10"
  std::vector<std::pair<std::size_t, std::size_t>> set;  ///< (factor, level) changed from the paper's point
};

/// Per-approach statistics of one metric in one cell.
struct Metric {
  std::vector<double> mean, sd;  ///< per approach (dynamic, coop06, fpc, uniform)
  int n = 0;                     ///< seeds
};

struct CellResult {
  Cell cell;
  Metric steps, switches, interference, sinrDb;
};

/// A claim's verdict in a cell: the effect and its 95 % interval.
enum class Verdict { kHolds, kFails, kNotSignificant };
struct ClaimCell {
  Verdict verdict = Verdict::kNotSignificant;
  double effect = 0.0, low = 0.0, high = 0.0;  ///< the effect (unit per claim, see claimNames) and its interval
};

/// The claims, in order: steps ordering, switches ordering, interference
/// ordering, SINR >= 3 dB (dynamic and coop06), H's reductions.
std::vector<std::string> claimNames();
std::vector<std::string> claimEffects();  ///< what each claim's effect measures

struct Options {
  CommonOptions common;  ///< --runs: seeds per cell (default 30); --quick: 400-step runs
  std::string cells;     ///< comma-separated one-factor cells to run ("" = all), e.g. "density=x2"
  bool noGrid = false;   ///< --no-grid: skip the two-factor grid
};

struct Result {
  Options options;
  int seeds = 0;
  std::vector<CellResult> ofat;          ///< the paper's point first, then one factor at a time
  std::vector<std::string> gridFactors;  ///< the two factors chosen for the grid (empty: none)
  std::string gridRule;                  ///< how they were chosen, with the scores
  std::vector<CellResult> grid;          ///< row-major over gridFactors' levels
  std::size_t gridColumns = 0;
  double seconds = 0.0;
  std::string commit;
};

/// Claim x cell verdicts (claims in claimNames order).
std::vector<std::vector<ClaimCell>> judgeCells(const std::vector<CellResult>& cells);
/// One claim in one cell, from the cell's statistics.
ClaimCell judgeClaim(std::size_t claim, const CellResult& cell);

Result compute(const Options& options);
std::string markdown(const Result& result);
/// report.md, study.json and each sweep's aggregate under `out`.
void write(const Result& result, const std::filesystem::path& out);

Target target();

}  // namespace swarmtrack::experiments::study
