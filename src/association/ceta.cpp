// CETA (paper §III-A, Algorithm 1; SPEC §3). See docs/model.md §3
// for the quantile rule, the tie rules and the search structures.
#include "swarmtrack/association/ceta.hpp"

#include "points_tree.hpp"

#include "swarmtrack/association/sparse_matching.hpp"

#include "swarmtrack/core/check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

namespace swarmtrack {

namespace {

// Above this N the cell list replaces the all-pairs loops (same results).
constexpr Eigen::Index kBruteForceLimit = 2048;

inline double squaredDistance(const double* x, const double* y, const double* z, Eigen::Index i, Eigen::Index j) {
  const double dx = x[i] - x[j];
  const double dy = y[i] - y[j];
  const double dz = z[i] - z[j];
  return dx * dx + dy * dy + dz * dz;
}

// k = max(1, round(q * count)), clamped to count: the rank (1-based) of d_c.
std::size_t quantileRank(double quantile, std::size_t count) {
  const auto k = static_cast<std::size_t>(std::llround(quantile * static_cast<double>(count)));
  return std::clamp<std::size_t>(k, 1, count);
}

// Smallest double t with sqrt(t) >= dc, so that `d2 < t` is exactly `sqrt(d2) < dc`
// (eq. 2's strict test) without a square root per pair.
double strictThreshold(double dc) {
  if (!(dc > 0.0)) return 0.0;
  double t = dc * dc;
  while (t > 0.0 && std::sqrt(t) >= dc) t = std::nextafter(t, 0.0);
  while (std::sqrt(t) < dc) t = std::nextafter(t, std::numeric_limits<double>::infinity());
  return t;
}

// Points ordered by (rho descending, index ascending): the "denser" order of
// the index tie rule. `prefix[r]` is how many points precede rank r in the
// order that count as denser than it (index: r; strict: those with larger rho).
struct DensityOrder {
  std::vector<Index> pointAt;   // rank -> point
  std::vector<Index> rankOf;    // point -> rank
  std::vector<Index> prefix;    // rank -> number of denser points (all before it in the order)
  std::vector<double> x, y, z;  // coordinates in rank order, for contiguous prefix scans
};

DensityOrder makeOrder(const Points& points, const std::vector<int>& rho, TieRule ties) {
  const auto n = static_cast<std::size_t>(points.rows());
  DensityOrder order;
  order.pointAt.resize(n);
  std::iota(order.pointAt.begin(), order.pointAt.end(), 0);
  std::sort(order.pointAt.begin(), order.pointAt.end(), [&rho](Index a, Index b) {
    return rho[static_cast<std::size_t>(a)] != rho[static_cast<std::size_t>(b)]
               ? rho[static_cast<std::size_t>(a)] > rho[static_cast<std::size_t>(b)]
               : a < b;
  });
  order.rankOf.resize(n);
  order.prefix.resize(n);
  order.x.resize(n);
  order.y.resize(n);
  order.z.resize(n);
  Index blockStart = 0;
  for (std::size_t r = 0; r < n; ++r) {
    const Index i = order.pointAt[r];
    order.rankOf[static_cast<std::size_t>(i)] = static_cast<Index>(r);
    if (r > 0 && rho[static_cast<std::size_t>(i)] != rho[static_cast<std::size_t>(order.pointAt[r - 1])]) {
      blockStart = static_cast<Index>(r);
    }
    order.prefix[r] = ties == TieRule::kIndex ? static_cast<Index>(r) : blockStart;
    order.x[r] = points(i, 0);
    order.y[r] = points(i, 1);
    order.z[r] = points(i, 2);
  }
  return order;
}

// delta of the point at rank r by a scan of the denser prefix; with no denser
// point, its maximum distance to any other point (eq. 3, second case).
double deltaByScan(const DensityOrder& order, std::size_t r) {
  const double* x = order.x.data();
  const double* y = order.y.data();
  const double* z = order.z.data();
  const auto i = static_cast<Eigen::Index>(r);
  const auto denser = static_cast<Eigen::Index>(order.prefix[r]);
  if (denser == 0) {
    double best = 0.0;
    const auto n = static_cast<Eigen::Index>(order.x.size());
    for (Eigen::Index j = 0; j < n; ++j) best = std::max(best, squaredDistance(x, y, z, i, j));
    return std::sqrt(best);
  }
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < denser; ++j) best = std::min(best, squaredDistance(x, y, z, i, j));
  return std::sqrt(best);
}

void bruteForcePeaks(const Points& points, double threshold, TieRule ties, DensityPeaks& out) {
  const Eigen::Index n = points.rows();
  const double* x = points.col(0).data();
  const double* y = points.col(1).data();
  const double* z = points.col(2).data();
  std::vector<int>& rho = out.rho;
  for (Eigen::Index i = 0; i < n; ++i) {
    int count = 0;
    for (Eigen::Index j = i + 1; j < n; ++j) {
      if (squaredDistance(x, y, z, i, j) < threshold) {
        ++count;
        ++rho[static_cast<std::size_t>(j)];
      }
    }
    rho[static_cast<std::size_t>(i)] += count;
  }
  const DensityOrder order = makeOrder(points, rho, ties);
  for (std::size_t r = 0; r < static_cast<std::size_t>(n); ++r) {
    out.delta[static_cast<std::size_t>(order.pointAt[r])] = deltaByScan(order, r);
  }
}

// Uniform grid with cubic cells of side h >= d_c; points sorted by cell.
struct CellGrid {
  double h = 1.0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::array<Eigen::Index, 3> dims{1, 1, 1};
  std::vector<Index> cellStart;  // cell -> first slot in `members`; size cells + 1
  std::vector<Index> members;    // points sorted by cell
  std::vector<std::int64_t> cellOfPoint;

