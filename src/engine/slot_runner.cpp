#include "slot_runner.hpp"
#include "watchdog.hpp"

#include "swarmtrack/channel/gain.hpp"
#include "swarmtrack/channel/mean_field.hpp"
#include "swarmtrack/engine/gain_adaptation.hpp"
#include "swarmtrack/power/slot_geometry.hpp"
#include "swarmtrack/world/collisions.hpp"

#include <algorithm>

namespace swarmtrack::engine_detail {

namespace {

int countSwitches(const std::vector<int>& before, const std::vector<int>& after) {
  int switches = 0;
  for (std::size_t i = 0; i < before.size(); ++i) switches += before[i] != after[i] ? 1 : 0;
  return switches;
}

// A channel with fewer than two UAVs, or a sub-slot without a link, has
// nothing to solve: its UAVs stay silent for the slot.
bool solvable(const SlotGeometry& geometry) {
  return geometry.population >= 2 &&
         std::all_of(geometry.linkGain.begin(), geometry.linkGain.end(), [](double g) { return g > 0.0; });
}

}  // namespace

void recordTrajectory(const RunContext& c, int step) {
  if (!c.options.recordTrajectories) return;
  const RunState& s = c.state;
  RecordSink* sink = c.options.records;
  for (int i = 0; i < c.settings.uavs; i += c.settings.trajectoryUavStride) {
    const TrajectorySample sample{step, i, s.world.uavs.row(i).transpose(), s.association.targetOfUav[i]};
    if (sink != nullptr) {
      sink->trajectory(sample);
    } else {
      c.result.trajectories.push_back(sample);
    }
  }
  for (Eigen::Index k = 0; k < s.world.targets.rows(); ++k) {
    const TrajectorySample sample{step, static_cast<int>(k), s.world.targets.row(k).transpose(), static_cast<int>(k)};
    if (sink != nullptr) {
      sink->target(sample);
    } else {
      c.result.targetTrack.push_back(sample);
    }
  }
}

void keepAssociation(const RunContext& c, const AssociationEvent& event) {
  if (c.options.records != nullptr) {
    c.options.records->association(event);
  } else {
    c.result.associations.push_back(event);
  }
}

void reportStep(const RunContext& c) {
  if (!c.options.onStep) return;
  const RunState& s = c.state;
  StepView view;
  view.step = s.step;
  view.uavs = &s.world.uavs;
  view.targets = &s.world.targets;
  view.jammers = &s.world.jammers;
  view.targetOfUav = &s.association.targetOfUav;
  view.subswarm = &s.association.subswarm;
  view.receiver = &s.links.receiver;
  view.power = &s.power;
  view.sinr = &s.links.sinr;
  view.interference = &s.links.interferenceUav;
  view.energy = &s.energy->energies();
  view.kRep = s.gains.kRep;
  c.options.onStep(view);
}

void SlotRunner::run() {
  begin();
  while (!over()) next();
  end();
}

void SlotRunner::begin() {
  s_.energy->beginSlot();
  const std::vector<SlotGeometry> geometry = predict();
  records_ = planPower(geometry);
}

void SlotRunner::next() { executeStep(y_++, totals_); }

bool SlotRunner::over() const { return y_ >= c_.settings.subslots || s_.step >= c_.settings.maxSteps || s_.completed; }

void SlotRunner::end() {
  c_.cache.finishSlot(s_.planner, c_.streams.planner);
  adaptGains(totals_, records_);
  if (c_.options.progress) c_.options.progress(s_.step, c_.settings.maxSteps);
}

// (a) Targets and jammers move by their models from the UAVs' positions
// before each step, so the prediction (on a copy of the world and its
// models) advances them exactly as the execution will while the predicted
// moves hold; the planner runs on the cache's copies of its state and stream.
std::vector<SlotGeometry> SlotRunner::predict() {
  const EngineSettings& set = c_.settings;
  PredictionCache& cache = c_.cache;
  std::vector<SlotGeometry> geometry(static_cast<std::size_t>(set.channels));
  for (auto& g : geometry) {
    g.jammers = c_.scenario.targetCount();
    g.stepDuration = set.stepDuration;
  }
  WorldState ahead = s_.world;
  goalsOf(s_.association, s_.world.targetVelocities, s_.goalVelocities);
  PlanningInput input = set.planning;
  input.gains = s_.gains;
  input.goalVelocities = &s_.goalVelocities;
  cache.start(s_.world.uavs, *s_.planner, c_.streams.planner, input);
  const int stride = set.predictionStride;
  if (stride > 1) cache.leave(*s_.planner, c_.streams.planner);  // strided: the execution plans every move live
  for (int y = 0; y < set.subslots; ++y) {
    ahead.advanceTargets(set.stepDuration, MotionView{&cache.positionsBefore(y), &s_.association.targetOfUav});
    if (y % stride == 0) cache.jammers(y) = ahead.jammers;
    if (stride > 1) {
      predictStrided(y, stride, ahead, geometry);
      continue;
    }
    predictInputs(y, ahead, geometry);
    ScopedSeconds timer(c_.result.phases.predictPlanner);
    cache.predictMove(y);
  }
  return geometry;
}

// Sub-slot y of a strided prediction (engine.prediction_stride, large N):
// receivers, geometry and one move of `stride` steps every stride-th
// sub-slot; the sub-slots between repeat the last geometry (model.md §2).
void SlotRunner::predictStrided(int y, int stride, const WorldState& ahead, std::vector<SlotGeometry>& geometry) {
  PredictionCache& cache = c_.cache;
  if (y % stride != 0) {
    for (auto& g : geometry) {
      const double link = g.linkGain.back();
      const double uav = g.meanGainUav.back();
      const double jam = g.meanGainJammer.back();
      g.linkGain.push_back(link);
      g.meanGainUav.push_back(uav);
      g.meanGainJammer.push_back(jam);
    }
    cache.holdMove(y);
    return;
  }
  predictInputs(y, ahead, geometry);
  ScopedSeconds timer(c_.result.phases.predictPlanner);
  cache.predictStridedMove(y, stride);
}

// What sub-slot y's predicted move starts from: receivers, the geometry per channel, the goals.
void SlotRunner::predictInputs(int y, const WorldState& ahead, std::vector<SlotGeometry>& geometry) {
  PredictionCache& cache = c_.cache;
  {
    ScopedSeconds timer(c_.result.phases.predictReceivers);
    findReceivers(cache.positionsBefore(y), s_.channel, cache.receivers(y), s_.receiverScratch);
  }
  predictGeometry(y, ahead.jammers, geometry);
  goalsOf(s_.association, ahead.targets, cache.goals(y));
}

// Sub-slot y's representative geometry per channel: mean gains (exact, or from the tree at large N).
void SlotRunner::predictGeometry(int y, const Points& jammers, std::vector<SlotGeometry>& geometry) const {
  const ChannelParams& params = c_.settings.channel;
  ScopedSeconds timer(c_.result.phases.predictGeometry);
  for (int c = 0; c < c_.settings.channels; ++c) {
    if (!s_.meanGainScratch) s_.meanGainScratch.emplace(params);
    const MeanFieldGains gains = meanGains(c_.cache.positionsBefore(y), jammers, c_.cache.receivers(y), s_.channel,
                                           params.perSubswarm ? c : -1, params, *s_.meanGainScratch);
    // N_c is the same in every sub-slot: the labels are fixed while predicting.
    appendSubslot(geometry[static_cast<std::size_t>(c)], gains);
  }
}

// (b) Each channel's policy prepares the slot from its geometry and its
// UAVs' energies at the slot start.
std::vector<SlotRecord> SlotRunner::planPower(const std::vector<SlotGeometry>& geometry) {
  const EngineSettings& set = c_.settings;
  ScopedSeconds timer(c_.result.phases.powerPlan);
  std::vector<SlotRecord> records(static_cast<std::size_t>(set.channels));
  s_.planned.assign(static_cast<std::size_t>(set.channels), 0);
  s_.member.assign(static_cast<std::size_t>(set.uavs), -1);
  s_.memberChannel = s_.channel;
  for (int c = 0; c < set.channels; ++c) {
    const auto k = static_cast<std::size_t>(c);
    std::vector<double> energies;
    for (int i = 0; i < set.uavs; ++i) {
      if (set.channel.perSubswarm && s_.channel[i] != c) continue;
      s_.member[i] = static_cast<int>(energies.size());
      energies.push_back(s_.energy->energies()[i]);
    }
    records[k].slot = slot_;
    records[k].channel = c;
    if (!solvable(geometry[k])) {
      records[k].power.note = "no link on this channel: not solved, its UAVs are silent";
      continue;
    }
    s_.planned[k] = 1;
    records[k].power = s_.policies[k]->planSlot(geometry[k], energies);
    if (c_.options.onSlotPlanned) c_.options.onSlotPlanned(slot_, c, geometry[k], energies, records[k].power);
  }
  return records;
}

// (c) One step in the SPEC §1 order.
void SlotRunner::executeStep(int y, SlotTotals& totals) {
  ++s_.step;
  StepRecord record;
  record.step = s_.step;
  record.time = s_.step * c_.settings.stepDuration;
  record.kRep = s_.gains.kRep;
  record.kJam = s_.gains.kJam;
  PhaseSeconds& t = c_.result.phases;
  {
    ScopedSeconds timer(t.other);
    moveTargets();  // 1. targets and jammers move
  }
  transmit(y, record);  // 2. powers, then SINR
  {
    ScopedSeconds timer(t.other);
    refreshKnowledge();   // 3. what each UAV knows of its target
    spendEnergy(record);  // 4. energies
  }
  moveUavs(y, record);  // 5. plan and move UAVs
  {
    ScopedSeconds timer(t.association);
    reassociateIfNeeded(record);  // 6. association trigger
  }
  {
    ScopedSeconds timer(t.other);
    checkCompletion(record);  // 7. completion check
  }
  injectFault(s_);          // only under SWARMTRACK_INJECT_NAN (the watchdog's tests)
  checkFinite(s_, record);  // the numerical watchdog: no NaN or inf in state or metrics
  ScopedSeconds timer(t.output);
  recordStep(record, totals);
}

void SlotRunner::moveTargets() {
  s_.world.advanceTargets(c_.settings.stepDuration, MotionView{&s_.world.uavs, &s_.association.targetOfUav});
}

// Each UAV's power from its own link and its last measured interference; then
// every link's SINR with this step's fading.
void SlotRunner::transmit(int y, StepRecord& record) {
  {
    ScopedSeconds timer(c_.result.phases.receivers);
    if (c_.cache.following()) {
      s_.links.receiver = c_.cache.predictedReceivers(y);
    } else {
      findReceivers(s_.world.uavs, s_.channel, s_.links.receiver, s_.receiverScratch);
    }
  }
  ScopedSeconds timer(c_.result.phases.channel);
  if (s_.stepOverride != nullptr && s_.stepOverride->powers) {
    s_.power = *s_.stepOverride->powers;
  } else {
    const int n = c_.settings.uavs;
#pragma omp parallel for schedule(static) if (static_cast <std::size_t>(n) >= kThreadedLoopsFrom)
    for (int i = 0; i < n; ++i) s_.power[i] = transmitPower(i, y);  // each UAV's own value
  }
  s_.channelModel->evaluateWithReceivers(s_.world.uavs, s_.world.jammers, s_.power, s_.channel, c_.streams.fading,
                                         s_.links);
  s_.interferenceUav = s_.links.interferenceUav;
  s_.jamming = s_.links.jamming;
  record.channel = summarize(s_.links, c_.settings.channel.sinrThreshold);
}

double SlotRunner::transmitPower(int i, int y) const {
  const Index j = s_.links.receiver[i];
  if (j == kNoIndex) return 0.0;
  const ChannelParams& params = c_.settings.channel;
  const auto channel = static_cast<std::size_t>(params.perSubswarm ? s_.channel[i] : 0);
  // e.g. moved by a re-association onto a channel not solved this slot
  if (s_.planned[channel] == 0) return 0.0;
  const double ownGain =
      params.nakagamiOmega *
      pathGainFromSquared((s_.world.uavs.row(i) - s_.world.uavs.row(j)).squaredNorm(), params.alpha, params.dRef);
  const int member = !params.perSubswarm || s_.channel[i] == s_.memberChannel[i] ? s_.member[i] : -1;
  return s_.policies[channel]->transmitPowerOf(member, y, s_.energy->energies()[i], ownGain, s_.interferenceUav[i],
                                               s_.jamming[i]);
}

// Perfect information: every UAV knows its target. stale_on_outage: a UAV
// learns it by sensing it or by receiving a packet (SPEC §6, Information).
void SlotRunner::refreshKnowledge() {
  goalsOf(s_.association, s_.world.targets, s_.truth);
  goalsOf(s_.association, s_.world.targetVelocities, s_.goalVelocities);
  if (!c_.settings.staleInfo) {
    s_.estimates = s_.truth;
    return;
  }
  const int n = c_.settings.uavs;
  s_.received.assign(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    const Index j = s_.links.receiver[i];
    if (j != kNoIndex && s_.power[i] > 0.0 && s_.links.sinr[i] >= c_.settings.channel.sinrThreshold) {
      s_.received[j] = 1;
    }
  }
  for (int i = 0; i < n; ++i) {
    const bool senses = (s_.world.uavs.row(i) - s_.truth.row(i)).squaredNorm() <= c_.settings.senseRadiusSquared;
    if (senses || s_.received[i] != 0) s_.estimates.row(i) = s_.truth.row(i);
  }
}

void SlotRunner::spendEnergy(StepRecord& record) {
  s_.energy->step(s_.power, c_.settings.stepDuration, c_.streams.energyNoise);
  double powerSum = 0.0;
  double energySum = 0.0;
  for (int i = 0; i < c_.settings.uavs; ++i) {
    powerSum += s_.power[i];
    energySum += s_.energy->energies()[i];
  }
  record.meanPower = powerSum / c_.settings.uavs;
  record.meanEnergy = energySum / c_.settings.uavs;
}

// The predicted move when its inputs are the predicted ones, else a live one.
void SlotRunner::moveUavs(int y, StepRecord& record) {
  if (s_.stepOverride != nullptr && s_.stepOverride->moves) {
    c_.cache.leave(*s_.planner, c_.streams.planner);
    s_.world.uavs = *s_.stepOverride->moves;
  } else if (c_.cache.matches(y, s_.estimates, s_.world.jammers, s_.goalVelocities)) {
    s_.world.uavs = c_.cache.predictedPositionsAfter(y);
    record.safetyChanges = c_.cache.predictedSafetyChanges(y);
    c_.cache.take();
    ++c_.result.reusedMoves;
  } else {
    ScopedSeconds timer(c_.result.phases.planning);
    c_.cache.leave(*s_.planner, c_.streams.planner);
    record.safetyChanges = planLive(s_.estimates);
  }
  ScopedSeconds timer(c_.result.phases.collisions);
  const CollisionCounts collisions = countCollisions(s_.world.uavs, c_.scenario.obstacles, s_.world.jammers,
                                                     c_.settings.collisionRadius, s_.collisionCells);
  record.collisionsUavUav = collisions.uavUav;
  record.collisionsUavObstacle = collisions.uavObstacle;
  record.collisionsUavJammer = collisions.uavJammer;
}

int SlotRunner::planLive(const Points& goals) {
  PlanningInput input = c_.settings.planning;
  input.uavs = &s_.world.uavs;
  input.goals = &goals;
  input.jammers = &s_.world.jammers;
  input.gains = s_.gains;
  input.goalVelocities = &s_.goalVelocities;
  const int changes =
      planMove(c_.planner, c_.settings.safety, input, *s_.planner, c_.streams.planner, s_.next, s_.safetyScratch);
  s_.world.uavs = s_.next;
  return changes;
}

void SlotRunner::reassociateIfNeeded(StepRecord& record) {
  const config::AssociationConfig& config = c_.scenario.config.association;
  if (!reassociationDue(config, s_.world.uavs.rows(), s_.step)) return;
  if (!reassociationNeeded(s_.association, config, s_.world.uavs, s_.world.targets)) return;
  c_.cache.leave(*s_.planner, c_.streams.planner);  // channels and goals change: the rest of the slot is planned live
  Association fresh =
      refreshAssociation(s_.association, c_.clusterer, config, s_.world.uavs, s_.world.targets, c_.streams.association);
  record.reassociated = 1;
  record.switches = countSwitches(s_.association.targetOfUav, fresh.targetOfUav);
  s_.totalSwitches += record.switches;
  // A UAV given a new target learns where it is with the new assignment.
  for (int i = 0; i < c_.settings.uavs; ++i) {
    if (fresh.targetOfUav[i] != s_.association.targetOfUav[i]) {
      s_.estimates.row(i) = s_.world.targets.row(fresh.targetOfUav[i]);
    }
  }
  s_.association = std::move(fresh);
  s_.channel = channelLabels(c_.settings.channel, s_.association.subswarm, static_cast<std::size_t>(c_.settings.uavs),
                             &s_.world.uavs);
  ++c_.result.summary.reassociations;
  keepAssociation(c_, {s_.step, record.switches, false});
}

// Every UAV within d_max of its (true) target.
void SlotRunner::checkCompletion(StepRecord& record) {
  if (record.reassociated != 0) goalsOf(s_.association, s_.world.targets, s_.truth);  // targets changed
  const int n = c_.settings.uavs;
  double distanceSum = 0.0;
  int within = 0;
  for (int i = 0; i < n; ++i) {
    const double d = (s_.world.uavs.row(i) - s_.truth.row(i)).norm();
    distanceSum += d;
    within += d <= c_.settings.completionRadius ? 1 : 0;
  }
  record.meanTargetDistance = distanceSum / n;
  record.withinReach = static_cast<double>(within) / n;
  if (within == n) {
    s_.completed = true;
    c_.result.summary.completionStep = s_.step;
  }
}

void SlotRunner::recordStep(const StepRecord& record, SlotTotals& totals) {
  totals.interferenceUav += record.channel.meanInterferenceUav;
  totals.jamming += record.channel.meanJamming;
  ++totals.steps;
  RunSummary& summary = c_.result.summary;
  summary.collisionsUavUav += record.collisionsUavUav;
  summary.collisionsUavObstacle += record.collisionsUavObstacle;
  summary.collisionsUavJammer += record.collisionsUavJammer;
  summary.safetyChanges += record.safetyChanges;
  RunState::StepTotals& run = s_.stepTotals;  // the summary's sums, in step order
  run.interference += record.channel.meanInterference;
  run.jamming += record.channel.meanJamming;
  if (record.channel.transmitting > 0) {
    run.sinrDb += record.channel.meanSinrDb;
    ++run.sinrSteps;
  }
  run.outage += record.channel.outageFraction;
  ++run.count;
  if (c_.options.records != nullptr) {
    c_.options.records->step(record);
  } else {
    c_.result.steps.push_back(record);
  }
  const int step = s_.step;
  if (step % c_.settings.trajectoryDecimation == 0 || s_.completed || step == c_.settings.maxSteps) {
    recordTrajectory(c_, step);
  }
  reportStep(c_);
}

// (d) k_rep, k_jam for the next slot from the slot's average interference (eqs. 31-33).
void SlotRunner::adaptGains(const SlotTotals& totals, std::vector<SlotRecord>& records) {
  const double averageUav = totals.steps > 0 ? totals.interferenceUav / totals.steps : 0.0;
  const double averageJam = totals.steps > 0 ? totals.jamming / totals.steps : 0.0;
  if (c_.settings.adaptGains) {
    s_.gains = swarmtrack::adaptGains(s_.gains, averageUav, averageJam, c_.scenario.config.engine);
  }
  std::vector<SlotRecord>& kept = c_.result.slots;
  if (c_.options.records != nullptr) kept.clear();  // streamed: only this slot's records stay (slotReports)
  for (auto& record : records) {
    record.meanInterferenceUav = averageUav;
    record.meanJamming = averageJam;
    record.kRepNext = s_.gains.kRep;
    record.kJamNext = s_.gains.kJam;
    if (c_.options.records != nullptr) c_.options.records->slot(record);
    if (!record.power.note.empty()) c_.result.notes.add(record.slot, record.channel, record.power.note);
    kept.push_back(record);
  }
}

}  // namespace swarmtrack::engine_detail
