#include "swarmtrack/world/obstacle.hpp"

#include "swarmtrack/core/check.hpp"
#include "swarmtrack/world/config.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <string>

namespace swarmtrack {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Twice the signed area (positive: counter-clockwise).
double twiceArea(const std::vector<Vec2>& polygon) {
  double sum = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) sum += cross(polygon[k], polygon[(k + 1) % polygon.size()]);
  return sum;
}

/// The parameter interval of a + t (b - a), t in [0, 1], inside [lo, hi] on one axis.
bool clipAxis(double a, double d, double lo, double hi, double& t0, double& t1) {
  if (d == 0.0) return a >= lo && a <= hi;
  double ta = (lo - a) / d;
  double tb = (hi - a) / d;
  if (ta > tb) std::swap(ta, tb);
  t0 = std::max(t0, ta);
  t1 = std::min(t1, tb);
  return t0 <= t1;
}

/// Proper or touching intersection of the 2-D segments [a, b] and [c, d].
bool segmentsMeet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a);
  const double d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c);
  const double d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  const auto onSegment = [](const Vec2& p, const Vec2& q, const Vec2& r) {  // r on [p, q], given collinear
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) && std::min(p.y(), q.y()) <= r.y() &&
           r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && onSegment(a, b, c)) || (d2 == 0 && onSegment(a, b, d)) || (d3 == 0 && onSegment(c, d, a)) ||
         (d4 == 0 && onSegment(c, d, b));
}

/// The box rule: out through the face nearest to x (lowest axis, lower face on ties).
Proximity boxAway(const Box& box, const Vec3& x, const Vec3& fallback) {
  const Vec3 delta = x - box.nearestPoint(x);
  const double d = delta.norm();
  if (d > 0.0) return {d, delta / d};
  // A zero-size axis has depth 0 on both sides, so a flat box is left through its flat side.
  if ((box.max.array() <= box.min.array()).all()) return {0.0, fallback};  // a point box at x itself
  int bestAxis = 0;
  double bestDepth = std::numeric_limits<double>::infinity();
  double sign = -1.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double low = x[axis] - box.min[axis];
    const double high = box.max[axis] - x[axis];
    if (low < bestDepth) {
      bestAxis = axis;
      bestDepth = low;
      sign = -1.0;
    }
    if (high < bestDepth) {
      bestAxis = axis;
      bestDepth = high;
      sign = 1.0;
    }
  }
  Vec3 away = Vec3::Zero();
  away[bestAxis] = sign;
  return {0.0, away};
}

}  // namespace

Obstacle Obstacle::box(const Box& box) {
  Obstacle o;
  o.kind_ = ObstacleKind::kBox;
  o.bounds_ = box;
  return o;
}

Obstacle Obstacle::prism(std::vector<Vec2> footprint, double base, double top) {
  if (footprint.size() > 1 && footprint.front() == footprint.back()) footprint.pop_back();
  SWARMTRACK_CHECK(footprint.size() >= 3 && base <= top, "prism: 3 or more corners and base <= top required");
  if (twiceArea(footprint) < 0.0) std::reverse(footprint.begin(), footprint.end());
  Obstacle o;
  o.kind_ = ObstacleKind::kPrism;
  Vec2 lo = footprint.front();
  Vec2 hi = footprint.front();
  for (const Vec2& v : footprint) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  o.bounds_ = Box{Vec3(lo.x(), lo.y(), base), Vec3(hi.x(), hi.y(), top)};
  o.footprint_ = std::move(footprint);
  return o;
}

Obstacle Obstacle::cylinder(const Vec2& centre, double radius, double base, double top) {
  SWARMTRACK_CHECK(radius > 0.0 && base <= top, "cylinder: radius > 0 and base <= top required");
  Obstacle o;
  o.kind_ = ObstacleKind::kCylinder;
  o.centre_ = centre;
  o.radius_ = radius;
  o.bounds_ =
      Box{Vec3(centre.x() - radius, centre.y() - radius, base), Vec3(centre.x() + radius, centre.y() + radius, top)};
  return o;
}