  [[nodiscard]] std::int64_t cellIndex(Eigen::Index ix, Eigen::Index iy, Eigen::Index iz) const {
    return (static_cast<std::int64_t>(ix) * dims[1] + iy) * dims[2] + iz;
  }
};

CellGrid makeGrid(const Points& points, double dc) {
  CellGrid grid;
  const Eigen::Index n = points.rows();
  const Eigen::Vector3d lo = points.colwise().minCoeff().transpose();
  const Eigen::Vector3d hi = points.colwise().maxCoeff().transpose();
  const Eigen::Vector3d extent = hi - lo;
  // Cells no smaller than d_c, and at most ~4N of them (memory stays O(N)).
  const double maxCells = std::max(64.0, 4.0 * static_cast<double>(n));
  double h = std::max(dc, 1e-9 * std::max(1.0, extent.maxCoeff()));
  for (;;) {
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) cells *= std::floor(extent[a] / h) + 1.0;
    if (cells <= maxCells) break;
    h *= std::cbrt(cells / maxCells) * 1.01;
  }
  grid.h = h;
  grid.origin = lo;
  for (int a = 0; a < 3; ++a) grid.dims[static_cast<std::size_t>(a)] = static_cast<Eigen::Index>(extent[a] / h) + 1;
  const std::int64_t cellCount = grid.dims[0] * grid.dims[1] * grid.dims[2];
  grid.cellOfPoint.resize(static_cast<std::size_t>(n));
  grid.cellStart.assign(static_cast<std::size_t>(cellCount) + 1, 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    std::array<Eigen::Index, 3> c{};
    for (int a = 0; a < 3; ++a) {
      c[static_cast<std::size_t>(a)] =
          std::min(static_cast<Eigen::Index>((points(i, a) - lo[a]) / h), grid.dims[static_cast<std::size_t>(a)] - 1);
    }
    const std::int64_t cell = grid.cellIndex(c[0], c[1], c[2]);
    grid.cellOfPoint[static_cast<std::size_t>(i)] = cell;
    ++grid.cellStart[static_cast<std::size_t>(cell) + 1];
  }
  std::partial_sum(grid.cellStart.begin(), grid.cellStart.end(), grid.cellStart.begin());
  grid.members.resize(static_cast<std::size_t>(n));
  std::vector<Index> fill(grid.cellStart.begin(), grid.cellStart.end() - 1);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto cell = static_cast<std::size_t>(grid.cellOfPoint[static_cast<std::size_t>(i)]);
    grid.members[static_cast<std::size_t>(fill[cell]++)] = static_cast<Index>(i);
  }
  return grid;
}

