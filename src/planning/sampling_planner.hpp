#pragma once
// Sampling-based planners for static scenes (rrt, rrt_connect): each UAV's
// path is searched once, at the first step it needs one, from where it is to
// its goal at that moment; afterwards the UAV flies the path at arc length L
// per step (so never more than L). A variant supplies only the search.
// Internal to the library.

#include "swarmtrack/planning/planner.hpp"
#include "swarmtrack/planning/sampling_state.hpp"

#include <cstdint>
#include <string_view>
#include <vector>

namespace swarmtrack::planning {

struct SamplingProblem {
  Vec3 start = Vec3::Zero();
  Vec3 goal = Vec3::Zero();
  const Obstacles* obstacles = nullptr;
  const Points* jammers = nullptr;
  const config::RrtConfig* rrt = nullptr;
  std::uint64_t seed = 0;  ///< the only source of randomness of the search
};

struct SamplingResult {
  PlanStatus status = PlanStatus::kFailed;
  std::vector<Vec3> path;  ///< waypoints from the start; empty on failure
};

using SamplingSearch = SamplingResult (*)(const SamplingProblem&);

/// True when p keeps `margin` from every obstacle and `jammerRadius` from every jammer.
bool pointIsFree(const Vec3& p, const Obstacles& obstacles, const Points& jammers, double margin, double jammerRadius);

class SamplingPlanner final : public Planner {
 public:
  SamplingPlanner(std::string_view name, const config::PlanningConfig& config, SamplingSearch search);

  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] std::unique_ptr<PlannerState> initialState(int uavCount) const override;
  void step(const PlanningInput& input, PlannerState& state, Points& next, Rng& rng) const override;

 private:
  std::string_view name_;
  config::RrtConfig rrt_;
  SamplingSearch search_;
};

}  // namespace swarmtrack::planning
