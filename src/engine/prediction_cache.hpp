#pragma once
// The slot as the prediction flew it (SPEC §6 step a), kept so that the
// execution can take the predicted moves while its inputs are the predicted
// ones. Under perfect information and without a re-association the
// execution flies exactly this path (same positions, goals, jammers, gains
// and channels; the same planner on a copy of the same stream), so a slot
// flown on the path computes each move once, in the prediction, and ends
// with the prediction's planner state and stream. The execution's own state
// and stream stay at the slot start meanwhile; leaving the path part-way
// (stale information, a re-association) replays the followed moves into
// them. Keeping the state after every predicted move instead, to resume
// without the replay, was measured at +20 % run time (a state copy per step
// against a replay at the rare departures). Internal to the engine.

#include "swarmtrack/core/rng.hpp"
#include "swarmtrack/core/types.hpp"
#include "swarmtrack/planning/planner.hpp"
#include "swarmtrack/planning/safety.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace swarmtrack::engine_detail {

/// One move: the planner's step, then the safety layer when it is on. The
/// prediction, its replay and the execution all move through it, so a
/// predicted move is bitwise the one the execution would plan. Returns the
/// moves the safety layer changed.
int planMove(const Planner& planner, const std::optional<planning::SafetySettings>& safety, const PlanningInput& input,
             PlannerState& state, Rng& rng, Points& next, planning::SafetyScratch& scratch);

class PredictionCache {
 public:
  /// Sized for `subslots` moves of `planner`, predicted one per `stride`
  /// sub-slots. With `reuse` off, or a stride above 1, the execution plans
  /// every move itself.
  PredictionCache(const Planner& planner, std::optional<planning::SafetySettings> safety, int subslots, int stride,
                  bool reuse);

  // ---- filled by the prediction, sub-slot y = 0..Y-1 ----
  /// Starts a slot from the execution's positions, planner state and stream;
  /// `input` holds the slot's obstacles, step length, gains and goal
  /// velocities (copied: targets keep their velocity within a prediction).
  void start(const Points& uavs, const PlannerState& state, const Rng& rng, const PlanningInput& input);
  /// Sub-slot y's positions; a strided prediction's held positions are one stored copy.
  [[nodiscard]] Points& positionsBefore(int y) { return uavs_[positionIndex(y)]; }
  /// A strided prediction's goals, jammers and receivers exist at y = 0, stride, 2 stride, ...
  [[nodiscard]] Points& goals(int y) { return goals_[moveIndex(y)]; }
  [[nodiscard]] Points& jammers(int y) { return jammers_[moveIndex(y)]; }
  [[nodiscard]] std::vector<Index>& receivers(int y) { return receivers_[moveIndex(y)]; }
  /// Predicts move y from the stored positions, goals and jammers of sub-slot y.
  void predictMove(int y);
  /// A strided prediction's move y: `stride` steps in one (step length and
  /// duration times stride), positions then held for the next stride - 1.
  void predictStridedMove(int y, int stride);
  /// Sub-slot y of a strided prediction between moves: positions held.
  void holdMove(int y);

  // ---- read by the execution ----
  [[nodiscard]] bool following() const { return following_; }
  /// Move y's inputs are the predicted ones (positions match while following).
  [[nodiscard]] bool matches(int y, const Points& goals, const Points& jammers, const Points& goalVelocities) const;
  [[nodiscard]] const std::vector<Index>& predictedReceivers(int y) const { return receivers_[moveIndex(y)]; }
  [[nodiscard]] const Points& predictedPositionsAfter(int y) const { return uavs_[positionIndex(y + 1)]; }
  /// Moves of move y that the safety layer changed.
  [[nodiscard]] int predictedSafetyChanges(int y) const { return safetyChanges_[index(y)]; }
  /// The execution took move y from the prediction.
  void take() { ++followed_; }
  /// Stops following: the followed moves are replayed into `state` and
  /// `rng` (which stood at the slot start). A no-op when not following.
  void leave(PlannerState& state, Rng& rng);
  /// At the slot end: a slot flown wholly on the path takes the prediction's
  /// planner state and stream. (A slot cut short by completion or max_steps
  /// ends the run, so its planner state is never used again.)
  void finishSlot(std::unique_ptr<PlannerState>& state, Rng& rng);

 private:
  [[nodiscard]] static std::size_t index(int y) { return static_cast<std::size_t>(y); }
  // Strided, positions change only after moves 0, stride, 2 stride, ...: the
  // positions before sub-slot y are those after move stride * floor((y - 1) / stride).
  [[nodiscard]] std::size_t positionIndex(int y) const {
    return stride_ == 1 || y == 0 ? index(y) : index(1 + (y - 1) / stride_);
  }
  [[nodiscard]] std::size_t moveIndex(int y) const { return index(y / stride_); }
  /// Sub-slot y's move; `stride` > 1: one move of stride steps (length and duration times stride).
  int move(int y, PlannerState& state, Rng& rng, Points& next, int stride = 1);

  const Planner& planner_;
  std::optional<planning::SafetySettings> safety_;
  int stride_;
  bool reuse_;
  bool following_ = false;
  int followed_ = 0;
  std::vector<Points> uavs_;                   // positions before move y, y = 0..Y (positionIndex)
  std::vector<Points> goals_;                  // the goals of move y (moveIndex)
  std::vector<Points> jammers_;                // the jammers at move y (moveIndex)
  std::vector<std::vector<Index>> receivers_;  // nearest receivers before move y (moveIndex)
  std::vector<int> safetyChanges_;             // moves the safety layer changed in move y
  Points goalVelocities_;                      // the slot's goal velocities
  PlanningInput input_;                        // the slot's obstacles, L, d_max, gains, goal velocities
  std::unique_ptr<PlannerState> predicted_;    // the prediction's planner state
  Rng stream_{0};                              // the prediction's copy of the planner stream
  Points replayed_;                            // scratch: a replayed move's output
  planning::SafetyScratch safetyScratch_;
};

}  // namespace swarmtrack::engine_detail