bool Obstacle::insideFootprint(const Vec2& q) const {
  if (kind_ == ObstacleKind::kCylinder) return (q - centre_).squaredNorm() <= radius_ * radius_;
  // Crossing number (even-odd), with the boundary counted as inside.
  bool inside = false;
  const std::size_t n = footprint_.size();
  for (std::size_t k = 0, j = n - 1; k < n; j = k++) {
    const Vec2& a = footprint_[j];
    const Vec2& b = footprint_[k];
    if (segmentsMeet(a, b, q, q)) return true;
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
      inside = !inside;
    }
  }
  return inside;
}

Vec2 Obstacle::nearestBoundary(const Vec2& q, Vec2& normal) const {
  if (kind_ == ObstacleKind::kCylinder) {
    const Vec2 r = q - centre_;
    const double n = r.norm();
    normal = n > 0.0 ? Vec2(r / n) : Vec2(1.0, 0.0);
    return centre_ + radius_ * normal;
  }
  double best = std::numeric_limits<double>::infinity();
  Vec2 nearest = footprint_.front();
  const std::size_t n = footprint_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = footprint_[k];
    const Vec2& b = footprint_[(k + 1) % n];
    const Vec2 e = b - a;
    const double t = std::clamp((q - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    const Vec2 c = a + t * e;
    const double d2 = (q - c).squaredNorm();
    if (d2 < best) {
      best = d2;
      nearest = c;
      normal = Vec2(e.y(), -e.x()).normalized();  // outward for a counter-clockwise polygon
    }
  }
  return nearest;
}

bool Obstacle::footprintMeetsSegment(const Vec2& a, const Vec2& b) const {
  if (kind_ == ObstacleKind::kCylinder) {
    const Vec2 e = b - a;
    const double l2 = e.squaredNorm();
    const double t = l2 > 0.0 ? std::clamp((centre_ - a).dot(e) / l2, 0.0, 1.0) : 0.0;
    return (a + t * e - centre_).squaredNorm() <= radius_ * radius_;
  }
  if (insideFootprint(a) || insideFootprint(b)) return true;
  const std::size_t n = footprint_.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (segmentsMeet(a, b, footprint_[k], footprint_[(k + 1) % n])) return true;
  }
  return false;
}

Vec3 Obstacle::nearestPoint(const Vec3& p) const {
  if (kind_ == ObstacleKind::kBox) return bounds_.nearestPoint(p);
  const Vec2 q = p.head<2>();
  Vec2 normal;
  const Vec2 xy = insideFootprint(q) ? q : nearestBoundary(q, normal);
  return Vec3(xy.x(), xy.y(), std::clamp(p.z(), base(), top()));
}

double Obstacle::squaredDistance(const Vec3& p) const {
  if (kind_ == ObstacleKind::kBox) return bounds_.squaredDistance(p);
  return (p - nearestPoint(p)).squaredNorm();
}

double Obstacle::distance(const Vec3& p) const {
  if (kind_ == ObstacleKind::kBox) return bounds_.distance(p);
  return std::sqrt(squaredDistance(p));
}

bool Obstacle::contains(const Vec3& p) const {
  if (kind_ == ObstacleKind::kBox) return bounds_.contains(p);
  return p.z() >= base() && p.z() <= top() && insideFootprint(p.head<2>());
}

Vec3 Obstacle::nearestSurfacePoint(const Vec3& p) const {
  if (!contains(p)) return nearestPoint(p);
  Vec3 best = p;
  double depth = std::numeric_limits<double>::infinity();
  const auto consider = [&](double d, const Vec3& s) {
    if (d < depth) {
      depth = d;
      best = s;
    }
  };
  if (kind_ == ObstacleKind::kBox) {
    for (int a = 0; a < 3; ++a) {
      Vec3 s = p;
      s[a] = bounds_.min[a];
      consider(p[a] - bounds_.min[a], s);
      s[a] = bounds_.max[a];
      consider(bounds_.max[a] - p[a], s);
    }
    return best;
  }
  Vec2 normal;
  const Vec2 side = nearestBoundary(p.head<2>(), normal);
  consider((side - p.head<2>()).norm(), Vec3(side.x(), side.y(), p.z()));
  consider(p.z() - base(), Vec3(p.x(), p.y(), base()));
  consider(top() - p.z(), Vec3(p.x(), p.y(), top()));
  return best;
}

