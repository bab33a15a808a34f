// CellList and NeighbourLists: the neighbour sets equal brute force on random swarms.
#include "swarmtrack/world/cell_list.hpp"
#include "swarmtrack/core/check.hpp"
#include "swarmtrack/core/rng.hpp"
#include "swarmtrack/world/neighbour_lists.hpp"

#include "sanitizers.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <limits>
#include <set>
#include <utility>
#include <vector>

namespace swarmtrack {
namespace {

std::vector<Index> bruteNeighbours(const Points& points, Index i, double radius) {
  std::vector<Index> out;
  for (Index j = 0; j < static_cast<Index>(points.rows()); ++j) {
    if (j != i && (points.row(i) - points.row(j)).squaredNorm() <= radius * radius) out.push_back(j);
  }
  return out;
}

Points uniformSwarm(int n, double side, Rng& rng) {
  Points p(n, 3);
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) p(i, a) = rng.uniform(-side / 2, side / 2);
  }
  return p;
}

Points clusteredSwarm(int n, Rng& rng) {
  Points p(n, 3);
  for (int i = 0; i < n; ++i) {
    const double cx = 40.0 * static_cast<double>(i % 4) - 60.0;  // 4 groups, negative coordinates too
    for (int a = 0; a < 3; ++a) p(i, a) = (a == 0 ? cx : 0.0) + 3.0 * rng.normal();
  }
  // Coincident points and points exactly on cell boundaries.
  p.row(1) = p.row(0);
  p.row(2) << 5.0, -5.0, 0.0;
  p.row(3) << 10.0, -5.0, 0.0;
  return p;
}

void expectMatchesBruteForce(const Points& points, double cellSize, double radius) {
  CellList cells;
  cells.build(points, cellSize);
  std::vector<Index> got;
  for (Index i = 0; i < static_cast<Index>(points.rows()); ++i) {
    cells.neighbours(i, radius, got);
    ASSERT_EQ(got, bruteNeighbours(points, i, radius)) << "point " << i << " cell " << cellSize << " r " << radius;
  }
}

TEST(CellList, NeighboursEqualBruteForceOnUniformSwarms) {
  Rng rng(11);
  for (int n : {1, 2, 50, 400}) {
    const Points points = uniformSwarm(n, 40.0, rng);
    expectMatchesBruteForce(points, 5.0, 5.0);
    expectMatchesBruteForce(points, 5.0, 2.5);
    expectMatchesBruteForce(points, 5.0, 12.0);  // larger than a cell: more cells visited, same answer
    expectMatchesBruteForce(points, 0.5, 0.5);
  }
}

TEST(CellList, NeighboursEqualBruteForceOnClusteredSwarmsWithTiesAndBoundaries) {
  Rng rng(12);
  const Points points = clusteredSwarm(300, rng);
  expectMatchesBruteForce(points, 5.0, 5.0);
  expectMatchesBruteForce(points, 1.0, 1.0);
  // A point exactly at distance r counts (<=), as documented.
  Points pair(2, 3);
  pair << 0.0, 0.0, 0.0, 5.0, 0.0, 0.0;
  expectMatchesBruteForce(pair, 5.0, 5.0);
  CellList cells;
  cells.build(pair, 5.0);
  std::vector<Index> got;
  cells.neighbours(0, 5.0, got);
  EXPECT_EQ(got, std::vector<Index>{1});
}

// Cells map to buckets by their Morton position, wrapped per axis when the
// points span more cells than the buckets have bits: far cells then share
// buckets, and queries anywhere (also outside the points' cells) still find
// exactly the points within the radius.
TEST(CellList, NeighboursEqualBruteForceWhenTheExtentWrapsTheBuckets) {
  Rng rng(15);
  Points points = clusteredSwarm(300, rng);
  for (int i = 0; i < 300; i += 3) {
    for (int a = 0; a < 3; ++a) points(i, a) = rng.uniform(-1e5, 1e5);
  }
  points.row(6) = points.row(3) + Points::RowXpr::PlainObject(0.3, 0.0, 0.0);  // a close pair far out
  expectMatchesBruteForce(points, 1.0, 1.0);
  expectMatchesBruteForce(points, 1.0, 0.5);
  CellList cells;
  cells.build(points, 1.0);
  for (const Vec3& q : {Vec3(-2e5, 3e5, 0.0), Vec3(points.row(3).transpose()), Vec3(1e4, -1e4, 7.0)}) {
    std::vector<Index> got;
    cells.forEachNear(q, 2.0, [&](Index j, double, double, double, double) { got.push_back(j); });
    std::sort(got.begin(), got.end());
    std::vector<Index> expected;
    for (Index j = 0; j < 300; ++j) {
      if ((points.row(j).transpose() - q).squaredNorm() <= 4.0) expected.push_back(j);
    }
    EXPECT_EQ(got, expected);
  }
}

