#pragma once
// F4 (SPEC §7): 3-D trajectories of seven UAVs in the full paper scenario
// (dynamic collaboration), with their target switches.

#include "common.hpp"
#include "report.hpp"
#include "target.hpp"

#include "swarmtrack/engine/engine.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace swarmtrack::experiments::fig4 {

struct Result {
  std::uint64_t seed = 0;
  config::ScenarioConfig scenario;
  RunResult run;
  std::vector<int> shown;                       ///< the seven UAVs drawn: evenly spaced ids
  std::map<int, std::vector<int>> targetOrder;  ///< per UAV, its targets in the order it tracked them
};

/// One run of scenarios/dynamic.yaml (--quick: at most 400 steps).
Result compute(const CommonOptions& options);
/// One check: targets reached, collision-free, target switches.
Checks judge(const Result& result);
std::string markdown(const Result& result, const Checks& checks);
/// run/, fig4.json and report.md.
void write(const Result& result, const Checks& checks, const std::filesystem::path& out);

Target target();

}  // namespace swarmtrack::experiments::fig4
