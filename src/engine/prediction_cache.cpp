#include "prediction_cache.hpp"

#include <algorithm>
#include <utility>

namespace swarmtrack::engine_detail {

int planMove(const Planner& planner, const std::optional<planning::SafetySettings>& safety, const PlanningInput& input,
             PlannerState& state, Rng& rng, Points& next, planning::SafetyScratch& scratch) {
  planner.step(input, state, next, rng);
  if (!safety) return 0;
  static const Obstacles kNoObstacles;
  const Obstacles& boxes = input.obstacles != nullptr ? *input.obstacles : kNoObstacles;
  return planning::applySafety(*input.uavs, next, boxes, *input.jammers, *safety, scratch, state.stepNeighbours())
      .changed;
}

PredictionCache::PredictionCache(const Planner& planner, std::optional<planning::SafetySettings> safety, int subslots,
                                 int stride, bool reuse)
    : planner_(planner),
      safety_(safety),
      stride_(std::max(stride, 1)),
      reuse_(reuse),
      uavs_(static_cast<std::size_t>(subslots) + 1),
      goals_(static_cast<std::size_t>(subslots)),
      jammers_(static_cast<std::size_t>(subslots)),
      receivers_(static_cast<std::size_t>(subslots)),
      safetyChanges_(static_cast<std::size_t>(subslots), 0) {}

void PredictionCache::start(const Points& uavs, const PlannerState& state, const Rng& rng, const PlanningInput& input) {
  uavs_[0] = uavs;
  if (predicted_) {
    predicted_->assign(state);
  } else {
    predicted_ = state.clone();
  }
  stream_ = rng;  // a copy: the prediction must not move the run's stream
  input_ = input;
  if (input.goalVelocities != nullptr) {
    goalVelocities_ = *input.goalVelocities;
    input_.goalVelocities = &goalVelocities_;
  }
  following_ = reuse_;
  followed_ = 0;
}

int PredictionCache::move(int y, PlannerState& state, Rng& rng, Points& next, int stride) {
  PlanningInput input = input_;
  input.uavs = &uavs_[positionIndex(y)];
  input.goals = &goals_[moveIndex(y)];
  input.jammers = &jammers_[moveIndex(y)];
  input.stepLength *= stride;  // x 1 is exact: an unstrided move is unchanged
  input.stepDuration *= stride;
  return planMove(planner_, safety_, input, state, rng, next, safetyScratch_);
}

void PredictionCache::predictMove(int y) {
  safetyChanges_[index(y)] = move(y, *predicted_, stream_, uavs_[positionIndex(y + 1)]);
}

void PredictionCache::predictStridedMove(int y, int stride) {
  safetyChanges_[index(y)] = move(y, *predicted_, stream_, uavs_[positionIndex(y + 1)], stride);
}

// The held positions are the stored copy of positionIndex: nothing to copy.
void PredictionCache::holdMove(int y) { safetyChanges_[index(y)] = 0; }

bool PredictionCache::matches(int y, const Points& goals, const Points& jammers, const Points& goalVelocities) const {
  return following_ && goals == goals_[moveIndex(y)] && jammers == jammers_[moveIndex(y)] &&
         (input_.goalVelocities == nullptr || goalVelocities == goalVelocities_);
}

void PredictionCache::leave(PlannerState& state, Rng& rng) {
  if (!following_) return;
  following_ = false;
  for (int k = 0; k < followed_; ++k) move(k, state, rng, replayed_);
}

void PredictionCache::finishSlot(std::unique_ptr<PlannerState>& state, Rng& rng) {
  if (!following_ || followed_ != static_cast<int>(goals_.size())) return;
  std::swap(state, predicted_);
  rng = stream_;
}

}  // namespace swarmtrack::engine_detail