TEST(CellList, PairsAreEachReportedOnce) {
  Rng rng(13);
  const Points points = uniformSwarm(300, 30.0, rng);
  CellList cells;
  cells.build(points, 3.0);
  std::set<std::pair<Index, Index>> got;
  int calls = 0;
  cells.forEachPair(3.0, [&](Index i, Index j, double d2) {
    ++calls;
    EXPECT_LT(i, j);
    EXPECT_NEAR(d2, (points.row(i) - points.row(j)).squaredNorm(), 1e-9);
    got.insert({i, j});
  });
  std::set<std::pair<Index, Index>> expected;
  for (Index i = 0; i < 300; ++i) {
    for (Index j : bruteNeighbours(points, i, 3.0)) {
      if (i < j) expected.insert({i, j});
    }
  }
  EXPECT_EQ(calls, static_cast<int>(expected.size()));
  EXPECT_EQ(got, expected);
}

TEST(CellList, RebuildReusesStorageAndStaysCorrect) {
  Rng rng(14);
  CellList cells;
  const Points big = uniformSwarm(500, 50.0, rng);
  cells.build(big, 5.0);
  const Points small = uniformSwarm(40, 10.0, rng);
  cells.build(small, 2.0);
  EXPECT_EQ(cells.size(), 40);
  std::vector<Index> got;
  for (Index i = 0; i < 40; ++i) {
    cells.neighbours(i, 2.0, got);
    EXPECT_EQ(got, bruteNeighbours(small, i, 2.0));
  }
}

TEST(CellList, RejectsBadInput) {
  CellList cells;
  Points p(1, 3);
  p << 0.0, std::numeric_limits<double>::quiet_NaN(), 0.0;
  EXPECT_THROW(cells.build(p, 1.0), InternalError);
  p << 0.0, 0.0, 0.0;
  EXPECT_THROW(cells.build(p, 0.0), InternalError);
  EXPECT_THROW(cells.build(p, -1.0), InternalError);
  const Points empty(0, 3);
  cells.build(empty, 1.0);
  int calls = 0;
  cells.forEachNear(Vec3::Zero(), 1.0, [&](Index, double, double, double, double) { ++calls; });
  EXPECT_EQ(calls, 0);
}

// The scan and the cell list give the same lists, entry for entry and bit for
// bit (index order, the same deltas), and both equal brute force.
void expectListsMatch(const Points& points, double radius) {
  NeighbourLists scan;
  NeighbourLists cells;
  scan.buildWith(points, radius, false);
  cells.buildWith(points, radius, true);
  for (Index i = 0; i < static_cast<Index>(points.rows()); ++i) {
    std::vector<Index> fromScan;
    std::vector<std::pair<Index, std::array<double, 4>>> scanEntries;
    std::vector<std::pair<Index, std::array<double, 4>>> cellEntries;
    scan.forEachNeighbour(i, [&](Index j, double dx, double dy, double dz, double d2) {
      fromScan.push_back(j);
      scanEntries.push_back({j, {dx, dy, dz, d2}});
    });
    cells.forEachNeighbour(i, [&](Index j, double dx, double dy, double dz, double d2) {
      cellEntries.push_back({j, {dx, dy, dz, d2}});
    });
    ASSERT_EQ(fromScan, bruteNeighbours(points, i, radius)) << "point " << i << " r " << radius;
    ASSERT_EQ(scanEntries, cellEntries) << "point " << i << " r " << radius;
    for (const auto& [j, e] : scanEntries) {
      EXPECT_EQ(e[0], points(i, 0) - points(j, 0));
      EXPECT_EQ(e[3], e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    }
  }
}

TEST(NeighbourLists, ScanAndCellListGiveTheSameOrderedLists) {
  Rng rng(12);
  for (int n : {1, 2, 50, 300}) {
    const Points points = uniformSwarm(n, 40.0, rng);
    expectListsMatch(points, 5.0);
    expectListsMatch(points, 2.5);
  }
  expectListsMatch(clusteredSwarm(200, rng), 5.0);  // coincident points, cell boundaries
}

TEST(NeighbourLists, BlockedCellListIsTheSameOnOneAndTwoThreads) {
  // From kBlockLimit points the cell list's queries run in blocks (OpenMP):
  // the same lists as the scan, on 1 and on 2 threads.
  SKIP_UNDER_SANITIZERS("5000 points against brute force: 0.5 s in Release, 54 s under ASan");
  Rng rng(13);
  const Points points = uniformSwarm(static_cast<int>(NeighbourLists::kBlockLimit) + 904, 150.0, rng);
  const int before = omp_get_max_threads();
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    expectListsMatch(points, 5.0);
  }
  omp_set_num_threads(before);
}

// Every entry of every list as bits (a -0 where brute force gives +0 differs).
using EntryBits = std::array<std::uint64_t, 6>;
std::vector<EntryBits> listBits(const NeighbourLists& lists) {
  std::vector<EntryBits> out;
  for (Index i = 0; i < lists.size(); ++i) {
    lists.forEachNeighbour(i, [&](Index j, double dx, double dy, double dz, double d2) {
      out.push_back({static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j), std::bit_cast<std::uint64_t>(dx),
                     std::bit_cast<std::uint64_t>(dy), std::bit_cast<std::uint64_t>(dz),
                     std::bit_cast<std::uint64_t>(d2)});
    });
  }
  return out;
}

