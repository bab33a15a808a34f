#include "apf_planner.hpp"

#include <omp.h>

#include "swarmtrack/core/check.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace swarmtrack::planning {

namespace {

/// Half of the turn from heading h to direction f (both unit), with c = h.f:
/// spherical interpolation at 1/2 in the plane of h and f; a reversal
/// (f = -h) turns by 90 degrees to the deterministic side.
Vec3 halfTurn(const Vec3& h, const Vec3& f, double c) {
  c = std::clamp(c, -1.0, 1.0);
  const double theta = std::acos(c);
  Vec3 u = f - c * h;
  const double norm = u.norm();
  u = norm > 1e-9 ? Vec3(u / norm) : deterministicPerpendicular(h);
  return (std::cos(0.5 * theta) * h + std::sin(0.5 * theta) * u).normalized();
}

ApfState& ownState(PlannerState& state) {
  auto* own = dynamic_cast<ApfState*>(&state);
  SWARMTRACK_CHECK(own != nullptr, "an APF planner was handed another variant's state");
  return *own;
}

}  // namespace

ApfState::ApfState(int uavCount, int window)
    : previousDirection_(Points::Zero(uavCount, 3)),
      recent_(static_cast<std::size_t>(uavCount)),
      recentHead_(static_cast<std::size_t>(uavCount), 0),
      balanceEvents_(static_cast<std::size_t>(uavCount), 0),
      escapeRemaining_(static_cast<std::size_t>(uavCount), 0),
      escapeTaken_(static_cast<std::size_t>(uavCount), 0),
      escapeDirection_(Points::Zero(uavCount, 3)),
      window_(window) {
  for (auto& ring : recent_) ring.reserve(static_cast<std::size_t>(window));
}

std::unique_ptr<PlannerState> ApfState::clone() const {
  // Sized and reserved first, so the copy's rings have room for W positions.
  auto copy = std::make_unique<ApfState>(static_cast<int>(uavCount()), window_);
  copy->assign(*this);
  return copy;
}

void ApfState::assign(const PlannerState& other) {
  const auto* source = dynamic_cast<const ApfState*>(&other);
  SWARMTRACK_CHECK(source != nullptr, "ApfState::assign from another variant's state");
  // Copy-assignment keeps each vector's storage when it is large enough.
  previousDirection_ = source->previousDirection_;
  recent_ = source->recent_;
  recentHead_ = source->recentHead_;
  balanceEvents_ = source->balanceEvents_;
  escapeRemaining_ = source->escapeRemaining_;
  escapeTaken_ = source->escapeTaken_;
  escapeDirection_ = source->escapeDirection_;
  window_ = source->window_;
  neighboursFresh_ = false;
}

ApfPlanner::ApfPlanner(const ApfVariant& variant, const config::PlanningConfig& config)
    : variant_(variant),
      jitterRule_(variant.singularCases && config.jitter_rule),
      escapeEnabled_(variant.singularCases),
      progressByGoal_(config.balance_progress == config::BalanceProgress::kGoal),
      escape_(config.escape),
      slide_(config.escape_slide),
      slideOrder_(config.slide_order),
      balanceEpsilon_(config.balance_epsilon),
      window_(config.balance_window),
      escapeSteps_(config.escape_steps),
      leaveWhenClear_(config.escape_leave == config::EscapeLeave::kClear &&
                      config.escape == config::EscapeRule::kTangent),
      escapeMaxSteps_(config.escape_max_steps),
      kExt_(config.k_ext) {
  params_.law = variant.law;
  params_.kAtt = config.k_att;
  params_.kRep = config.k_rep;
  params_.kObs = config.k_obs;
  params_.kJam = config.k_jam;
  params_.d0Uav = config.d0_uav;
  params_.d0Obstacle = config.d0_obstacle;
  params_.d0Jammer = config.d0_jammer;
  params_.q = config.q;
  params_.minDistance = config.min_distance;
  params_.jammerTerms = variant.jammerTerms;
}

std::unique_ptr<PlannerState> ApfPlanner::initialState(int uavCount) const {
  return std::make_unique<ApfState>(uavCount, window_);
}