// Calls visit(j) for every point j in the 27 cells around point i's cell.
template <class Visit>
void forNeighbours(const CellGrid& grid, std::int64_t cell, Visit&& visit) {
  const std::int64_t iz = cell % grid.dims[2];
  const std::int64_t iy = (cell / grid.dims[2]) % grid.dims[1];
  const std::int64_t ix = cell / (grid.dims[2] * grid.dims[1]);
  for (std::int64_t ax = std::max<std::int64_t>(ix - 1, 0); ax <= std::min<std::int64_t>(ix + 1, grid.dims[0] - 1);
       ++ax) {
    for (std::int64_t ay = std::max<std::int64_t>(iy - 1, 0); ay <= std::min<std::int64_t>(iy + 1, grid.dims[1] - 1);
         ++ay) {
      const std::int64_t zlo = std::max<std::int64_t>(iz - 1, 0);
      const std::int64_t zhi = std::min<std::int64_t>(iz + 1, grid.dims[2] - 1);
      // Cells (ax, ay, zlo..zhi) are consecutive, so their members are one run.
      const auto begin =
          static_cast<std::size_t>(grid.cellStart[static_cast<std::size_t>(grid.cellIndex(ax, ay, zlo))]);
      const auto end =
          static_cast<std::size_t>(grid.cellStart[static_cast<std::size_t>(grid.cellIndex(ax, ay, zhi)) + 1]);
      for (std::size_t s = begin; s < end; ++s) visit(grid.members[s]);
    }
  }
}

// Calls visit(j) for every point j in the cells at Chebyshev distance exactly
// s from cell (ix, iy, iz) (s = 0: the cell itself).
template <class Visit>
void forShell(const CellGrid& grid, const std::array<std::int64_t, 3>& c, std::int64_t s, Visit&& visit) {
  const auto clampedRun = [&](std::int64_t ax, std::int64_t ay, std::int64_t zlo, std::int64_t zhi) {
    zlo = std::max<std::int64_t>(zlo, 0);
    zhi = std::min<std::int64_t>(zhi, grid.dims[2] - 1);
    if (zlo > zhi) return;
    const auto begin = static_cast<std::size_t>(grid.cellStart[static_cast<std::size_t>(grid.cellIndex(ax, ay, zlo))]);
    const auto end =
        static_cast<std::size_t>(grid.cellStart[static_cast<std::size_t>(grid.cellIndex(ax, ay, zhi)) + 1]);
    for (std::size_t k = begin; k < end; ++k) visit(grid.members[k]);
  };
  for (std::int64_t ax = std::max<std::int64_t>(c[0] - s, 0); ax <= std::min<std::int64_t>(c[0] + s, grid.dims[0] - 1);
       ++ax) {
    for (std::int64_t ay = std::max<std::int64_t>(c[1] - s, 0);
         ay <= std::min<std::int64_t>(c[1] + s, grid.dims[1] - 1); ++ay) {
      if (std::abs(ax - c[0]) == s || std::abs(ay - c[1]) == s) {
        clampedRun(ax, ay, c[2] - s, c[2] + s);  // a whole face row of the shell
      } else if (s > 0) {
        clampedRun(ax, ay, c[2] - s, c[2] - s);  // its two z caps
        clampedRun(ax, ay, c[2] + s, c[2] + s);
      }
    }
  }
}

