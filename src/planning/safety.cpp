#include "swarmtrack/planning/safety.hpp"

#include "swarmtrack/core/check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

namespace swarmtrack::planning {

namespace {

/// The first time t in [0, 1) at which pos + t move enters the open box
/// (lo, hi), and the axis of the face it crosses; axis -1: it does not.
/// Starting inside: t = 0 and the axis of the nearest face, when the move
/// points further in through that face (else it leaves: no hit).
struct Entry {
  double t = 1.0;
  int axis = -1;
};

/// The face of the box (lo, hi) nearest to pos, which is inside it.
struct Face {
  int axis = 0;
  bool low = true;  ///< the face at lo[axis]
};

Face nearestFace(const Vec3& pos, const Vec3& lo, const Vec3& hi) {
  Face face;
  double depth = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double low = pos[a] - lo[a];
    const double high = hi[a] - pos[a];
    if (std::min(low, high) < depth) {
      depth = std::min(low, high);
      face = Face{a, low <= high};
    }
  }
  return face;
}

Entry startInside(const Vec3& pos, const Vec3& move, const Vec3& lo, const Vec3& hi) {
  const Face face = nearestFace(pos, lo, hi);
  const bool deeper = face.low ? move[face.axis] > 0.0 : move[face.axis] < 0.0;
  return deeper ? Entry{0.0, face.axis} : Entry{};
}

Entry entryInto(const Vec3& pos, const Vec3& move, const Vec3& lo, const Vec3& hi) {
  double t0 = -std::numeric_limits<double>::infinity();
  double t1 = std::numeric_limits<double>::infinity();
  int axis = -1;
  for (int a = 0; a < 3; ++a) {
    if (move[a] == 0.0) {
      if (pos[a] <= lo[a] || pos[a] >= hi[a]) return {};
      continue;
    }
    double ta = (lo[a] - pos[a]) / move[a];
    double tb = (hi[a] - pos[a]) / move[a];
    if (ta > tb) std::swap(ta, tb);
    if (ta > t0) {
      t0 = ta;
      axis = a;
    }
    t1 = std::min(t1, tb);
  }
  // An entry at the very end (t0 ~ 1) only touches the band's face: rounding, no entry.
  if (t0 >= t1 || t1 <= 0.0 || t0 >= 1.0 - 1e-9) return {};
  if (t0 < 0.0) return startInside(pos, move, lo, hi);
  return Entry{t0, axis};
}

/// Every jammer and every other UAV, as the centres of the balls a UAV must
/// end outside of.
struct Balls {
  const Points& current;
  const Points& next;
  const Points& jammers;
  const SafetySettings& settings;
  const SafetyScratch& scratch;
  Index self;

  [[nodiscard]] double radius() const { return settings.collisionRadius + settings.clearance; }

