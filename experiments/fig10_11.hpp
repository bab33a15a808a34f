#pragma once
// F10-11, T4, H (SPEC §7): the four approaches compared over many seeds, for
// a shared channel and per-sub-swarm channels, plus a sweep of the jammer
// offset. Writes Table IV, the headline reductions and Figs. 10-11.

#include "common.hpp"
#include "report.hpp"
#include "target.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace swarmtrack::experiments::fig10_11 {

/// One sweep: its scenarios, the runs and their aggregate (in scenario order).
struct Sweep {
  std::string name;  ///< the folder under --out (the channel plan, or jammer_offset)
  std::vector<config::ScenarioConfig> scenarios;
  std::vector<std::uint64_t> seeds;
  SweepResult runs;
  std::vector<SweepAggregate> aggregates;
};

struct Result {
  std::uint64_t firstSeed = 1;
  int seeds = 0;             ///< per approach and channel plan
  int offsetSeeds = 0;       ///< per approach and jammer offset
  std::vector<Sweep> plans;  ///< shared, per_subswarm; approaches in kApproaches order
  Sweep offsets;             ///< shared channel, offset-major: kJammerOffsets x kApproaches
};

/// The claims of the paper on one channel plan's Table IV.
struct PlanClaims {
  std::string plan;
  Checks checks;  ///< steps, switches, interference in the paper's order; SINR of dynamic and coop06 above threshold
};

/// The three sweeps; their runs go under `options.out` (they make the sweeps resumable).
Result compute(const CommonOptions& options);
std::vector<PlanClaims> judge(const Result& result);
std::string markdown(const Result& result, const std::vector<PlanClaims>& claims);
/// Each sweep's aggregate, fig10_11.json and report.md.
void write(const Result& result, const std::vector<PlanClaims>& claims, const std::filesystem::path& out);

Target target();

}  // namespace swarmtrack::experiments::fig10_11