void ApfPlanner::step(const PlanningInput& input, PlannerState& plannerState, Points& next, Rng& /*rng*/) const {
  ApfState& state = ownState(plannerState);
  SWARMTRACK_CHECK(input.uavs != nullptr && input.goals != nullptr, "planner: uavs and goals required");
  const Points& uavs = *input.uavs;
  const Points& goals = *input.goals;
  const Index n = static_cast<Index>(uavs.rows());
  SWARMTRACK_CHECK(goals.rows() == n, "planner: one goal per UAV required");
  SWARMTRACK_CHECK(state.uavCount() == n, "planner: state is for " + std::to_string(state.uavCount()) +
                                              " UAVs, input has " + std::to_string(n));
  static const Obstacles kNoObstacles;
  static const Points kNoJammers(0, 3);
  const Obstacles& obstacles = input.obstacles != nullptr ? *input.obstacles : kNoObstacles;
  const Points& jammers = input.jammers != nullptr ? *input.jammers : kNoJammers;

  FieldParams params = params_;
  params.kRep = input.gains.kRep;
  params.kJam = input.gains.kJam;
  next.resize(n, 3);
  if (n > 1) state.neighbours_.build(uavs, params.d0Uav);
  state.neighboursFresh_ = n > 1;
  if (params.jammerTerms && jammers.rows() > ApfState::kJammerCellsAbove) {
    state.jammerCells_.build(jammers, 8.0 * params.d0Jammer);  // 8 d0: a query mostly reads one cell (hits sorted)
  }

  state.prepareThreads(omp_get_max_threads());
  // Each UAV's move reads the positions and writes only its own row and state:
  // the same moves on any number of threads.
#pragma omp parallel for schedule(static) if (n >= kThreadedAbove)
  for (Index i = 0; i < n; ++i) moveUav(i, input, params, obstacles, jammers, state, next);
}

void ApfPlanner::moveUav(Index i, const PlanningInput& input, const FieldParams& params, const Obstacles& obstacles,
                         const Points& jammers, ApfState& state, Points& next) const {
  const Points& uavs = *input.uavs;
  const Index n = static_cast<Index>(uavs.rows());
  const auto slot = static_cast<std::size_t>(i);
  const Vec3 x = uavs.row(i).transpose();
  const Vec3 goal = input.goals->row(i).transpose();
  if ((goal - x).norm() <= input.holdRadius) {  // holds within d_max of its goal
    next.row(i) = holdPosition(input, i, x, goal).transpose();
    state.previousDirection_.row(i).setZero();
    state.escapeRemaining_[slot] = 0;
    state.clearRecent(slot);
    return;
  }
  FieldAccumulator accumulator(params, x, goal);
  if (n > 1) {
    state.neighbours_.forEachNeighbour(
        i, [&](Index, double dx, double dy, double dz, double d2) { accumulator.addUavDelta(Vec3(dx, dy, dz), d2); });
  }
  obstacles.forEachNear(x, params.d0Obstacle, [&](const Obstacle& o) { accumulator.addObstacle(o); });
  if (params.jammerTerms) {
    state.forEachJammerNear(jammers, x, params.d0Jammer,
                            [&](Index m) { accumulator.addJammer(jammers.row(m).transpose()); });
  }
  const Field& field = accumulator.field();
  Vec3 force = field.total();  // eq. (13)
  if (escapeEnabled_) force = balanceAndEscape(i, x, goal, field, force, input, params, state);

  const double norm = force.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) {  // no direction (an exact balance with no escape): park
    next.row(i) = x.transpose();
    return;
  }
  Vec3 direction = force / norm;
  const Vec3 previous = state.previousDirection_.row(i).transpose();
  if (jitterRule_ && previous.squaredNorm() > 0.0) {
    const double c = previous.dot(direction);                    // cos of the turning angle (eq. 13)
    if (c <= 0.0) direction = halfTurn(previous, direction, c);  // turn >= 90 deg: half of it (eq. 16)
  }
  next.row(i) = (x + input.stepLength * direction).transpose();  // eq. (14)
  state.previousDirection_.row(i) = direction.transpose();
  state.pushRecent(slot, x);
}

Vec3 ApfPlanner::balanceAndEscape(Index i, const Vec3& x, const Vec3& goal, const Field& field, const Vec3& force,
                                  const PlanningInput& input, const FieldParams& params, ApfState& state) const {
  const auto slot = static_cast<std::size_t>(i);
  // Balance point: the forces cancel, or no net progress over the last W moving steps.
  bool balance = force.norm() <= balanceEpsilon_ * field.attraction.norm();
  if (!balance && state.recentFull(slot)) {
    const Vec3& oldest = state.oldestRecent(slot);
    const double progress = progressByGoal_ ? (goal - oldest).norm() - field.goalDistance : (x - oldest).norm();
    balance = progress < input.stepLength;
  }

  int& remaining = state.escapeRemaining_[slot];
  int& taken = state.escapeTaken_[slot];
  const Vec3 nGoal = field.nGoal;
  // escape_leave: clear: an escape does not end while a building blocks the way on.
  const auto blocked = [&] {
    return leaveWhenClear_ && taken < escapeMaxSteps_ && wayBlocked(x, field, input, params);
  };
  if (remaining > 0) {
    const Vec3 e = escape_ == config::EscapeRule::kPaper ? nGoal : Vec3(state.escapeDirection_.row(i).transpose());
    if (!balance && force.dot(e) > 0.0 && !blocked()) remaining = 0;  // the field itself now carries the UAV on
  }
  if (remaining == 0 && balance) startEscape(i, field, state);
  if (remaining == 0) return force;
  --remaining;
  ++taken;
  if (remaining == 0 && blocked()) remaining = 1;
  // A long escape fills the balance window with its own sideways steps; the
  // field's progress is judged afresh once it ends.
  if (remaining == 0 && leaveWhenClear_) state.clearRecent(slot);

  // F_ext (eq. 15): 1/2 k_ext times the product of the non-zero B sums.
  double product = 1.0;
  for (double sum : {field.sumBUav, field.sumBObstacle, field.sumBJammer}) {
    if (sum > 0.0) product *= sum;
  }
  double magnitude = 0.5 * kExt_ * product;
  if (!std::isfinite(magnitude)) magnitude = 1.0;                       // only the direction moves the UAV (eq. 14)
  if (escape_ == config::EscapeRule::kPaper) return magnitude * nGoal;  // along n_im, literally
  Vec3 e = state.escapeDirection_.row(i).transpose();
  if (slide_) e = slide(i, x, e, nGoal, input, params, state);
  return magnitude * e;
}