  /// The centre q is deepest inside (closer than r_collide + clearance / 2), if any.
  [[nodiscard]] bool deepest(const Vec3& q, Vec3& centre) const {
    const double limit = settings.collisionRadius + 0.5 * settings.clearance;
    double best = limit * limit;
    bool found = false;
    const auto consider = [&](const Vec3& c) {
      const double d2 = (q - c).squaredNorm();
      if (d2 < best) {
        best = d2;
        centre = c;
        found = true;
      }
    };
    scratch.jammerCells.forEachNear(
        q, limit, [&](Index m, double, double, double, double) { consider(jammers.row(m).transpose()); });
    // q is within L of this UAV's current position, a neighbour's new one within L of its current one.
    scratch.neighbours.forEachNeighbour(self, [&](Index j, double, double, double, double) {
      consider(j < self ? Vec3(next.row(j).transpose()) : Vec3(current.row(j).transpose()));
    });
    return found;
  }
};

/// The first prism or cylinder that q is within clearance / 2 of, or that the move x -> q crosses.
const Obstacle* shapeInTheWay(const Vec3& x, const Vec3& q, const Obstacles& obstacles, double clearance) {
  const Obstacle* hit = nullptr;
  obstacles.forEachNear(x.cwiseMin(q), x.cwiseMax(q), clearance, [&](const Obstacle& o) {
    if (hit != nullptr || o.kind() == ObstacleKind::kBox) return;
    if (o.signedDistance(q) < 0.5 * clearance || o.intersectsSegment(x, q)) hit = &o;
  });
  return hit;
}

bool insideAny(const Vec3& q, const Obstacles& obstacles) {
  bool inside = false;
  obstacles.forEachNear(q, 0.0, [&](const Obstacle& o) { inside = inside || o.contains(q); });
  return inside;
}

/// The end of the move x -> to kept `clearance` off every prism and cylinder
/// (x stands clear of them): onto the nearest surface point plus clearance
/// outwards, a few rounds, within L of x; x itself when that does not settle.
Vec3 clearOfShapes(const Vec3& x, const Vec3& to, const Obstacles& obstacles, const SafetySettings& settings) {
  Vec3 q = to;
  for (int round = 0; round < 4; ++round) {
    const Obstacle* hit = shapeInTheWay(x, q, obstacles, settings.clearance);
    if (hit == nullptr) return insideAny(q, obstacles) ? x : q;
    const Vec3 back = x - q;
    const Vec3 fallback = back.norm() > 0.0 ? Vec3(back.normalized()) : Vec3(Vec3::UnitZ());
    const Proximity near = hit->proximity(q, fallback);
    q = hit->nearestSurfacePoint(q) + settings.clearance * near.away;
    const Vec3 move = q - x;
    if (move.norm() > settings.maxStep) q = x + move * (settings.maxStep / move.norm());
  }
  return shapeInTheWay(x, q, obstacles, settings.clearance) == nullptr && !insideAny(q, obstacles) ? q : x;
}

/// Moves x towards `to`, at most the step length, sliding along boxes (and other shapes).
Vec3 reach(const Vec3& x, const Vec3& to, const Obstacles& boxes, const SafetySettings& settings) {
  const Vec3 move = to - x;
  const double length = move.norm();
  const Vec3 capped = length > settings.maxStep ? Vec3(x + move * (settings.maxStep / length)) : to;
  const Vec3 end = slideAlongBoxes(x, capped, boxes, settings.clearance);
  return boxes.boxesOnly() ? end : clearOfShapes(x, end, boxes, settings);
}

/// Pushes q out of the balls it is in (a few rounds, boxes first each time);
/// true when q ends clear of every ball.
bool pushOut(const Vec3& x, Vec3& q, const Balls& balls, const Obstacles& boxes) {
  Vec3 centre;
  for (int round = 0; round < 4; ++round) {
    if (!balls.deepest(q, centre)) return true;
    Vec3 out = q - centre;
    if (out.norm() < 1e-12) out = x - centre;
    if (out.norm() < 1e-12) out = Vec3::UnitX();
    q = reach(x, centre + out.normalized() * balls.radius(), boxes, balls.settings);
  }
  return !balls.deepest(q, centre);
}

/// A UAV standing in a building (it started there) leaves through the nearest face.
bool leaveBox(const Vec3& x, const Obstacles& boxes, const SafetySettings& settings, Vec3& out) {
  bool inside = false;
  boxes.forEachNear(x, 0.0, [&](const Obstacle& o) {
    if (inside || !o.contains(x)) return;
    inside = true;
    if (o.kind() != ObstacleKind::kBox) {
      const Vec3 surface = o.nearestSurfacePoint(x);
      const Vec3 away = o.proximity(x, Vec3::UnitZ()).away;
      const double depth = (surface - x).norm() + settings.clearance;
      out = x + std::min(depth, settings.maxStep) * away;
      return;
    }
    const Box& box = o.bounds();
    const Face face = nearestFace(x, box.min, box.max);
    const int a = face.axis;
    out = x;
    out[a] = face.low ? std::max(box.min[a] - settings.clearance, x[a] - settings.maxStep)
                      : std::min(box.max[a] + settings.clearance, x[a] + settings.maxStep);
  });
  return inside;
}

Vec3 safeEnd(const Vec3& x, const Vec3& proposed, const Balls& balls, const Obstacles& boxes, bool& unresolved) {
  const SafetySettings& settings = balls.settings;
  Vec3 q;
  if (leaveBox(x, boxes, settings, q)) return q;
  Vec3 centre;
  q = reach(x, proposed, boxes, settings);
  if (pushOut(x, q, balls, boxes)) return q;
  for (const double t : {0.5, 0.25, 0.125}) {  // shortened moves
    q = reach(x, x + t * (proposed - x), boxes, settings);
    if (!balls.deepest(q, centre)) return q;
  }
  if (!balls.deepest(x, centre)) return x;
  // Standing inside a ball (a jammer moved into the UAV): back out.
  q = x;
  unresolved = !pushOut(x, q, balls, boxes);
  return q;
}

/// The first box the segment from -> to enters (with the clearance band), if any.
const Box* firstHit(const Vec3& from, const Vec3& to, const Obstacles& boxes, double clearance, Entry& entry) {
  const Vec3 band = Vec3::Constant(clearance);
  const Vec3 sweptLo = from.cwiseMin(to);
  const Vec3 sweptHi = from.cwiseMax(to);
  const Box* hit = nullptr;
  entry = Entry{};
  boxes.forEachNear(sweptLo, sweptHi, clearance, [&](const Obstacle& o) {
    if (o.kind() != ObstacleKind::kBox) return;
    const Box& box = o.bounds();
    const Vec3 lo = box.min - band;
    const Vec3 hi = box.max + band;
    if ((sweptHi.array() < lo.array()).any() || (sweptLo.array() > hi.array()).any()) return;
    const Entry e = entryInto(from, to - from, lo, hi);
    if (e.axis >= 0 && e.t < entry.t) {
      entry = e;
      hit = &box;
    }
  });
  return hit;
}

/// The point nearest to `to` in one of the box's outer half-spaces that
/// `from` lies in (so the straight move there cannot enter this box); false
/// when `from` is in none (it stands within the clearance band).
bool nearestOutside(const Vec3& from, const Vec3& to, const Box& box, double clearance, Vec3& out) {
  double best = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double lo = box.min[a] - clearance;
    const double hi = box.max[a] + clearance;
    if (from[a] <= lo && to[a] - lo < best) {
      best = to[a] - lo;
      out = to;
      out[a] = lo;
    }
    if (from[a] >= hi && hi - to[a] < best) {
      best = hi - to[a];
      out = to;
      out[a] = hi;
    }
  }
  return std::isfinite(best);
}