// Brute force with the documented entries: dx = p_i - p_j, d2 its squared norm, d2 <= r^2, ascending j.
std::vector<EntryBits> bruteListBits(const Points& p, double radius) {
  std::vector<EntryBits> out;
  const double r2 = radius * radius;
  for (Index i = 0; i < static_cast<Index>(p.rows()); ++i) {
    for (Index j = 0; j < static_cast<Index>(p.rows()); ++j) {
      const double dx = p(i, 0) - p(j, 0), dy = p(i, 1) - p(j, 1), dz = p(i, 2) - p(j, 2);
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (j == i || d2 > r2) continue;
      out.push_back({static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j), std::bit_cast<std::uint64_t>(dx),
                     std::bit_cast<std::uint64_t>(dy), std::bit_cast<std::uint64_t>(dz),
                     std::bit_cast<std::uint64_t>(d2)});
    }
  }
  return out;
}

// The cell list's lists (each pair found once, both entries scattered, then
// sorted) equal brute force bit for bit above kBlockLimit, on 1 and 2
// threads: uniform points, dense clusters (lists longer than the insertion
// sort's), a lattice (equal coordinates: +0 deltas both ways, points on cell
// faces), several radii.
TEST(NeighbourLists, CellListsEqualBruteForceBitForBitOnOneAndTwoThreads) {
  SKIP_UNDER_SANITIZERS("6000 points against brute force at 7 (set, radius) cases");
  Rng rng(17);
  const int n = static_cast<int>(NeighbourLists::kBlockLimit) + 1904;
  Points lattice(n, 3);
  for (int i = 0; i < n; ++i) lattice.row(i) << 0.5 * (i % 20), 0.5 * ((i / 20) % 20), 1.0 * (i / 400);
  const int before = omp_get_max_threads();
  // Radii 5 m in the clusters and the lattice would make thousands of neighbours per point.
  const std::vector<std::pair<Points, std::vector<double>>> cases{
      {uniformSwarm(n, 150.0, rng), {0.5, 1.51, 5.0}}, {clusteredSwarm(n, rng), {0.5, 1.51}}, {lattice, {0.5, 1.51}}};
  for (const auto& [points, radii] : cases) {
    for (double radius : radii) {
      const std::vector<EntryBits> expected = bruteListBits(points, radius);
      for (int threads : {1, 2}) {
        omp_set_num_threads(threads);
        NeighbourLists lists;
        lists.build(points, radius);
        ASSERT_EQ(listBits(lists), expected) << "r " << radius << " threads " << threads;
      }
    }
  }
  omp_set_num_threads(before);
}

// The safety layer cuts its lists from the planner's: the same entries, bit
// for bit, as building them at the smaller radius (scan and cell list; the
// cut on 1 and 2 threads from NeighbourLists::kBlockLimit points).
TEST(NeighbourLists, ListsCutToASmallerRadiusAreTheBuiltOnes) {
  Rng rng(16);
  const auto entries = [](const NeighbourLists& lists) {
    std::vector<std::pair<Index, std::array<double, 4>>> out;
    for (Index i = 0; i < lists.size(); ++i) {
      lists.forEachNeighbour(i, [&](Index j, double dx, double dy, double dz, double d2) {
        out.push_back({i * 100000 + j, {dx, dy, dz, d2}});
      });
    }
    return out;
  };
  const int before = omp_get_max_threads();
  for (const Points& points :
       {uniformSwarm(300, 30.0, rng), clusteredSwarm(400, rng), uniformSwarm(5000, 100.0, rng)}) {
    for (bool useCells : {false, true}) {
      NeighbourLists wide;
      NeighbourLists built;
      wide.buildWith(points, 5.0, useCells);
      built.buildWith(points, 1.51, useCells);
      for (int threads : {1, 2}) {
        omp_set_num_threads(threads);
        NeighbourLists cut;
        cut.keepWithin(wide, 1.51);
        EXPECT_EQ(cut.radius(), 1.51);
        EXPECT_EQ(cut.size(), built.size());
        const auto got = entries(cut);
        EXPECT_FALSE(got.empty());
        EXPECT_EQ(got, entries(built)) << points.rows() << " points, threads " << threads;
        EXPECT_LT(got.size(), entries(wide).size());
      }
    }
  }
  omp_set_num_threads(before);
  NeighbourLists wide;
  NeighbourLists cut;
  wide.build(uniformSwarm(10, 5.0, rng), 1.0);
  EXPECT_THROW(cut.keepWithin(wide, 2.0), InternalError);  // cannot widen
}

TEST(NeighbourLists, RejectsABadRadiusAndNonFinitePoints) {
  NeighbourLists lists;
  Points points(2, 3);
  points << 0.0, 0.0, 0.0, 1.0, 0.0, 0.0;
  EXPECT_THROW(lists.build(points, 0.0), InternalError);
  points(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(lists.buildWith(points, 1.0, false), InternalError);
  EXPECT_THROW(lists.buildWith(points, 1.0, true), InternalError);
}

}  // namespace
}  // namespace swarmtrack
