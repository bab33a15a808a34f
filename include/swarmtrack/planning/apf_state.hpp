#pragma once
// What the APF variants (traditional, sct, jssct) remember between steps:
// the last direction of every UAV (jitter rule, eq. 16), its recent
// positions (balance-point detection) and the escape in progress (eq. 15).
// Only the APF planner writes it; tests and experiments read it.

#include "swarmtrack/core/types.hpp"
#include "swarmtrack/planning/planner.hpp"
#include "swarmtrack/world/cell_list.hpp"
#include "swarmtrack/world/neighbour_lists.hpp"

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

namespace swarmtrack::planning {

class ApfPlanner;

class ApfState final : public PlannerState {
 public:
  /// No history, no escape, for `uavCount` UAVs; balance detection over the last `window` positions.
  ApfState(int uavCount, int window);

  [[nodiscard]] std::unique_ptr<PlannerState> clone() const override;
  /// Copies every field but the neighbour scratch (rebuilt at every step).
  void assign(const PlannerState& other) override;
  [[nodiscard]] const NeighbourLists* stepNeighbours() const override {
    return neighboursFresh_ ? &neighbours_ : nullptr;
  }

  [[nodiscard]] Index uavCount() const { return static_cast<Index>(previousDirection_.rows()); }
  /// N x 3 unit direction of each UAV's last move (0: none yet, or holding).
  [[nodiscard]] const Points& previousDirection() const { return previousDirection_; }
  /// Per UAV: balance points detected so far.
  [[nodiscard]] const std::vector<int>& balanceEvents() const { return balanceEvents_; }
  /// Per UAV: steps left in the current escape (0: none).
  [[nodiscard]] const std::vector<int>& escapeRemaining() const { return escapeRemaining_; }
  /// N x 3 direction e of each UAV's current tangent escape.
  [[nodiscard]] const Points& escapeDirection() const { return escapeDirection_; }

 private:
  friend class ApfPlanner;

  /// Appends x to UAV i's ring of the last W positions (overwriting the oldest once full).
  void pushRecent(std::size_t i, const Vec3& x) {
    auto& ring = recent_[i];
    if (static_cast<int>(ring.size()) < window_) {
      ring.push_back(x);
      return;
    }
    int& head = recentHead_[i];
    ring[static_cast<std::size_t>(head)] = x;
    head = (head + 1) % window_;
  }
  void clearRecent(std::size_t i) {
    recent_[i].clear();
    recentHead_[i] = 0;
  }
  [[nodiscard]] bool recentFull(std::size_t i) const { return static_cast<int>(recent_[i].size()) == window_; }
  /// UAV i's oldest position in its ring (the ring is full).
  [[nodiscard]] const Vec3& oldestRecent(std::size_t i) const {
    return recent_[i][static_cast<std::size_t>(recentHead_[i])];
  }

  /// Up to this many jammers every one is visited; beyond, the cell list built
  /// by the step (M = N / 20 in the large scenarios: an all-jammer loop per UAV
  /// is O(N^2)).
  static constexpr Index kJammerCellsAbove = 64;
  /// Calls f(m) for every jammer m that may lie within `radius` of x, in index
  /// order: all of them up to kJammerCellsAbove, else the cell list's
  /// candidates (a superset, the caller keeps its exact test), sorted, so the
  /// caller's sums run in the order of the full scan and give the same bits.
  template <class F>
  void forEachJammerNear(const Points& jammers, const Vec3& x, double radius, F&& f) const {
    if (jammers.rows() <= kJammerCellsAbove) {
      for (Index m = 0; m < static_cast<Index>(jammers.rows()); ++m) f(m);
      return;
    }
    std::vector<Index>& hits = jammerHits_[static_cast<std::size_t>(omp_get_thread_num())];
    hits.clear();
    jammerCells_.forEachNear(x, radius * (1.0 + 1e-9) + 1e-9,
                             [&](Index m, double, double, double, double) { hits.push_back(m); });
    std::sort(hits.begin(), hits.end());
    for (Index m : hits) f(m);
  }
  /// One jammer-query scratch per OpenMP thread.
  void prepareThreads(int threads) { jammerHits_.resize(static_cast<std::size_t>(std::max(threads, 1))); }

  Points previousDirection_;
  std::vector<std::vector<Vec3>> recent_;  ///< per UAV: last W positions while moving, a ring once full
  std::vector<int> recentHead_;            ///< per UAV: index of the ring's oldest entry once full
  std::vector<int> balanceEvents_;
  std::vector<int> escapeRemaining_;
  std::vector<int> escapeTaken_;  ///< per UAV: steps of the current escape so far
  Points escapeDirection_;
  int window_ = 1;                ///< W: capacity of each ring
  NeighbourLists neighbours_;     ///< scratch: UAV neighbours within d0, kept to avoid re-allocation
  bool neighboursFresh_ = false;  ///< neighbours_ are of the last step's positions
  CellList jammerCells_;          ///< scratch: jammers by cell above kJammerCellsAbove (rebuilt every step)
  mutable std::vector<std::vector<Index>> jammerHits_;  ///< scratch per thread: one query's jammers, sorted
};

}  // namespace swarmtrack::planning