double Obstacle::signedDistance(const Vec3& p) const {
  if (!contains(p)) return distance(p);
  return -(nearestSurfacePoint(p) - p).norm();
}

bool Obstacle::intersectsSegment(const Vec3& a, const Vec3& b) const {
  if (kind_ == ObstacleKind::kBox) return bounds_.intersectsSegment(a, b);
  double t0 = 0.0;
  double t1 = 1.0;
  const Vec3 d = b - a;
  for (int k = 0; k < 3; ++k) {  // the bounding box first, which also clips to [base, top]
    if (!clipAxis(a[k], d[k], bounds_.min[k], bounds_.max[k], t0, t1)) return false;
  }
  const Vec3 p0 = a + t0 * d;
  const Vec3 p1 = a + t1 * d;
  return footprintMeetsSegment(p0.head<2>(), p1.head<2>());
}

Proximity Obstacle::proximity(const Vec3& p, const Vec3& fallback) const {
  if (kind_ == ObstacleKind::kBox) return boxAway(bounds_, p, fallback);
  const Vec3 delta = p - nearestPoint(p);
  const double d = delta.norm();
  if (d > 0.0) return {d, delta / d};
  // On the surface or inside: through the nearest of the side, the top and the base.
  Vec2 normal;
  const Vec2 side = nearestBoundary(p.head<2>(), normal);
  const double sideDepth = (side - p.head<2>()).norm();
  const double low = p.z() - base();
  const double high = top() - p.z();
  if (sideDepth <= low && sideDepth <= high) {
    const Vec2 out = sideDepth > 0.0 ? Vec2((side - p.head<2>()) / sideDepth) : normal;
    return {0.0, Vec3(out.x(), out.y(), 0.0)};
  }
  if (top() <= base()) return {0.0, fallback};
  return {0.0, low < high ? Vec3(-Vec3::UnitZ()) : Vec3(Vec3::UnitZ())};
}

// ---- Obstacles: the grid ---------------------------------------------------

namespace {
constexpr std::size_t kGridFrom = 16;  // fewer obstacles: a plain scan (and the original order)
}

namespace {
std::vector<Obstacle> asObstacles(const std::vector<Box>& boxes) {
  std::vector<Obstacle> items;
  items.reserve(boxes.size());
  for (const Box& b : boxes) items.push_back(Obstacle::box(b));
  return items;
}
}  // namespace

Obstacles::Obstacles(const std::vector<Box>& boxes) : Obstacles(asObstacles(boxes)) {}

Obstacles::Obstacles(std::vector<Obstacle> items) : items_(std::move(items)) {
  boxesOnly_ =
      std::all_of(items_.begin(), items_.end(), [](const Obstacle& o) { return o.kind() == ObstacleKind::kBox; });
  if (items_.size() < kGridFrom) return;
  Vec2 lo = items_.front().bounds().min.head<2>();
  Vec2 hi = items_.front().bounds().max.head<2>();
  double extent = 0.0;
  for (const Obstacle& o : items_) {
    lo = lo.cwiseMin(o.bounds().min.head<2>());
    hi = hi.cwiseMax(o.bounds().max.head<2>());
    extent += (o.bounds().max - o.bounds().min).head<2>().maxCoeff();
  }
  // Cells about twice the mean footprint, at most 512 x 512 of them.
  const double span = (hi - lo).maxCoeff();
  cell_ = std::max({2.0 * extent / static_cast<double>(items_.size()), span / 512.0, 1e-3});
  origin_ = lo;
  nx_ = static_cast<int>(std::floor((hi.x() - lo.x()) / cell_)) + 1;
  ny_ = static_cast<int>(std::floor((hi.y() - lo.y()) / cell_)) + 1;
  grid_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), {});
  for (std::size_t k = 0; k < items_.size(); ++k) {
    const Box& b = items_[k].bounds();
    const int x0 = static_cast<int>(std::floor((b.min.x() - lo.x()) / cell_));
    const int x1 = std::min(nx_ - 1, static_cast<int>(std::floor((b.max.x() - lo.x()) / cell_)));
    const int y0 = static_cast<int>(std::floor((b.min.y() - lo.y()) / cell_));
    const int y1 = std::min(ny_ - 1, static_cast<int>(std::floor((b.max.y() - lo.y()) / cell_)));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) grid_[static_cast<std::size_t>(y * nx_ + x)].push_back(static_cast<int>(k));
    }
  }
}

