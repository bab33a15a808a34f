#pragma once
// The slot as the prediction flew it (SPEC §6 step a), kept so that the
// execution can take the predicted moves while its inputs are the predicted
// ones. Under perfect information and without a re-association the
// execution flies exactly this path (same positions, goals, jammers, gains
// and channels; the same planner on a copy of the same stream), so each such
// move is computed once, by the prediction. The planner's state and stream
// after every predicted move are kept, so leaving the path part-way resumes
// from them instead of computing the followed moves again. Internal to the
// engine.

#include "swarmtrack/core/rng.hpp"
#include "swarmtrack/core/types.hpp"
#include "swarmtrack/planning/planner.hpp"

#include <vector>

namespace swarmtrack::engine_detail {

class PredictionCache {
 public:
  /// Sized for `subslots` moves. With `reuse` off the prediction runs on one
  /// scratch state and the execution plans every move itself.
  PredictionCache(int subslots, bool reuse);

  // ---- filled by the prediction, sub-slot y = 0..Y-1 ----
  /// Starts a slot from the execution's positions, planner state and stream.
  void start(const Points& uavs, const PlannerMemory& memory, const Rng& rng);
  [[nodiscard]] Points& positionsBefore(int y) { return uavs_[index(y)]; }
  [[nodiscard]] Points& positionsAfter(int y) { return uavs_[index(y) + 1]; }
  [[nodiscard]] Points& goals(int y) { return goals_[index(y)]; }
  [[nodiscard]] Points& jammers(int y) { return jammers_[index(y)]; }
  [[nodiscard]] std::vector<Index>& receivers(int y) { return receivers_[index(y)]; }
  /// The planner state for move y: a copy of the state after move y - 1.
  [[nodiscard]] PlannerMemory& stateForMove(int y);
  /// The prediction's planner stream (a copy: the run's own stream does not move).
  [[nodiscard]] Rng& stream() { return stream_; }
  /// Keeps the stream as it stands after move y.
  void recordStream(int y);

  // ---- read by the execution ----
  [[nodiscard]] bool following() const { return following_; }
  /// Move y's inputs are the predicted ones (positions match while following).
  [[nodiscard]] bool matches(int y, const Points& goals, const Points& jammers) const;
  [[nodiscard]] const std::vector<Index>& predictedReceivers(int y) const { return receivers_[index(y)]; }
  [[nodiscard]] const Points& predictedPositionsAfter(int y) const { return uavs_[index(y) + 1]; }
  /// The execution took move y from the prediction.
  void take() { ++followed_; }
  [[nodiscard]] int followed() const { return followed_; }
  /// Stops following: `memory` and `rng` become the planner's after the
  /// followed moves (a no-op when not following).
  void leave(PlannerMemory& memory, Rng& rng);

 private:
  [[nodiscard]] static std::size_t index(int y) { return static_cast<std::size_t>(y); }

  bool reuse_;
  bool following_ = false;
  int followed_ = 0;
  std::vector<Points> uavs_;                   // positions before move y, y = 0..Y
  std::vector<Points> goals_;                  // the goals of move y
  std::vector<Points> jammers_;                // the jammers at move y
  std::vector<std::vector<Index>> receivers_;  // nearest receivers before move y
  std::vector<PlannerMemory> states_;          // planner state after move y - 1 (one scratch state without reuse)
  std::vector<Rng> streams_;                   // planner stream after move y - 1
  Rng stream_{0};
};

}  // namespace swarmtrack::engine_detail
