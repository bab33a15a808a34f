#include "prediction_cache.hpp"

#include <utility>

namespace swarmtrack::engine_detail {

PredictionCache::PredictionCache(const Planner& planner, int subslots, bool reuse)
    : planner_(planner),
      reuse_(reuse),
      uavs_(static_cast<std::size_t>(subslots) + 1),
      goals_(static_cast<std::size_t>(subslots)),
      jammers_(static_cast<std::size_t>(subslots)),
      receivers_(static_cast<std::size_t>(subslots)) {}

void PredictionCache::start(const Points& uavs, const PlannerState& state, const Rng& rng, const PlanningInput& input) {
  uavs_[0] = uavs;
  if (predicted_) {
    predicted_->assign(state);
  } else {
    predicted_ = state.clone();
  }
  stream_ = rng;  // a copy: the prediction must not move the run's stream
  input_ = input;
  following_ = reuse_;
  followed_ = 0;
}

void PredictionCache::move(int y, PlannerState& state, Rng& rng, Points& next) const {
  PlanningInput input = input_;
  input.uavs = &uavs_[index(y)];
  input.goals = &goals_[index(y)];
  input.jammers = &jammers_[index(y)];
  planner_.step(input, state, next, rng);
}

void PredictionCache::predictMove(int y) { move(y, *predicted_, stream_, uavs_[index(y) + 1]); }

bool PredictionCache::matches(int y, const Points& goals, const Points& jammers) const {
  return following_ && goals == goals_[index(y)] && jammers == jammers_[index(y)];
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
