#include "swarmtrack/world/neighbour_lists.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swarmtrack {

namespace {

// Squared distances from point i to every point, into `row` (the lane loop
// vectorises; the clones only widen it: the same IEEE operations, no
// contraction, so the same values as the cell list computes).
__attribute__((target_clones("avx512f", "avx2", "default"))) void squaredDistances(const double* x, const double* y,
                                                                                   const double* z, std::size_t n,
                                                                                   std::size_t i, double* row) {
  const double xi = x[i];
  const double yi = y[i];
  const double zi = z[i];
  for (std::size_t j = 0; j < n; ++j) {
    const double dx = xi - x[j];
    const double dy = yi - y[j];
    const double dz = zi - z[j];
    row[j] = dx * dx + dy * dy + dz * dz;
  }
}

}  // namespace

void NeighbourLists::append(Index j, double dx, double dy, double dz, double d2) {
  index_.push_back(j);
  dx_.push_back(dx);
  dy_.push_back(dy);
  dz_.push_back(dz);
  d2_.push_back(d2);
}

void NeighbourLists::build(const Points& points, double radius) {
  buildWith(points, radius, points.rows() >= kScanLimit);
}

void NeighbourLists::buildWith(const Points& points, double radius, bool useCells) {
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    throw std::invalid_argument("NeighbourLists: radius must be positive and finite, got " + std::to_string(radius));
  }
  const auto n = static_cast<std::size_t>(points.rows());
  start_.resize(n + 1);
  start_[0] = 0;
  index_.clear();
  dx_.clear();
  dy_.clear();
  dz_.clear();
  d2_.clear();
  const double r2 = radius * radius;
  if (useCells) {
    cells_.build(points, radius);  // validates the points
    for (std::size_t i = 0; i < n; ++i) {
      const auto self = static_cast<Index>(i);
      found_.clear();
      cells_.forEachNeighbour(self, radius, [&](Index j, double dx, double dy, double dz, double d2) {
        found_.push_back({j, dx, dy, dz, d2});
      });
      std::sort(found_.begin(), found_.end(), [](const Found& a, const Found& b) { return a.j < b.j; });
      for (const Found& f : found_) append(f.j, f.dx, f.dy, f.dz, f.d2);
      start_[i + 1] = static_cast<std::uint32_t>(index_.size());
    }
    return;
  }
  const double* x = points.col(0).data();
  const double* y = points.col(1).data();
  const double* z = points.col(2).data();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i])) {
      throw std::invalid_argument("NeighbourLists: point " + std::to_string(i) + " is not finite");
    }
  }
  row_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    squaredDistances(x, y, z, n, i, row_.data());
    for (std::size_t j = 0; j < n; ++j) {
      if (row_[j] <= r2 && j != i) append(static_cast<Index>(j), x[i] - x[j], y[i] - y[j], z[i] - z[j], row_[j]);
    }
    start_[i + 1] = static_cast<std::uint32_t>(index_.size());
  }
}

}  // namespace swarmtrack