void ApfPlanner::startEscape(Index i, const Field& field, ApfState& state) const {
  const auto slot = static_cast<std::size_t>(i);
  ++state.balanceEvents_[slot];
  state.clearRecent(slot);
  state.escapeRemaining_[slot] = escapeSteps_;
  state.escapeTaken_[slot] = 0;
  if (escape_ != config::EscapeRule::kTangent) return;
  // Perpendicular to n_im, on the side the repulsion already pushes to;
  // when the repulsion is collinear with n_im, a deterministic side.
  const Vec3 nGoal = field.nGoal;
  const Vec3 repulsion = field.repulsion();
  const Vec3 across = repulsion - repulsion.dot(nGoal) * nGoal;
  const Vec3 e = across.norm() > 1e-6 * repulsion.norm() && across.norm() > 0.0 ? Vec3(across.normalized())
                                                                                : deterministicPerpendicular(nGoal);
  state.escapeDirection_.row(i) = e.transpose();
}

// A building lies on the way towards the goal within its influence distance
// (plus a step): going on along n_im would stop at it again.
bool ApfPlanner::wayBlocked(const Vec3& x, const Field& field, const PlanningInput& input,
                            const FieldParams& params) const {
  if (input.obstacles == nullptr) return false;
  const Vec3 ahead = x + std::min(field.goalDistance, params.d0Obstacle + input.stepLength) * field.nGoal;
  bool blocked = false;
  input.obstacles->forEachNear(x.cwiseMin(ahead), x.cwiseMax(ahead), 0.0, [&](const Obstacle& o) {
    if (!blocked) blocked = o.intersectsSegment(x, ahead);
  });
  return blocked;
}

Vec3 ApfPlanner::slide(Index i, const Vec3& x, const Vec3& direction, const Vec3& nGoal, const PlanningInput& input,
                       const FieldParams& params, const ApfState& state) const {
  // Remove the component of the escape direction that points into any source
  // within its influence distance (two passes: a later projection can undo an
  // earlier one at a concave corner). With obstacles last, a projection out of
  // a UAV or a jammer can never turn the escape back into a wall. When
  // nothing is left, back away.
  Vec3 e = direction;
  Vec3 backAway = Vec3::Zero();
  const auto project = [&](const Vec3& away, int pass) {
    const double into = e.dot(away);
    if (into < 0.0) e -= into * away;
    if (pass == 0) backAway += away;
  };
  const auto obstacles = [&](int pass) {
    if (input.obstacles == nullptr) return;
    input.obstacles->forEachNear(x, params.d0Obstacle, [&](const Obstacle& o) {
      if (o.squaredDistance(x) > params.d0Obstacle * params.d0Obstacle) return;
      project(o.proximity(x, -nGoal).away, pass);
    });
  };
  const auto jammersAndUavs = [&](int pass) {
    if (params.jammerTerms && input.jammers != nullptr) {
      state.forEachJammerNear(*input.jammers, x, params.d0Jammer, [&](Index m) {
        const Vec3 delta = x - input.jammers->row(m).transpose();
        const double d = delta.norm();
        if (d > params.d0Jammer || d == 0.0) return;
        project(delta / d, pass);
      });
    }
    if (input.uavs->rows() > 1) {
      state.neighbours_.forEachNeighbour(i, [&](Index, double dx, double dy, double dz, double d2) {
        if (d2 > 0.0) project(Vec3(dx, dy, dz) / std::sqrt(d2), pass);
      });
    }
  };
  for (int pass = 0; pass < 2; ++pass) {
    if (slideOrder_ == config::SlideOrder::kAsFound) {
      obstacles(pass);
      jammersAndUavs(pass);
    } else {
      jammersAndUavs(pass);
      obstacles(pass);
    }
  }
  if (e.norm() > 1e-6) return e.normalized();
  if (backAway.norm() > 1e-12) return backAway.normalized();
  return -nGoal;
}

}  // namespace swarmtrack::planning
