#pragma once
// F3 (SPEC §7): CETA + JSSCT-APF without communication, (a) three diverging
// targets, (b) two targets flying at each other; target switches marked.

#include "common.hpp"
#include "report.hpp"
#include "target.hpp"

#include "swarmtrack/engine/engine.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace swarmtrack::experiments::fig3 {

struct Case {
  std::string name;  ///< the scenario file (scenarios/<name>.yaml) and the output folder
  bool crossing;     ///< the targets fly at each other: switches are expected
  config::ScenarioConfig scenario;
  RunResult run;
};

struct Result {
  std::vector<Case> cases;
};

/// Runs both cases (--quick: at most 600 steps).
Result compute(const CommonOptions& options);
/// One check: every target reached, and the crossing switches targets.
Checks judge(const Result& result);
/// report.md: the table and the verdict.
std::string markdown(const Result& result, const Checks& checks);
/// Each case's run (fig3a/, fig3b/), fig3.json and report.md.
void write(const Result& result, const Checks& checks, const std::filesystem::path& out);

Target target();

}  // namespace swarmtrack::experiments::fig3
