#include "swarmtrack/engine/engine.hpp"

#include "swarmtrack/channel/mean_field.hpp"
#include "swarmtrack/engine/gain_adaptation.hpp"
#include "swarmtrack/power/energy.hpp"
#include "swarmtrack/world/collisions.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace swarmtrack {

Engine::Engine(Scenario scenario)
    : scenario_(std::move(scenario)),
      clusterer_(makeClusterer(scenario_.config.association)),
      planner_(makePlanner(scenario_.config.planning)) {}

namespace {

// Everything that changes during one run.
struct RunState {
  WorldState world;
  Association association;
  std::vector<int> channel;             // channel label per UAV
  std::vector<double> power;            // p_i this step
  std::vector<double> interferenceUav;  // last measured I^U per link
  std::vector<double> jamming;          // last measured I^J per link
  Points estimates;                     // each UAV's knowledge of its target's position
  std::unique_ptr<PlannerState> state;
  PlannerGains gains;
  LinkState links;
};

// Each UAV's target position; `goals` keeps its storage between calls.
void goalsOf(const Association& association, const Points& targets, Points& goals) {
  goals.resize(static_cast<Eigen::Index>(association.targetOfUav.size()), 3);
  for (std::size_t i = 0; i < association.targetOfUav.size(); ++i) {
    goals.row(static_cast<Eigen::Index>(i)) = targets.row(association.targetOfUav[i]);
  }
}

// The slot as the prediction flew it. Under perfect information and without a
// re-association the execution flies exactly this path (same inputs, the same
// planner, a copy of the same stream), so it takes these moves and receivers
// instead of computing them twice.
struct PredictedPath {
  std::vector<Points> uavs;                   // positions before sub-slot y's move, y = 0..Y
  std::vector<Points> goals;                  // the goals of sub-slot y's move
  std::vector<Points> jammers;                // the jammers at sub-slot y's move
  std::vector<std::vector<Index>> receivers;  // nearest receivers before sub-slot y's move
  std::unique_ptr<PlannerState> stateAfter;   // planner state after the Y moves
  Rng rngAfter;                               // planner stream after the Y moves
};

int countSwitches(const std::vector<int>& before, const std::vector<int>& after) {
  int switches = 0;
  for (std::size_t i = 0; i < before.size(); ++i) switches += before[i] != after[i] ? 1 : 0;
  return switches;
}

}  // namespace