/// Collide and slide: stops at the first band face, keeps the motion along
/// it (face, edge, corner). Safe from any start, but not always the nearest point.
Vec3 slideFrom(const Vec3& from, const Vec3& to, const Obstacles& boxes, double clearance) {
  Vec3 pos = from;
  Vec3 move = to - from;
  for (int contact = 0; contact < 3 && move.squaredNorm() > 0.0; ++contact) {
    Entry first;
    const Box* hit = firstHit(pos, pos + move, boxes, clearance, first);
    if (hit == nullptr) return contact == 0 ? to : Vec3(pos + move);  // untouched: exactly the proposal
    const double face = move[first.axis] > 0.0 ? hit->min[first.axis] - clearance : hit->max[first.axis] + clearance;
    Vec3 contactPoint = pos + first.t * move;
    if (first.t > 0.0) contactPoint[first.axis] = face;  // on the band's face, not a rounding error inside
    move *= 1.0 - first.t;
    move[first.axis] = 0.0;  // slide: keep the part along the face
    pos = contactPoint;
  }
  return pos;
}

}  // namespace

Vec3 slideAlongBoxes(const Vec3& from, const Vec3& to, const Obstacles& boxes, double clearance) {
  // The nearest free point that a straight move reaches: each box entered
  // moves the end onto the nearest of its faces that `from` is outside of.
  Vec3 end = to;
  for (int round = 0; round < 4; ++round) {
    Entry entry;
    const Box* hit = firstHit(from, end, boxes, clearance, entry);
    if (hit == nullptr) return end;
    const Vec3 entered = end;
    if (!nearestOutside(from, entered, *hit, clearance, end)) break;
  }
  return slideFrom(from, to, boxes, clearance);
}

