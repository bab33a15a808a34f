#pragma once
// Basic value types shared by every module.

#include <Eigen/Core>

#include <cstdint>

namespace swarmtrack {

/// A point or vector in the world frame, metres (z is altitude).
using Vec3 = Eigen::Vector3d;

/// N points, one per row. Column-major, so x, y and z are each contiguous
/// (structure of arrays): the hot loops read `col(0).data()` etc.
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor>;

/// Index of a UAV, target or jammer.
using Index = std::int32_t;

/// Marks "no such index" (e.g. a UAV without a receiver).
inline constexpr Index kNoIndex = -1;

}  // namespace swarmtrack