// delta of point i when no denser point lies in its 27 cells (a local maximum
// at the cell scale): shells of cells around its cell, growing until the best
// squared distance is below (s h)^2, the least distance of any point beyond
// shell s. The same distances as deltaByScan's scan of the denser prefix, and a
// minimum does not depend on the order: the same value, in O(local) instead
// of O(N) per maximum (one per cluster: O(N M) in all before).
double deltaByShells(const CellGrid& grid, const DensityOrder& order, const double* x, const double* y, const double* z,
                     Eigen::Index i, Index denser) {
  const std::int64_t cell = grid.cellOfPoint[static_cast<std::size_t>(i)];
  const std::array<std::int64_t, 3> c{cell / (grid.dims[2] * grid.dims[1]), (cell / grid.dims[2]) % grid.dims[1],
                                      cell % grid.dims[2]};
  std::int64_t maxShell = 0;
  for (std::size_t a = 0; a < 3; ++a) maxShell = std::max({maxShell, c[a], grid.dims[a] - 1 - c[a]});
  double best = std::numeric_limits<double>::infinity();
  for (std::int64_t s = 0; s <= maxShell; ++s) {
    forShell(grid, c, s, [&](Index j) {
      if (order.rankOf[static_cast<std::size_t>(j)] < denser) best = std::min(best, squaredDistance(x, y, z, i, j));
    });
    const double bound = static_cast<double>(s) * grid.h;
    if (best < bound * bound * (1.0 - 1e-9)) break;
  }
  return std::sqrt(best);
}

void cellListPeaks(const Points& points, double dc, double threshold, TieRule ties, DensityPeaks& out) {
  const Eigen::Index n = points.rows();
  const double* x = points.col(0).data();
  const double* y = points.col(1).data();
  const double* z = points.col(2).data();
  const CellGrid grid = makeGrid(points, dc);
  // Each point's rho and delta read the grid and write only its own entry:
  // the same values on any number of threads (test CetaThreads.*).
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < n; ++i) {
    int count = 0;
    forNeighbours(grid, grid.cellOfPoint[static_cast<std::size_t>(i)], [&](Index j) {
      if (j != i && squaredDistance(x, y, z, i, j) < threshold) ++count;
    });
    out.rho[static_cast<std::size_t>(i)] = count;
  }
  const DensityOrder order = makeOrder(points, out.rho, ties);
  // A denser point found within the 27 cells at distance < h is the nearest
  // denser point: every point outside them is at least h away. Otherwise
  // (local maxima at the cell scale) scan the whole denser prefix.
  const double reach = grid.h * grid.h * (1.0 - 1e-9);
#pragma omp parallel for schedule(dynamic, 256)
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto r = static_cast<std::size_t>(order.rankOf[static_cast<std::size_t>(i)]);
    const Index denserCount = order.prefix[r];
    double best = std::numeric_limits<double>::infinity();
    if (denserCount > 0) {
      forNeighbours(grid, grid.cellOfPoint[static_cast<std::size_t>(i)], [&](Index j) {
        if (order.rankOf[static_cast<std::size_t>(j)] < denserCount) {
          best = std::min(best, squaredDistance(x, y, z, i, j));
        }
      });
    }
    if (best < reach) {
      out.delta[static_cast<std::size_t>(i)] = std::sqrt(best);
    } else {
      out.delta[static_cast<std::size_t>(i)] =
          denserCount > 0 ? deltaByShells(grid, order, x, y, z, i, denserCount) : deltaByScan(order, r);
    }
  }
}

using association_detail::PointsCloud;
using PointTree = association_detail::PointsTree;

}  // namespace

