#pragma once
// `swarmtrack repro all`: every reproduction target of SPEC §7, then the
// generated report docs/results.md (never hand-edited). Each target runs as
// its own process of this binary, so the targets stay independent.

#include "common.hpp"
#include "report.hpp"
#include "target.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace swarmtrack::experiments::all {

struct Options {
  CommonOptions common;  ///< passed on to the engine-based targets; --out holds every target's folder
  std::string report = SWARMTRACK_SOURCE_DIR "/docs/results.md";
  bool withStudy = false;  ///< --with-study: also `repro study` (its section last; ~1000+ runs per approach)
};

/// One target's part of the report.
struct Section {
  std::string target;                          ///< repro subcommand
  std::string fragmentFile;                    ///< the Markdown fragment it writes in its folder
  std::string fragment;                        ///< its text (empty when the file is missing)
  bool found = false;                          ///< the fragment file exists
  std::vector<std::filesystem::path> figures;  ///< the PNGs in its folder
  double seconds = 0.0;                        ///< wall time
};

struct Result {
  Options options;
  std::vector<Section> sections;  ///< SPEC §7 order
  double seconds = 0.0;           ///< total wall time
  std::string commit;             ///< short hash of the source tree (empty when unknown)
  bool localChanges = false;      ///< tracked files differ from the commit (the report itself aside)
  std::string cores;              ///< nproc
};

/// Runs every target into OPTIONS.OUT/<target> (cleared first; log in
/// <target>.log). Throws std::runtime_error naming the log when one fails.
Result compute(const Options& options);
/// One check per target: it wrote its report fragment.
Checks judge(const Result& result);
/// results.md: the header, every fragment (headings one level down, figure links into results/<target>/), run times.
std::string markdown(const Result& result);
/// The report at `report`, and each target's figures under <its folder>/results/<target>/.
void write(const Result& result, const std::filesystem::path& report);

Target target();

}  // namespace swarmtrack::experiments::all
