#include "prediction_cache.hpp"

namespace swarmtrack::engine_detail {

PredictionCache::PredictionCache(int subslots, bool reuse)
    : reuse_(reuse),
      uavs_(static_cast<std::size_t>(subslots) + 1),
      goals_(static_cast<std::size_t>(subslots)),
      jammers_(static_cast<std::size_t>(subslots)),
      receivers_(static_cast<std::size_t>(subslots)),
      states_(reuse ? static_cast<std::size_t>(subslots) + 1 : 1),
      streams_(reuse ? static_cast<std::size_t>(subslots) + 1 : 1, Rng(0)) {}

void PredictionCache::start(const Points& uavs, const PlannerMemory& memory, const Rng& rng) {
  uavs_[0] = uavs;
  states_[0] = memory;
  streams_[0] = rng;
  stream_ = rng;
  following_ = reuse_;
  followed_ = 0;
}

PlannerMemory& PredictionCache::stateForMove(int y) {
  if (!reuse_) return states_[0];
  states_[index(y) + 1] = states_[index(y)];
  return states_[index(y) + 1];
}

void PredictionCache::recordStream(int y) {
  if (reuse_) streams_[index(y) + 1] = stream_;
}

bool PredictionCache::matches(int y, const Points& goals, const Points& jammers) const {
  return following_ && goals == goals_[index(y)] && jammers == jammers_[index(y)];
}

void PredictionCache::leave(PlannerMemory& memory, Rng& rng) {
  if (!following_) return;
  following_ = false;
  std::swap(memory, states_[index(followed_)]);
  rng = streams_[index(followed_)];
}

}  // namespace swarmtrack::engine_detail