RunResult Engine::run(const RunOptions& options) const {
  const auto wallStart = std::chrono::steady_clock::now();
  const auto& cfg = scenario_.config;
  const int n = cfg.world.uavs;
  const int subslots = cfg.time.subslots;
  const int maxSteps = cfg.time.max_steps;
  const double dt = cfg.time.stepDuration();
  const bool staleInfo = cfg.engine.info == config::TargetInfo::kStaleOnOutage;
  const ChannelParams params = ChannelParams::fromConfig(cfg.channel);

  Rng associationRng = Rng::stream(options.seed, options.run, "association");
  Rng plannerRng = Rng::stream(options.seed, options.run, "planner");
  Rng fadingRng = Rng::stream(options.seed, options.run, "fading");
  Rng energyRng = Rng::stream(options.seed, options.run, "energy");
  Rng energyNoiseRng = Rng::stream(options.seed, options.run, "energy-noise");

  RunResult result;
  result.summary.scenario = cfg.name;
  result.summary.seed = options.seed;

  RunState s;
  s.world = makeInitialState(scenario_, options.seed, options.run);
  s.association = associate(*clusterer_, cfg.association, s.world.uavs, s.world.targets, associationRng);
  result.associations.push_back({0, 0, true});
  s.channel = channelLabels(params, s.association.subswarm, static_cast<std::size_t>(n));
  EnergyBook energy(cfg.power, drawEnergyBudgets(static_cast<std::size_t>(n), cfg.power.energy_max, energyRng));
  s.power.assign(static_cast<std::size_t>(n), 0.0);
  goalsOf(s.association, s.world.targets, s.estimates);
  s.state = planner_->initialState(n);
  s.gains = PlannerGains{cfg.planning.k_rep, cfg.planning.k_jam};

  const int channels = params.perSubswarm ? cfg.world.targets : 1;
  std::vector<std::unique_ptr<PowerPolicy>> policies;
  for (int c = 0; c < channels; ++c) policies.push_back(makePowerPolicy(cfg.power, cfg.channel));

  ChannelModel channelModel(params);
  // Before anyone transmits, a UAV measures only jamming.
  channelModel.evaluate(s.world.uavs, s.world.jammers, s.power, s.channel, fadingRng, s.links);
  s.interferenceUav = s.links.interferenceUav;
  s.jamming = s.links.jamming;
  CellList collisionCells;

  PlanningInput input;
  input.obstacles = &scenario_.obstacles;
  input.stepLength = cfg.world.step_length;
  input.holdRadius = cfg.world.d_max;
  Points next;
  Points goals;
  Points truth;                         // each UAV's true target position this step
  std::vector<unsigned char> received;  // stale_on_outage: received a packet this step

  auto recordTrajectory = [&](int step) {
    if (!options.recordTrajectories) return;
    for (int i = 0; i < n; ++i) {
      result.trajectories.push_back({step, i, s.world.uavs.row(i).transpose(), s.association.targetOfUav[i]});
    }
    for (Eigen::Index k = 0; k < s.world.targets.rows(); ++k) {
      result.targetTrack.push_back(
          {step, static_cast<int>(k), s.world.targets.row(k).transpose(), static_cast<int>(k)});
    }
  };
  recordTrajectory(0);

  int step = 0;
  int totalSwitches = 0;
  bool completed = false;
  PredictedPath path;
  path.uavs.resize(static_cast<std::size_t>(subslots) + 1);
  path.goals.resize(static_cast<std::size_t>(subslots));
  path.jammers.resize(static_cast<std::size_t>(subslots));
  path.receivers.resize(static_cast<std::size_t>(subslots));
  path.stateAfter = s.state->clone();
  for (int slot = 0; step < maxSteps && !completed; ++slot) {
    energy.beginSlot();

    // (a) predict: dry-run the planner over the slot (targets are deterministic)
    // and collect the representative geometry per channel and sub-slot.
    std::vector<SlotGeometry> geometry(static_cast<std::size_t>(channels));
    for (auto& g : geometry) {
      g.jammers = cfg.world.targets;
      g.stepDuration = dt;
    }
    {
      WorldState ahead = s.world;  // targets advance exactly as the execution advances them
      path.stateAfter->assign(*s.state);
      path.rngAfter = plannerRng;  // a copy: prediction must not shift the run's stream
      PlanningInput predictInput = input;
      predictInput.gains = s.gains;
      path.uavs[0] = s.world.uavs;
      for (int y = 0; y < subslots; ++y) {
        const auto k = static_cast<std::size_t>(y);
        ahead.advanceTargets(dt);
        path.jammers[k] = ahead.jammers;
        findReceivers(path.uavs[k], s.channel, path.receivers[k]);
        for (int c = 0; c < channels; ++c) {
          const MeanFieldGains gains = exactMeanGains(path.uavs[k], ahead.jammers, path.receivers[k], s.channel,
                                                      params.perSubswarm ? c : -1, params);
          auto& g = geometry[static_cast<std::size_t>(c)];
          g.linkGain.push_back(gains.linkGain);
          g.meanGainUav.push_back(gains.meanGainUav);
          g.meanGainJammer.push_back(gains.meanGainJammer);
          g.population = std::max(g.population, gains.population);
        }
        goalsOf(s.association, ahead.targets, path.goals[k]);
        predictInput.uavs = &path.uavs[k];
        predictInput.goals = &path.goals[k];
        predictInput.jammers = &path.jammers[k];
        planner_->step(predictInput, *path.stateAfter, path.uavs[k + 1], path.rngAfter);
      }
    }
    // The execution reuses the predicted moves while its inputs are the
    // predicted ones (same positions, goals, jammers, gains and channels):
    // `followed` moves of this slot are taken from `path`, and s.state and
    // plannerRng stand at the slot start until `leavePath` catches them up.
    bool following = options.reusePrediction;
    int followed = 0;
    auto leavePath = [&] {
      if (!following) return;
      following = false;
      for (int k = 0; k < followed; ++k) {
        const auto kk = static_cast<std::size_t>(k);
        PlanningInput replay = input;
        replay.gains = s.gains;
        replay.uavs = &path.uavs[kk];
        replay.goals = &path.goals[kk];
        replay.jammers = &path.jammers[kk];
        planner_->step(replay, *s.state, next, plannerRng);
      }
    };

    // (b) power: solve each channel's slot.
    std::vector<SlotRecord> slotRecords(static_cast<std::size_t>(channels));
    // A channel with fewer than two UAVs has no link: nothing to solve, its UAVs stay silent.
    std::vector<unsigned char> planned(static_cast<std::size_t>(channels), 0);
    for (int c = 0; c < channels; ++c) {
      std::vector<double> channelEnergies;
      for (int i = 0; i < n; ++i) {
        if (!params.perSubswarm || s.channel[i] == c) channelEnergies.push_back(energy.energies()[i]);
      }
      slotRecords[static_cast<std::size_t>(c)].slot = slot;
      slotRecords[static_cast<std::size_t>(c)].channel = c;
      const auto& channelGeometry = geometry[static_cast<std::size_t>(c)];
      if (channelGeometry.population < 2 ||
          std::any_of(channelGeometry.linkGain.begin(), channelGeometry.linkGain.end(),
                      [](double g) { return !(g > 0.0); })) {
        slotRecords[static_cast<std::size_t>(c)].power.note =
            "no link on this channel: not solved, its UAVs are silent";
        continue;
      }
      planned[static_cast<std::size_t>(c)] = 1;
      slotRecords[static_cast<std::size_t>(c)].power =
          policies[static_cast<std::size_t>(c)]->planSlot(geometry[static_cast<std::size_t>(c)], channelEnergies);
      if (options.onSlotPlanned) {
        options.onSlotPlanned(slot, c, geometry[static_cast<std::size_t>(c)], channelEnergies,
                              slotRecords[static_cast<std::size_t>(c)].power);
      }
    }

    // (c) execute the slot step by step in the SPEC §1 order.
    double slotInterferenceUav = 0.0;
    double slotJamming = 0.0;
    int slotSteps = 0;
    for (int y = 0; y < subslots && step < maxSteps && !completed; ++y) {
      ++step;
      StepRecord record;
      record.step = step;
      record.time = step * dt;
      record.kRep = s.gains.kRep;
      record.kJam = s.gains.kJam;

      // 1. targets and jammers move
      s.world.advanceTargets(dt);

      // 2. powers from each UAV's own link and last measured interference, then SINR
      if (following) {
        s.links.receiver = path.receivers[static_cast<std::size_t>(y)];
      } else {
        findReceivers(s.world.uavs, s.channel, s.links.receiver);
      }
      for (int i = 0; i < n; ++i) {
        const Index j = s.links.receiver[i];
        if (j == kNoIndex) {
          s.power[i] = 0.0;
          continue;
        }
        const double ownGain =
            params.nakagamiOmega *
            pathGainFromSquared((s.world.uavs.row(i) - s.world.uavs.row(j)).squaredNorm(), params.alpha, params.dRef);
        const auto channelIndex = static_cast<std::size_t>(params.perSubswarm ? s.channel[i] : 0);
        if (planned[channelIndex] == 0) {  // e.g. moved by a re-association onto a channel not solved this slot
          s.power[i] = 0.0;
          continue;
        }
        const auto& policy = *policies[channelIndex];
        s.power[i] = policy.powerFromComponents(y, energy.energies()[i], ownGain, s.interferenceUav[i], s.jamming[i]);
      }
      channelModel.evaluateWithReceivers(s.world.uavs, s.world.jammers, s.power, s.channel, fadingRng, s.links);
      s.interferenceUav = s.links.interferenceUav;
      s.jamming = s.links.jamming;
      record.channel = summarize(s.links, params.sinrThreshold);

      // 3. knowledge refresh
      goalsOf(s.association, s.world.targets, truth);
      if (!staleInfo) {
        s.estimates = truth;
      } else {
        const double senseRadius2 = cfg.engine.sense_radius * cfg.engine.sense_radius;
        received.assign(static_cast<std::size_t>(n), 0);
        for (int i = 0; i < n; ++i) {
          const Index j = s.links.receiver[i];
          if (j != kNoIndex && s.power[i] > 0.0 && s.links.sinr[i] >= params.sinrThreshold) received[j] = 1;
        }
        for (int i = 0; i < n; ++i) {
          const bool senses = (s.world.uavs.row(i) - truth.row(i)).squaredNorm() <= senseRadius2;
          if (senses || received[i] != 0) s.estimates.row(i) = truth.row(i);
        }
      }

      // 4. energies
      energy.step(s.power, dt, energyNoiseRng);
      double powerSum = 0.0;
      double energySum = 0.0;
      for (int i = 0; i < n; ++i) {
        powerSum += s.power[i];
        energySum += energy.energies()[i];
      }
      record.meanPower = powerSum / n;
      record.meanEnergy = energySum / n;

      // 5. plan and move UAVs
      const auto k = static_cast<std::size_t>(y);
      if (following && s.estimates == path.goals[k] && s.world.jammers == path.jammers[k]) {
        s.world.uavs = path.uavs[k + 1];
        ++followed;
        ++result.reusedMoves;
      } else {
        leavePath();
        input.uavs = &s.world.uavs;
        input.goals = &s.estimates;
        input.jammers = &s.world.jammers;
        input.gains = s.gains;
        planner_->step(input, *s.state, next, plannerRng);
        s.world.uavs = next;
      }
      const CollisionCounts collisions =
          countCollisions(s.world.uavs, scenario_.obstacles, s.world.jammers, cfg.world.r_collide, collisionCells);
      record.collisionsUavUav = collisions.uavUav;
      record.collisionsUavObstacle = collisions.uavObstacle;
      record.collisionsUavJammer = collisions.uavJammer;

      // 6. association trigger
      if (reassociationNeeded(s.association, cfg.association, s.world.uavs, s.world.targets)) {
        leavePath();  // channels and goals change: the rest of the slot is planned live
        Association fresh = associate(*clusterer_, cfg.association, s.world.uavs, s.world.targets, associationRng);
        record.reassociated = 1;
        record.switches = countSwitches(s.association.targetOfUav, fresh.targetOfUav);
        totalSwitches += record.switches;
        // A UAV given a new target learns where it is with the new assignment.
        for (int i = 0; i < n; ++i) {
          if (fresh.targetOfUav[i] != s.association.targetOfUav[i]) {
            s.estimates.row(i) = s.world.targets.row(fresh.targetOfUav[i]);
          }
        }
        s.association = std::move(fresh);
        s.channel = channelLabels(params, s.association.subswarm, static_cast<std::size_t>(n));
        ++result.summary.reassociations;
        result.associations.push_back({step, record.switches, false});
      }

      // 7. completion check: every UAV within d_max of its (true) target
      if (record.reassociated != 0) goalsOf(s.association, s.world.targets, truth);  // targets changed
      double distanceSum = 0.0;
      int within = 0;
      for (int i = 0; i < n; ++i) {
        const double d = (s.world.uavs.row(i) - truth.row(i)).norm();
        distanceSum += d;
        within += d <= cfg.world.d_max ? 1 : 0;
      }
      record.meanTargetDistance = distanceSum / n;
      record.withinReach = static_cast<double>(within) / n;
      if (within == n) {
        completed = true;
        result.summary.completionStep = step;
      }

      slotInterferenceUav += record.channel.meanInterferenceUav;
      slotJamming += record.channel.meanJamming;
      ++slotSteps;
      result.summary.collisionsUavUav += record.collisionsUavUav;
      result.summary.collisionsUavObstacle += record.collisionsUavObstacle;
      result.summary.collisionsUavJammer += record.collisionsUavJammer;
      result.steps.push_back(record);
      if (step % cfg.engine.trajectory_decimation == 0 || completed || step == maxSteps) recordTrajectory(step);
    }

    // The whole slot flew the predicted path: the planner state is the
    // prediction's. (A slot cut short by completion or max_steps ends the
    // run, so its planner state is never used again and is not caught up.)
    if (following && followed == subslots) {
      std::swap(s.state, path.stateAfter);
      plannerRng = path.rngAfter;
    }

    // (d) adapt k_rep, k_jam from the slot's average interference (eqs. 31-33).
    const double averageUav = slotSteps > 0 ? slotInterferenceUav / slotSteps : 0.0;
    const double averageJam = slotSteps > 0 ? slotJamming / slotSteps : 0.0;
    if (cfg.engine.adapt_gains) s.gains = adaptGains(s.gains, averageUav, averageJam, cfg.engine);
    for (auto& record : slotRecords) {
      record.meanInterferenceUav = averageUav;
      record.meanJamming = averageJam;
      record.kRepNext = s.gains.kRep;
      record.kJamNext = s.gains.kJam;
      result.slots.push_back(record);
    }
    if (options.progress) options.progress(step, maxSteps);
  }

  auto& summary = result.summary;
  summary.completed = completed;
  summary.steps = step;
  if (!completed) summary.completionStep = maxSteps;
  summary.averageSwitches = static_cast<double>(totalSwitches) / n;
  double interference = 0.0;
  double jamming = 0.0;
  double sinrDb = 0.0;
  int sinrSteps = 0;  // steps with at least one transmitting link (SINR is undefined otherwise)
  double outage = 0.0;
  for (const auto& record : result.steps) {
    interference += record.channel.meanInterference;
    jamming += record.channel.meanJamming;
    if (record.channel.transmitting > 0) {
      sinrDb += record.channel.meanSinrDb;
      ++sinrSteps;
    }
    outage += record.channel.outageFraction;
  }
  const double count = static_cast<double>(std::max<std::size_t>(result.steps.size(), 1));
  summary.meanInterference = interference / count;
  summary.meanInterferenceDbm = wattsToDbm(summary.meanInterference);
  summary.meanJamming = jamming / count;
  summary.meanJammingDbm = wattsToDbm(summary.meanJamming);
  summary.meanSinrDb = sinrSteps > 0 ? sinrDb / sinrSteps : 0.0;
  summary.meanOutage = outage / count;
  summary.finalKRep = s.gains.kRep;
  summary.finalKJam = s.gains.kJam;
  summary.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  return result;
}

}  // namespace swarmtrack
