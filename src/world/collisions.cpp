#include "swarmtrack/world/collisions.hpp"

#include "swarmtrack/core/check.hpp"
#include "swarmtrack/core/cpu_clones.hpp"

#include <string>

namespace swarmtrack {

namespace {

// Below this many UAVs an all-pairs scan of the coordinate columns is faster
// than building the cell list (bench_planning BM_CountCollisions).
constexpr Index kPairScanLimit = 512;
// Cell side per r_collide of the collision cell list.
constexpr double kCellsPerRadius = 8.0;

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

// Above this many jammers the UAV-jammer test queries the UAVs' cell list
// around each jammer (same counts).
constexpr Index kJammerScanLimit = 64;

// From this many UAVs the cell list's counts run on the OpenMP threads when
// no per-UAV counts are asked for (integer sums: any order, the same totals).
constexpr Index kParallelLimit = 4096;

// UAV pairs closer than rCollide, each once: every slot counts the pairs it
// owns (CellList::forEachOwnedPair).
int countPairsInCells(const CellList& cells, double rCollide, std::vector<int>* perUav) {
  const double r2 = rCollide * rCollide;
  const auto slots = static_cast<std::ptrdiff_t>(cells.size());
  int pairs = 0;
  if (perUav == nullptr) {
#pragma omp parallel for schedule(static) reduction(+ : pairs) if (slots >= kParallelLimit)
    for (std::ptrdiff_t k = 0; k < slots; ++k) {
      cells.forEachOwnedPair(static_cast<std::size_t>(k), rCollide, [&](Index, double, double, double, double d2) {
        pairs += d2 < r2 ? 1 : 0;  // "closer than": strictly
      });
    }
    return pairs;
  }
  for (std::ptrdiff_t k = 0; k < slots; ++k) {
    const Index i = cells.pointAt(static_cast<std::size_t>(k));
    cells.forEachOwnedPair(static_cast<std::size_t>(k), rCollide, [&](Index j, double, double, double, double d2) {
      if (d2 >= r2) return;
      ++pairs;
      ++(*perUav)[static_cast<std::size_t>(i)];
      ++(*perUav)[static_cast<std::size_t>(j)];
    });
  }
  return pairs;
}

// UAV-jammer pairs closer than rCollide from a query of the UAVs' cells
// around each jammer: N / 20 queries in the large scenarios instead of N.
// d2 is that of the UAV's query (jammer - UAV is exactly -(UAV - jammer)).
int countJammersInCells(const CellList& uavCells, const Points& jammers, double rCollide, std::vector<int>* perUav) {
  const double r2 = rCollide * rCollide;
  const auto m = static_cast<std::ptrdiff_t>(jammers.rows());
  for (std::ptrdiff_t k = 0; k < m; ++k) {
    SWARMTRACK_CHECK(jammers.row(k).allFinite(), "countCollisions: jammer " + std::to_string(k) + " is not finite");
  }
  int hits = 0;
#pragma omp parallel for schedule(static) reduction(+ : hits) if (perUav == nullptr && uavCells.size() >= kParallelLimit)
  for (std::ptrdiff_t k = 0; k < m; ++k) {
    const Vec3 p = jammers.row(k).transpose();
    uavCells.forEachNear(p, rCollide, [&](Index i, double, double, double, double d2) {
      if (d2 >= r2) return;
      ++hits;
      if (perUav != nullptr) ++(*perUav)[static_cast<std::size_t>(i)];
    });
  }
  return hits;
}

// The per-UAV tests: in an obstacle (closed), and closer than rCollide to one
// of the few jammers (`scanJammers`).
void countPerUav(Index i, const Vec3& p, const Obstacles& obstacles, const Points& jammers, bool scanJammers, double r2,
                 CollisionCounts& counts, std::vector<int>* perUav) {
  int hits = 0;
  obstacles.forEachNear(p, 0.0, [&](const Obstacle& o) {
    if (o.contains(p)) {
      ++counts.uavObstacle;
      ++hits;
    }
  });
  for (Index m = 0; scanJammers && m < static_cast<Index>(jammers.rows()); ++m) {
    if ((jammers.row(m).transpose() - p).squaredNorm() < r2) {
      ++counts.uavJammer;
      ++hits;
    }
  }
  if (perUav != nullptr) (*perUav)[static_cast<std::size_t>(i)] += hits;
}

// The cell-list path: pairs and many jammers from the cells, then the
// per-UAV tests only if there is something to test.
CollisionCounts countWithCells(const Points& uavs, const Obstacles& obstacles, const Points& jammers, double rCollide,
                               CellList& cells, std::vector<int>* perUav) {
  CollisionCounts counts;
  // Cells of 8 r: a query of radius r mostly stays in one cell (of 2 r it
  // spanned 8: twice the time at 10^5 UAVs); the counts do not depend on the cells.
  cells.build(uavs, kCellsPerRadius * rCollide);
  counts.uavUav = countPairsInCells(cells, rCollide, perUav);
  const bool scanJammers = jammers.rows() <= kJammerScanLimit;
  if (!scanJammers) counts.uavJammer = countJammersInCells(cells, jammers, rCollide, perUav);
  if (obstacles.empty() && (!scanJammers || jammers.rows() == 0)) return counts;
  const double r2 = rCollide * rCollide;
  const auto slots = static_cast<std::ptrdiff_t>(cells.size());
  int inObstacle = 0;
  int nearJammer = 0;
  // Storage order: nearby UAVs one after another, few cache misses in the obstacle grid.
#pragma omp parallel for schedule(static) reduction(+ : inObstacle, nearJammer) if (perUav == nullptr && slots >= kParallelLimit)
  for (std::ptrdiff_t k = 0; k < slots; ++k) {
    CollisionCounts one;
    const auto slot = static_cast<std::size_t>(k);
    countPerUav(cells.pointAt(slot), cells.positionAt(slot), obstacles, jammers, scanJammers, r2, one, perUav);
    inObstacle += one.uavObstacle;
    nearJammer += one.uavJammer;
  }
  counts.uavObstacle += inObstacle;
  counts.uavJammer += nearJammer;
  return counts;
}

}  // namespace

CollisionCounts countCollisions(const Points& uavs, const Obstacles& obstacles, const Points& jammers, double rCollide,
                                CellList& scratch, std::vector<int>* perUav) {
  SWARMTRACK_CHECK(rCollide > 0.0, "countCollisions: r_collide must be positive");
  const Index n = static_cast<Index>(uavs.rows());
  if (perUav != nullptr) perUav->resize(static_cast<std::size_t>(n), 0);
  if (n >= kPairScanLimit) return countWithCells(uavs, obstacles, jammers, rCollide, scratch, perUav);

  for (Index i = 0; i < n; ++i) {  // as CellList::build checks on the other path
    SWARMTRACK_CHECK(uavs.row(i).allFinite(),
                     "countCollisions: UAV " + std::to_string(i) + " is not at a finite position");
  }
  const double r2 = rCollide * rCollide;
  CollisionCounts counts;
  counts.uavUav = countClosePairs(uavs.col(0).data(), uavs.col(1).data(), uavs.col(2).data(), n, r2, perUav);
  const bool scanJammers = jammers.rows() <= kJammerScanLimit;
  if (!scanJammers) {
    scratch.build(uavs, kCellsPerRadius * rCollide);
    counts.uavJammer = countJammersInCells(scratch, jammers, rCollide, perUav);
  }
  for (Index i = 0; i < n; ++i) {
    countPerUav(i, uavs.row(i).transpose(), obstacles, jammers, scanJammers, r2, counts, perUav);
  }
  return counts;
}

}  // namespace swarmtrack