namespace {
struct CandidateBuffers {
  std::deque<std::vector<int>> levels;  // a deque: a new level moves no older one
  std::size_t depth = 0;
};
thread_local CandidateBuffers buffers;
}  // namespace

std::vector<int>& Obstacles::acquire() {
  if (buffers.depth == buffers.levels.size()) buffers.levels.emplace_back();
  return buffers.levels[buffers.depth++];
}

void Obstacles::release() { --buffers.depth; }

void Obstacles::candidates(const Vec3& lo, const Vec3& hi, double radius, std::vector<int>& found) const {
  found.clear();
  const auto cellOf = [&](double v, double o, int n) {
    const double c = std::floor((v - o) / cell_);
    return static_cast<int>(std::clamp(c, -1.0, static_cast<double>(n)));
  };
  const int x0 = std::max(0, cellOf(lo.x() - radius, origin_.x(), nx_));
  const int x1 = std::min(nx_ - 1, cellOf(hi.x() + radius, origin_.x(), nx_));
  const int y0 = std::max(0, cellOf(lo.y() - radius, origin_.y(), ny_));
  const int y1 = std::min(ny_ - 1, cellOf(hi.y() + radius, origin_.y(), ny_));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const auto& cell = grid_[static_cast<std::size_t>(y * nx_ + x)];
      found.insert(found.end(), cell.begin(), cell.end());
    }
  }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
}

}  // namespace swarmtrack

namespace swarmtrack::config {

std::string footprintProblem(const std::vector<std::vector<double>>& points) {
  std::vector<Vec2> polygon;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto& p = points[k];
    if (p.size() != 2) return "corner " + std::to_string(k) + " is not an [x, y] pair";
    if (!std::isfinite(p[0]) || !std::isfinite(p[1])) return "corner " + std::to_string(k) + " is not finite";
    polygon.emplace_back(p[0], p[1]);
  }
  if (polygon.size() > 1 && polygon.front() == polygon.back()) polygon.pop_back();
  if (polygon.size() < 3) return "fewer than 3 corners";
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (polygon[k] == polygon[(k + 1) % n]) return "corner " + std::to_string(k) + " repeats the next one";
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec2& c = polygon[j];
      const Vec2& d = polygon[(j + 1) % n];
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (!adjacent && segmentsMeet(a, b, c, d)) {
        return "self-intersection: edges " + std::to_string(i) + " and " + std::to_string(j) + " meet";
      }
      // Adjacent edges share a corner; they must not fold back along each other.
      if (adjacent) {
        const Vec2& shared = j == i + 1 ? b : a;
        const Vec2& p = j == i + 1 ? a : b;
        const Vec2& q = j == i + 1 ? d : c;
        if (cross(p - shared, q - shared) == 0.0 && (p - shared).dot(q - shared) > 0.0) {
          return "self-intersection: edges " + std::to_string(i) + " and " + std::to_string(j) + " overlap";
        }
      }
    }
  }
  if (twiceArea(polygon) == 0.0) return "zero area";
  return {};
}

}  // namespace swarmtrack::config
