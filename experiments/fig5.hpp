#pragma once
// F5 (SPEC §7): average total interference vs time with three clusterers
// (CETA, k-means, FCM) inside the dynamic collaboration approach.

#include "common.hpp"
#include "report.hpp"
#include "target.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace swarmtrack::experiments::fig5 {

struct Result {
  int seeds = 0;
  std::vector<config::ScenarioConfig> scenarios;  ///< dynamic-<clusterer>, CETA first
  std::vector<std::uint64_t> seedList;
  SweepResult sweep;
  std::vector<SweepAggregate> aggregates;  ///< in `scenarios` order
};

/// The sweep over the three clusterers; its runs go to `options.out` (they make it resumable).
Result compute(const CommonOptions& options);
/// One check: CETA has the lowest interference, significantly.
Checks judge(const Result& result);
std::string markdown(const Result& result, const Checks& checks);
/// The sweep's aggregate, fig5.json and report.md.
void write(const Result& result, const Checks& checks, const std::filesystem::path& out);

Target target();

}  // namespace swarmtrack::experiments::fig5