double knnCutoffDistance(const Points& points, double neighbours, int samples, Rng& rng) {
  const Eigen::Index n = points.rows();
  SWARMTRACK_CHECK(n >= 2, "knnCutoffDistance: needs at least 2 points");
  SWARMTRACK_CHECK(neighbours > 0.0, "knnCutoffDistance: needs a positive neighbour count");
  PointsCloud cloud{&points};
  PointTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  const bool everyUav = samples >= n;
  const auto sampled = static_cast<std::size_t>(everyUav ? n : samples);
  // Each sampled UAV keeps its `kept` nearest others: the pooled rank below
  // is exact as long as no sampled UAV has more than `kept` within d_c.
  const auto kept =
      std::min<std::size_t>(static_cast<std::size_t>(n - 1), static_cast<std::size_t>(std::ceil(4.0 * neighbours)) + 4);
  // The sample is drawn first, in order, so that the queries can run on any
  // number of threads: query t writes its `kept` distances to block t.
  std::vector<std::size_t> sample(sampled);
  const auto un = static_cast<std::uint64_t>(n);
  for (std::size_t t = 0; t < sampled; ++t) sample[t] = everyUav ? t : static_cast<std::size_t>(rng.uniformIndex(un));
  std::vector<double> pooled(sampled * kept);
#pragma omp parallel
  {
    std::vector<std::size_t> found(kept + 1);
    std::vector<double> d2(kept + 1);
#pragma omp for schedule(static)
    for (std::ptrdiff_t ts = 0; ts < static_cast<std::ptrdiff_t>(sampled); ++ts) {
      const auto t = static_cast<std::size_t>(ts);
      const std::size_t i = sample[t];
      const double query[3] = {points(static_cast<Eigen::Index>(i), 0), points(static_cast<Eigen::Index>(i), 1),
                               points(static_cast<Eigen::Index>(i), 2)};
      const std::size_t hits = tree.knnSearch(query, kept + 1, found.data(), d2.data());  // kept + 1 <= n: all found
      // Drop the UAV itself (or, among coincident points that hid it, the farthest hit).
      std::size_t self = hits - 1;
      for (std::size_t h = 0; h < hits; ++h) {
        if (found[h] == i) {
          self = h;
          break;
        }
      }
      double* block = pooled.data() + t * kept;
      for (std::size_t h = 0; h < hits; ++h) {
        if (h != self) *block++ = d2[h];
      }
    }
  }
  // The rank rule on the ordered pairs (sampled i, any j != i): mean count k.
  const auto rank = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::llround(neighbours * static_cast<double>(sampled))), 1, pooled.size());
  const auto nth = pooled.begin() + static_cast<std::ptrdiff_t>(rank - 1);
  std::nth_element(pooled.begin(), nth, pooled.end());
  return std::sqrt(*nth);
}

bool usesKnnCutoff(const config::CetaConfig& config, Eigen::Index uavs) {
  return config.density == config::CetaDensity::kKnn ||
         (config.density == config::CetaDensity::kAuto && uavs >= config.knn_above);
}

double cetaCutoff(const config::CetaConfig& config, const Points& uavs, Rng& rng) {
  if (uavs.rows() < 2) return 0.0;
  if (usesKnnCutoff(config, uavs.rows())) {
    return knnCutoffDistance(uavs, config.knn_neighbours, config.knn_samples, rng);
  }
  return cutoffDistance(uavs, config.dc_quantile, config.exact_quantile_limit, config.quantile_samples, rng);
}

double cutoffDistance(const Points& points, double quantile, int exactLimit, int samples, Rng& rng) {
  const Eigen::Index n = points.rows();
  SWARMTRACK_CHECK(n >= 2, "cutoffDistance: needs at least 2 points");
  const double* x = points.col(0).data();
  const double* y = points.col(1).data();
  const double* z = points.col(2).data();
  const auto pairs = static_cast<std::size_t>(n) * static_cast<std::size_t>(n - 1) / 2;
  std::vector<double> d2;
  if (n <= exactLimit || static_cast<std::size_t>(samples) >= pairs) {
    d2.resize(pairs);
    std::size_t k = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = i + 1; j < n; ++j) d2[k++] = squaredDistance(x, y, z, i, j);
    }
  } else {
    // Pairs i != j uniform with replacement; the rank rule on the sample.
    d2.resize(static_cast<std::size_t>(samples));
    const auto un = static_cast<std::uint64_t>(n);
    for (auto& value : d2) {
      const auto i = static_cast<Eigen::Index>(rng.uniformIndex(un));
      auto j = static_cast<Eigen::Index>(rng.uniformIndex(un - 1));
      if (j >= i) ++j;
      value = squaredDistance(x, y, z, i, j);
    }
  }
  const std::size_t rank = quantileRank(quantile, d2.size());
  const auto nth = d2.begin() + static_cast<std::ptrdiff_t>(rank - 1);
  std::nth_element(d2.begin(), nth, d2.end());
  return std::sqrt(*nth);
}

