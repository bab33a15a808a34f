#pragma once
// A nanoflann KD-tree over the rows of a Points matrix (association's nearest
// centre, target and neighbour queries).

#include "swarmtrack/core/types.hpp"

#include <nanoflann.hpp>

#include <cstddef>

namespace swarmtrack::association_detail {

/// nanoflann's dataset adaptor: reads the matrix in place, no copy.
struct PointsCloud {
  const Points* points;
  [[nodiscard]] std::size_t kdtree_get_point_count() const { return static_cast<std::size_t>(points->rows()); }
  [[nodiscard]] double kdtree_get_pt(std::size_t i, std::size_t d) const {
    return (*points)(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(d));
  }
  template <class Box>
  bool kdtree_get_bbox(Box& /*bb*/) const {
    return false;
  }
};

using PointsTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointsCloud>, PointsCloud, 3, std::size_t>;

}  // namespace swarmtrack::association_detail
