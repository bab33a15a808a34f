#pragma once
// Small drivers shared by the planning tests.
#include "swarmtrack/planning/apf_state.hpp"
#include "swarmtrack/planning/planner.hpp"
#include "swarmtrack/planning/sampling_state.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

namespace swarmtrack::testing {

struct Flight {
  std::vector<Points> frames;           ///< positions at step 0..steps
  std::unique_ptr<PlannerState> state;  ///< the planner's state after the last step
  bool reached = false;                 ///< every UAV within reachRadius at the end
  int steps = 0;
};

struct SceneSpec {
  Points start;
  Points goals;
  std::vector<Box> obstacles;
  Points jammers = Points(0, 3);
  double stepLength = 0.5;
  double holdRadius = 0.5;
  PlannerGains gains;
};

/// Flies until every UAV is within holdRadius of its goal or maxSteps.
inline Flight fly(const Planner& planner, const SceneSpec& scene, int maxSteps, std::uint64_t seed = 7) {
  Flight flight;
  flight.state = planner.initialState(static_cast<int>(scene.start.rows()));
  Points current = scene.start;
  flight.frames.push_back(current);
  PlanningInput input;
  input.uavs = &current;
  input.goals = &scene.goals;
  input.jammers = &scene.jammers;
  const Obstacles sceneObstacles(scene.obstacles);
  input.obstacles = &sceneObstacles;
  input.gains = scene.gains;
  input.stepLength = scene.stepLength;
  input.holdRadius = scene.holdRadius;
  Rng rng = Rng::stream(seed, 0, "planning");
  Points next;
  const auto allReached = [&] { return ((current - scene.goals).rowwise().norm().array() <= scene.holdRadius).all(); };
  while (flight.steps < maxSteps && !allReached()) {
    planner.step(input, *flight.state, next, rng);
    current = next;
    flight.frames.push_back(current);
    ++flight.steps;
  }
  flight.reached = allReached();
  return flight;
}

/// The state of an APF variant (traditional, sct, jssct); std::bad_cast for another.
inline const planning::ApfState& apfState(const PlannerState& state) {
  return dynamic_cast<const planning::ApfState&>(state);
}
/// The state of a sampling variant (rrt, rrt_connect); std::bad_cast for another.
inline const planning::SamplingState& samplingState(const PlannerState& state) {
  return dynamic_cast<const planning::SamplingState&>(state);
}

/// Largest turning angle (degrees) between successive non-zero moves of UAV i.
inline double maxTurnDegrees(const Flight& flight, Index i) {
  double worst = 0.0;
  Vec3 last = Vec3::Zero();
  for (std::size_t k = 1; k < flight.frames.size(); ++k) {
    const Vec3 move = (flight.frames[k].row(i) - flight.frames[k - 1].row(i)).transpose();
    if (move.norm() == 0.0) continue;
    const Vec3 d = move.normalized();
    if (last.squaredNorm() > 0.0) {
      worst = std::max(worst, std::acos(std::clamp(last.dot(d), -1.0, 1.0)) * 180.0 / std::numbers::pi);
    }
    last = d;
  }
  return worst;
}

inline Points single(const Vec3& p) {
  Points m(1, 3);
  m.row(0) = p.transpose();
  return m;
}

/// Fig. 13b's gap (experiments/fig13.cpp): two 3 x 3 m buildings whose facing
/// corners leave 0.8 m, centred 0.05 m off the diagonal at (3, 3).
inline std::vector<Box> gapObstacles() {
  const double half = 0.8 / (2 * std::sqrt(2.0));
  const double s = 0.05 / std::sqrt(2.0);
  return {Box{Vec3(3 - half - 3 - s, 3 + half + s, -5), Vec3(3 - half - s, 3 + half + 3 + s, 5)},
          Box{Vec3(3 + half - s, 3 - half - 3 + s, -5), Vec3(3 + half + 3 - s, 3 - half + s, 5)}};
}

inline config::PlanningConfig plannerConfig(const char* name) {
  config::PlanningConfig c;
  c.planner = name;
  // Searches stop at the iteration cap or a solution, never at the wall-clock
  // limit, so the determinism tests hold under a loaded machine or ASan.
  c.rrt.time_limit = 120.0;
  return c;
}

}  // namespace swarmtrack::testing
