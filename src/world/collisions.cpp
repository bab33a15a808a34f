#include "swarmtrack/world/collisions.hpp"

#include <stdexcept>

namespace swarmtrack {

CollisionCounts countCollisions(const Points& uavs, const std::vector<Box>& obstacles, const Points& jammers,
                                double rCollide, CellList& scratch, std::vector<int>* perUav) {
  if (!(rCollide > 0.0)) throw std::invalid_argument("countCollisions: r_collide must be positive");
  const Index n = static_cast<Index>(uavs.rows());
  if (perUav != nullptr) perUav->resize(static_cast<std::size_t>(n), 0);
  CollisionCounts counts;
  const double r2 = rCollide * rCollide;

  scratch.build(uavs, rCollide);
  scratch.forEachPair(rCollide, [&](Index i, Index j, double d2) {
    if (d2 >= r2) return;  // "closer than": strictly
    ++counts.uavUav;
    if (perUav != nullptr) {
      ++(*perUav)[static_cast<std::size_t>(i)];
      ++(*perUav)[static_cast<std::size_t>(j)];
    }
  });

  for (Index i = 0; i < n; ++i) {
    const Vec3 p = uavs.row(i).transpose();
    int hits = 0;
    for (const Box& box : obstacles) {
      if (box.contains(p)) {
        ++counts.uavObstacle;
        ++hits;
      }
    }
    for (Index m = 0; m < static_cast<Index>(jammers.rows()); ++m) {
      if ((jammers.row(m).transpose() - p).squaredNorm() < r2) {
        ++counts.uavJammer;
        ++hits;
      }
    }
    if (perUav != nullptr) (*perUav)[static_cast<std::size_t>(i)] += hits;
  }
  return counts;
}

}  // namespace swarmtrack
