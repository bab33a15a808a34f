// The dynamic collaboration engine (SPEC §6, Algorithm 4): the initial
// association, then slot after slot (slot_runner.cpp) until completion or
// max_steps, then the run's summary.
#include "swarmtrack/engine/engine.hpp"

#include "prediction_cache.hpp"
#include "run_state.hpp"
#include "slot_runner.hpp"

#include "swarmtrack/core/streams.hpp"
#include "swarmtrack/engine/simulation.hpp"

#include <algorithm>

namespace swarmtrack {

using engine_detail::EngineSettings;
using engine_detail::RunContext;
using engine_detail::RunStreams;

namespace {

// A user variant of the config's name (`variants` may be null), else the registry's.
template <class T, class Factories, class Config, class Make>
std::unique_ptr<T> userOrBuiltIn(const UserVariants* variants, Factories UserVariants::*family, const std::string& name,
                                 const Config& config, Make make) {
  if (variants != nullptr) {
    const auto user = (variants->*family).find(name);
    if (user != (variants->*family).end()) return user->second(config);
  }
  return make(config);
}

}  // namespace

// `variants` is read before it is moved into variants_ (members initialise in declaration order).
Engine::Engine(Scenario scenario, std::shared_ptr<const UserVariants> variants)
    : scenario_(std::move(scenario)),
      clusterer_(userOrBuiltIn<Clusterer>(variants.get(), &UserVariants::clusterers,
                                          scenario_.config.association.clusterer, scenario_.config.association,
                                          makeClusterer)),
      planner_(userOrBuiltIn<Planner>(variants.get(), &UserVariants::planners, scenario_.config.planning.planner,
                                      scenario_.config.planning, makePlanner)),
      variants_(std::move(variants)) {}

void SlotNotes::add(int slot, int channel, const std::string& note) {
  // Notes repeat from slot to slot: a match among the latest few texts keeps
  // the lookup O(1) however many distinct texts a long run collects.
  constexpr std::size_t kRecent = 16;
  const std::size_t first = texts.size() > kRecent ? texts.size() - kRecent : 0;
  std::size_t text = texts.size();
  for (std::size_t k = texts.size(); k > first; --k) {
    if (texts[k - 1] == note) {
      text = k - 1;
      break;
    }
  }
  if (text == texts.size()) texts.push_back(note);
  entries.push_back({slot, channel, static_cast<int>(text)});
}

config::ExtraChoices UserVariants::choices() const {
  config::ExtraChoices extra;
  for (const auto& entry : powerPolicies) extra["power.policy"].push_back(entry.first);
  for (const auto& entry : planners) extra["planning.planner"].push_back(entry.first);
  for (const auto& entry : clusterers) extra["association.clusterer"].push_back(entry.first);
  return extra;
}

namespace engine_detail {

EngineSettings EngineSettings::from(const Scenario& scenario) {
  const config::ScenarioConfig& cfg = scenario.config;
  EngineSettings s;
  s.uavs = cfg.world.uavs;
  s.subslots = cfg.time.subslots;
  s.maxSteps = cfg.time.max_steps;
  s.stepDuration = cfg.time.stepDuration();
  s.completionRadius = cfg.world.d_max;
  s.collisionRadius = cfg.world.r_collide;
  s.staleInfo = cfg.engine.info == config::TargetInfo::kStaleOnOutage;
  s.senseRadiusSquared = cfg.engine.sense_radius * cfg.engine.sense_radius;
  s.trajectoryDecimation = cfg.engine.trajectory_decimation;
  s.trajectoryUavStride = cfg.engine.trajectory_uav_stride;
  s.predictionStride = cfg.engine.predictionStrideFor(cfg.world.uavs);
  s.adaptGains = cfg.engine.adapt_gains;
  s.channel = ChannelParams::fromConfig(cfg.channel);
  s.channel.meanRepresentative = cfg.power.representative_gain == config::RepresentativeGain::kMean;
  s.channels = channelCount(s.channel, cfg.world.targets);
  s.planning.obstacles = &scenario.obstacles;
  s.planning.stepLength = cfg.world.step_length;
  s.planning.holdRadius = cfg.world.d_max;
  s.planning.hold = cfg.planning.hold;
  s.planning.stepDuration = s.stepDuration;
  s.planning.maxSpeed = cfg.world.v_max;
  s.planning.followRadius = cfg.planning.follow_radius * cfg.world.d_max;
  if (cfg.planning.safety == config::Safety::kProject) {
    s.safety = planning::SafetySettings{cfg.world.r_collide, cfg.planning.safety_clearance, cfg.world.step_length};
  }
  s.initialGains = PlannerGains{cfg.planning.k_rep, cfg.planning.k_jam};
  return s;
}

RunStreams::RunStreams(std::uint64_t seed, std::uint64_t run)
    : association(Rng::stream(seed, run, streams::kAssociation)),
      planner(Rng::stream(seed, run, streams::kPlanner)),
      fading(Rng::stream(seed, run, streams::kFading)),
      energy(Rng::stream(seed, run, streams::kEnergy)),
      energyNoise(Rng::stream(seed, run, streams::kEnergyNoise)) {}

void goalsOf(const Association& association, const Points& targets, Points& goals) {
  const auto n = static_cast<Eigen::Index>(association.targetOfUav.size());
  goals.resize(n, 3);
#pragma omp parallel for schedule(static) if (static_cast <std::size_t>(n) >= kThreadedLoopsFrom)
  for (Eigen::Index i = 0; i < n; ++i) goals.row(i) = targets.row(association.targetOfUav[static_cast<std::size_t>(i)]);
}

namespace {

// `power.policy`: a user variant of that name, else the registry's.
std::unique_ptr<PowerPolicy> makeChannelPolicy(const RunContext& c) {
  const config::ScenarioConfig& cfg = c.scenario.config;
  if (c.variants != nullptr) {
    const auto user = c.variants->powerPolicies.find(cfg.power.policy);
    if (user != c.variants->powerPolicies.end()) return user->second(cfg.power, cfg.channel);
  }
  return makePowerPolicy(cfg.power, cfg.channel);
}

}  // namespace

// Algorithm 4 step 1 and what the first slot needs: the initial association,
// energy budgets, planner state and the jamming measured before anyone transmits.
void startRun(const RunContext& c) {
  const config::ScenarioConfig& cfg = c.scenario.config;
  const auto n = static_cast<std::size_t>(c.settings.uavs);
  RunState& s = c.state;
  s.world = makeInitialState(c.scenario, c.options.seed, c.options.run);
  s.association = associate(c.clusterer, cfg.association, s.world.uavs, s.world.targets, c.streams.association);
  keepAssociation(c, {0, 0, true});
  s.channel = channelLabels(c.settings.channel, s.association.subswarm, n, &s.world.uavs);
  s.energy.emplace(cfg.power, drawEnergyBudgets(n, cfg.power.energy_max, c.streams.energy));
  s.power.assign(n, 0.0);
  goalsOf(s.association, s.world.targets, s.estimates);
  s.planner = c.planner.initialState(c.settings.uavs);
  s.gains = c.settings.initialGains;
  for (int k = 0; k < c.settings.channels; ++k) s.policies.push_back(makeChannelPolicy(c));
  s.channelModel.emplace(c.settings.channel);
  s.channelModel->evaluate(s.world.uavs, s.world.jammers, s.power, s.channel, c.streams.fading, s.links);
  s.interferenceUav = s.links.interferenceUav;
  s.jamming = s.links.jamming;
  engine_detail::recordTrajectory(c, 0);
  engine_detail::reportStep(c);
}

// Run means over the recorded steps (SINR over the steps where some link transmits).
void summarize(const RunState& s, int maxSteps, int uavs, RunResult& result) {
  RunSummary& summary = result.summary;
  summary.completed = s.completed;
  summary.steps = s.step;
  if (!s.completed) summary.completionStep = maxSteps;
  summary.averageSwitches = static_cast<double>(s.totalSwitches) / uavs;
  const RunState::StepTotals& totals = s.stepTotals;  // summed in step order (recordStep)
  const double count = static_cast<double>(std::max<std::size_t>(totals.count, 1));
  summary.meanInterference = totals.interference / count;
  summary.meanInterferenceDbm = wattsToDbm(summary.meanInterference);
  summary.meanJamming = totals.jamming / count;
  summary.meanJammingDbm = wattsToDbm(summary.meanJamming);
  summary.meanSinrDb = totals.sinrSteps > 0 ? totals.sinrDb / totals.sinrSteps : 0.0;
  summary.meanOutage = totals.outage / count;
  summary.finalKRep = s.gains.kRep;
  summary.finalKJam = s.gains.kJam;
}

}  // namespace engine_detail

// The run is a Simulation stepped to the end (simulation.cpp): one code path
// for the CLI and the Python module.
RunResult Engine::run(const RunOptions& options) const { return Simulation(*this, options).finish(); }

}  // namespace swarmtrack