namespace {

bool sameBits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0; }

// Every UAV's end as if no other move had been changed: UAV i reads the
// proposed moves of its neighbours j < i where the in-order pass reads
// their final ones, so the two agree unless the layer moved one of those.
void speculativeEnds(const Points& current, const Points& proposed, const Obstacles& boxes, const Points& jammers,
                     const SafetySettings& settings, SafetyScratch& scratch) {
  const auto n = static_cast<Index>(current.rows());
  scratch.ends.resize(n, 3);
  scratch.endUnresolved.assign(static_cast<std::size_t>(n), 0);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const Balls balls{current, proposed, jammers, settings, scratch, i};
    bool unresolved = false;
    const Vec3 q = safeEnd(current.row(i).transpose(), proposed.row(i).transpose(), balls, boxes, unresolved);
    scratch.ends.row(i) = q.transpose();
    scratch.endUnresolved[static_cast<std::size_t>(i)] = unresolved ? 1 : 0;
  }
}

bool lowerNeighbourMoved(const SafetyScratch& scratch, Index i) {
  bool moved = false;
  scratch.neighbours.forEachNeighbour(i, [&](Index j, double, double, double, double) {
    moved = moved || (j < i && scratch.moved[static_cast<std::size_t>(j)] != 0);
  });
  return moved;
}

// The layer as defined: UAV by UAV in index order, each against the final
// moves of the UAVs before it. With speculative ends (speculativeEnds), a
// UAV none of whose lower-index neighbours was moved (bit for bit) keeps
// its end, which read the same inputs; the others are computed again.
SafetyReport applyInOrder(const Points& current, Points& next, const Obstacles& boxes, const Points& jammers,
                          const SafetySettings& settings, SafetyScratch& scratch, bool speculative) {
  if (speculative) scratch.moved.assign(static_cast<std::size_t>(current.rows()), 0);
  SafetyReport report;
  for (Index i = 0; i < current.rows(); ++i) {
    const Vec3 proposed = next.row(i).transpose();
    bool unresolved = false;
    Vec3 q;
    if (speculative && !lowerNeighbourMoved(scratch, i)) {
      q = scratch.ends.row(i).transpose();
      unresolved = scratch.endUnresolved[static_cast<std::size_t>(i)] != 0;
    } else {
      const Balls balls{current, next, jammers, settings, scratch, i};
      q = safeEnd(current.row(i).transpose(), proposed, balls, boxes, unresolved);
    }
    if (speculative) scratch.moved[static_cast<std::size_t>(i)] = sameBits(q, proposed) ? 0 : 1;
    report.changed += q != proposed ? 1 : 0;
    report.unresolved += unresolved ? 1 : 0;
    next.row(i) = q.transpose();
  }
  return report;
}

}  // namespace

SafetyReport applySafety(const Points& current, Points& next, const Obstacles& boxes, const Points& jammers,
                         const SafetySettings& settings, SafetyScratch& scratch, const NeighbourLists* candidates) {
  SWARMTRACK_CHECK(current.rows() == next.rows(), "safety: one proposed position per UAV required");
  const double ball = settings.collisionRadius + settings.clearance;
  const double reachable = ball + 2.0 * settings.maxStep;
  if (candidates != nullptr && candidates->size() == current.rows() && candidates->radius() >= reachable) {
    scratch.neighbours.keepWithin(*candidates, reachable);
  } else {
    scratch.neighbours.build(current, reachable);
  }
  scratch.jammerCells.build(jammers, 8.0 * ball);  // 8 r: a query of radius r mostly reads one cell
  const bool speculative = current.rows() >= settings.threadedFrom;
  if (speculative) speculativeEnds(current, next, boxes, jammers, settings, scratch);
  return applyInOrder(current, next, boxes, jammers, settings, scratch, speculative);
}

}  // namespace swarmtrack::planning
