#include "swarmtrack/world/collisions.hpp"

#include "swarmtrack/core/check.hpp"
#include "swarmtrack/core/cpu_clones.hpp"

#include <string>

namespace swarmtrack {

namespace {

// Below this many UAVs an all-pairs scan of the coordinate columns is faster
// than building the cell list (bench_planning BM_CountCollisions).
constexpr Index kPairScanLimit = 512;

// Pairs i < j closer than sqrt(r2), from the N x 3 column-major coordinates;
// perUav (may be null) gets +1 for both UAVs of each pair. The inner count
// vectorises; the clones only widen it (integer counts, the same comparisons).
SWARMTRACK_CPU_CLONES int countClosePairs(const double* x, const double* y, const double* z, Index n, double r2,
                                          std::vector<int>* perUav) {
  int total = 0;
  for (Index i = 0; i + 1 < n; ++i) {
    const double xi = x[i];
    const double yi = y[i];
    const double zi = z[i];
    int row = 0;
    for (Index j = i + 1; j < n; ++j) {
      const double dx = x[j] - xi;
      const double dy = y[j] - yi;
      const double dz = z[j] - zi;
      row += dx * dx + dy * dy + dz * dz < r2 ? 1 : 0;  // "closer than": strictly
    }
    total += row;
    if (row > 0 && perUav != nullptr) {
      for (Index j = i + 1; j < n; ++j) {
        const double dx = x[j] - xi;
        const double dy = y[j] - yi;
        const double dz = z[j] - zi;
        if (dx * dx + dy * dy + dz * dz < r2) {
          ++(*perUav)[static_cast<std::size_t>(i)];
          ++(*perUav)[static_cast<std::size_t>(j)];
        }
      }
    }
  }
  return total;
}

// Above this many jammers the UAV-jammer test uses a cell list (same counts).
constexpr Index kJammerScanLimit = 64;

}  // namespace

CollisionCounts countCollisions(const Points& uavs, const Obstacles& obstacles, const Points& jammers, double rCollide,
                                CellList& scratch, std::vector<int>* perUav) {
  SWARMTRACK_CHECK(rCollide > 0.0, "countCollisions: r_collide must be positive");
  const Index n = static_cast<Index>(uavs.rows());
  if (perUav != nullptr) perUav->resize(static_cast<std::size_t>(n), 0);
  CollisionCounts counts;
  const double r2 = rCollide * rCollide;

  if (n < kPairScanLimit) {
    for (Index i = 0; i < n; ++i) {  // as CellList::build checks on the other path
      SWARMTRACK_CHECK(uavs.row(i).allFinite(),
                       "countCollisions: UAV " + std::to_string(i) + " is not at a finite position");
    }
    counts.uavUav = countClosePairs(uavs.col(0).data(), uavs.col(1).data(), uavs.col(2).data(), n, r2, perUav);
  } else {
    // Cells of 2 r: a query of radius r spans at most two cells per axis, 8 in
    // all rather than 27 (the counts do not depend on the cells).
    scratch.build(uavs, 2.0 * rCollide);
    scratch.forEachPair(rCollide, [&](Index i, Index j, double d2) {
      if (d2 >= r2) return;  // "closer than": strictly
      ++counts.uavUav;
      if (perUav != nullptr) {
        ++(*perUav)[static_cast<std::size_t>(i)];
        ++(*perUav)[static_cast<std::size_t>(j)];
      }
    });
  }

  // Many jammers (large swarms): a cell list of their own instead of every UAV-jammer pair.
  const bool jammerCells = jammers.rows() > kJammerScanLimit;
  CellList jammerList;
  if (jammerCells) jammerList.build(jammers, 2.0 * rCollide);
  const auto check = [&](Index i, const Vec3& p) {
    int hits = 0;
    obstacles.forEachNear(p, 0.0, [&](const Obstacle& o) {
      if (o.contains(p)) {
        ++counts.uavObstacle;
        ++hits;
      }
    });
    if (jammerCells) {
      jammerList.forEachNear(p, rCollide, [&](Index, double, double, double, double d2) {
        if (d2 < r2) ++hits, ++counts.uavJammer;
      });
    } else {
      for (Index m = 0; m < static_cast<Index>(jammers.rows()); ++m) {
        if ((jammers.row(m).transpose() - p).squaredNorm() < r2) {
          ++counts.uavJammer;
          ++hits;
        }
      }
    }
    if (perUav != nullptr) (*perUav)[static_cast<std::size_t>(i)] += hits;
  };
  if (n < kPairScanLimit) {
    for (Index i = 0; i < n; ++i) check(i, uavs.row(i).transpose());
  } else {
    scratch.forEachPoint(check);  // nearby UAVs one after another: few cache misses in the jammer cells
  }
  return counts;
}

}  // namespace swarmtrack