DensityPeaks densityPeaks(const Points& points, double dc, TieRule ties, PeakSearch search) {
  const auto n = static_cast<std::size_t>(points.rows());
  DensityPeaks out;
  out.dc = dc;
  out.rho.assign(n, 0);
  out.delta.assign(n, 0.0);
  if (n == 0) return out;
  const double threshold = strictThreshold(dc);
  const bool brute =
      search == PeakSearch::kBruteForce || (search == PeakSearch::kAutomatic && points.rows() <= kBruteForceLimit);
  if (brute) {
    bruteForcePeaks(points, threshold, ties, out);
  } else {
    cellListPeaks(points, dc, threshold, ties, out);
  }
  out.eta.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.eta[i] = out.rho[i] * out.delta[i];  // eq. (4)
  return out;
}

std::vector<int> selectCentres(const std::vector<double>& eta, int groups) {
  SWARMTRACK_CHECK(groups >= 1 && static_cast<std::size_t>(groups) <= eta.size(), "selectCentres: need 1 <= M <= N");
  std::vector<int> order(eta.size());
  std::iota(order.begin(), order.end(), 0);
  std::partial_sort(order.begin(), order.begin() + groups, order.end(), [&eta](int a, int b) {
    return eta[static_cast<std::size_t>(a)] != eta[static_cast<std::size_t>(b)]
               ? eta[static_cast<std::size_t>(a)] > eta[static_cast<std::size_t>(b)]
               : a < b;
  });
  order.resize(static_cast<std::size_t>(groups));
  return order;
}

CetaClusterer::CetaClusterer(config::CetaConfig config) : config_(std::move(config)), ties_(config_.ties) {}

Clustering CetaClusterer::cluster(const Points& uavs, int groups, Rng& rng) const {
  DensityPeaks peaks;
  std::vector<int> centreUavs;
  return cluster(uavs, groups, rng, peaks, centreUavs);
}

Clustering CetaClusterer::cluster(const Points& uavs, int groups, Rng& rng, DensityPeaks& peaks,
                                  std::vector<int>& centreUavs) const {
  const Eigen::Index n = uavs.rows();
  SWARMTRACK_CHECK(groups >= 1 && groups <= n, "ceta: need 1 <= M <= N");
  peaks = densityPeaks(uavs, cetaCutoff(config_, uavs, rng), ties_);
  centreUavs = selectCentres(peaks.eta, groups);

  Clustering result;
  result.iterations = 1;
  result.centres.resize(groups, 3);
  for (int m = 0; m < groups; ++m) result.centres.row(m) = uavs.row(centreUavs[static_cast<std::size_t>(m)]);
  // Every other UAV joins its nearest centre (ties: the centre with the larger eta).
  if (groups > kDenseMatchLimit) {
    result.labels = nearestRows(uavs, result.centres);  // O(N log M) instead of O(N M)
  } else {
    result.labels = nearestCentreScan(uavs, result.centres);
  }
  // A centre UAV belongs to its own group even if another centre coincides with it.
  for (int m = 0; m < groups; ++m) result.labels[static_cast<std::size_t>(centreUavs[static_cast<std::size_t>(m)])] = m;
  return result;
}

std::vector<int> nearestCentreScan(const Points& uavs, const Points& centres) {
  const Eigen::Index n = uavs.rows();
  const auto groups = static_cast<int>(centres.rows());
  Clustering result;
  result.labels.assign(static_cast<std::size_t>(n), 0);
  const double* cx = centres.col(0).data();
  const double* cy = centres.col(1).data();
  const double* cz = centres.col(2).data();
  for (Eigen::Index i = 0; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    int label = 0;
    for (int m = 0; m < groups; ++m) {
      const double dx = uavs(i, 0) - cx[m];
      const double dy = uavs(i, 1) - cy[m];
      const double dz = uavs(i, 2) - cz[m];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 < best) {
        best = d2;
        label = m;
      }
    }
    result.labels[static_cast<std::size_t>(i)] = label;
  }
  return result.labels;
}

namespace association_variants {

ClustererRegistry::Entry cetaEntry() {
  return {CetaClusterer::kName, CetaClusterer::kDescription,
          [](const config::AssociationConfig& c) -> std::unique_ptr<Clusterer> {
            return std::make_unique<CetaClusterer>(c.ceta);
          }};
}

}  // namespace association_variants

}  // namespace swarmtrack
