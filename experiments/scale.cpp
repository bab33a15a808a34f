#include "scale.hpp"

#include "process.hpp"

#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/core/config/archive.hpp"
#include "swarmtrack/core/distributions.hpp"
#include "swarmtrack/engine/memory.hpp"
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/io/output.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

namespace swarmtrack::experiments::scale {

namespace {

config::ScenarioConfig scenarioFor(const Options& options, int uavs, int steps) {
  config::ScenarioConfig cfg = config::loadScenario(options.scenario);
  cfg.world.uavs = uavs;
  cfg.time.max_steps = steps;
  cfg.name = "scale-" + std::to_string(uavs);
  return cfg;
}

double peakRss() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) * 1024.0;
}

Timing timeSteps(const Options& options, int uavs, int threads) {
  omp_set_num_threads(threads);
  const config::ScenarioConfig cfg = scenarioFor(options, uavs, options.steps);
  const Engine engine{Scenario(cfg)};
  RunOptions run;
  run.seed = options.seed;
  const RunResult result = engine.run(run);
  Timing t;
  t.uavs = uavs;
  t.threads = threads;
  t.steps = result.summary.steps;
  t.phases = result.phases;
  // A slot's prediction and MFG solve serve its sub-slots: amortised over
  // them even when fewer steps run (a run that completes: over its steps).
  const int slots = (std::max(1, t.steps) + cfg.time.subslots - 1) / cfg.time.subslots;
  t.slotSteps = result.summary.completed ? std::max(1, t.steps) : slots * cfg.time.subslots;
  const double slotStart = slotStartSeconds(result.phases);
  const double live = result.summary.wallSeconds - result.phases.start - slotStart;
  t.stepSeconds = live / std::max(1, t.steps) + slotStart / t.slotSteps;
  t.peakRssBytes = peakRss();
  t.estimateBytesPerUav = estimateRunMemory(engine.scenario().config).bytesPerUav;
  std::cout << "scale: N = " << uavs << ", " << threads << " thread(s): " << formatSignificant(t.stepSeconds * 1e3)
            << " ms/step, peak RSS " << formatSignificant(t.peakRssBytes / 1e6) << " MB" << std::endl;
  return t;
}

}  // namespace

double slotStartSeconds(const PhaseSeconds& p) {
  return p.predictPlanner + p.predictReceivers + p.predictGeometry + p.powerPlan;
}

namespace {

// Slope of log(step time) against log(N) over 10^4 <= N <= 10^6 (least squares).
double fitExponent(const std::vector<Timing>& timings, int threads) {
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  int count = 0;
  for (const Timing& t : timings) {
    if (t.threads != threads || t.uavs < 10000 || t.uavs > 1000000) continue;
    const double x = std::log(t.uavs), y = std::log(t.stepSeconds);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
    ++count;
  }
  if (count < 2) return 0.0;
  return (count * sxy - sx * sy) / (count * sxx - sx * sx);
}

// The geometry the accuracy is measured on: the scenario's initial world,
// powers uniform in [0, p_max] from their own stream.
struct Geometry {
  Points uavs, jammers;
  std::vector<double> power;
  std::vector<int> channel;
  std::vector<Index> receiver;
};

Geometry geometryFor(const Options& options, int uavs) {
  const Scenario scenario(scenarioFor(options, uavs, 1));
  const WorldState world = makeInitialState(scenario, options.seed, 0);
  Geometry g{world.uavs, world.jammers, {}, std::vector<int>(static_cast<std::size_t>(uavs), 0), {}};
  Rng rng = Rng::stream(options.seed, 0, "scale-powers");
  g.power.resize(static_cast<std::size_t>(uavs));
  for (double& p : g.power) p = rng.uniform(0.0, scenario.config.channel.p_max);
  findReceivers(g.uavs, g.channel, g.receiver);
  return g;
}

// Exact I^U and I^J at link i's receiver, by a direct sum (h = Omega, or a
// Nakagami draw per pair from the receiver's own stream).
struct ExactLink {
  double uav = 0.0, jam = 0.0, signal = 0.0;
};

ExactLink exactLink(const Geometry& g, std::size_t i, const ChannelParams& p, const GammaSampler* fading, Rng& rng) {
  const auto j = static_cast<Eigen::Index>(g.receiver[i]);
  ExactLink out;
  const auto draw = [&] { return fading == nullptr ? p.nakagamiOmega : (*fading)(rng); };
  for (Eigen::Index k = 0; k < g.uavs.rows(); ++k) {
    if (k == j) continue;
    const double term = g.power[static_cast<std::size_t>(k)] * draw() *
                        pathGainFromSquared((g.uavs.row(k) - g.uavs.row(j)).squaredNorm(), p.alpha, p.dRef);
    (static_cast<std::size_t>(k) == i ? out.signal : out.uav) += term;
  }
  for (Eigen::Index k = 0; k < g.jammers.rows(); ++k) {
    out.jam +=
        p.jammerPower * draw() * pathGainFromSquared((g.jammers.row(k) - g.uavs.row(j)).squaredNorm(), p.alpha, p.dRef);
  }
  return out;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1))];
}

LinkState treeLinks(const Geometry& g, const ChannelParams& p, std::uint64_t seed, double& seconds) {
  ChannelModel model(p);
  LinkState links;
  links.resize(g.power.size());
  links.receiver = g.receiver;
  Rng rng = Rng::stream(seed, 0, "scale-fading");
  const auto start = std::chrono::steady_clock::now();
  model.evaluateWithReceivers(g.uavs, g.jammers, g.power, g.channel, rng, links);
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return links;
}

// The links compared: all up to accuracyLimit, else evenly strided ones.
std::vector<std::size_t> sampledLinks(const Options& options, std::size_t n) {
  std::vector<std::size_t> links;
  const std::size_t count = n <= static_cast<std::size_t>(options.accuracyLimit)
                                ? n
                                : std::min<std::size_t>(n, static_cast<std::size_t>(options.accuracySamples));
  for (std::size_t k = 0; k < count; ++k) links.push_back(k * n / count);
  return links;
}

// The exact reference of the compared links, without and with fading.
struct Reference {
  std::vector<std::size_t> links;
  std::vector<ExactLink> plain, faded;
};

Reference reference(const Options& options, const Geometry& g, const ChannelParams& p) {
  Reference r;
  ChannelParams plain = p;
  plain.fading = false;
  const GammaSampler sampler(p.nakagamiM, p.nakagamiOmega / p.nakagamiM);
  for (std::size_t i : sampledLinks(options, g.power.size())) {
    if (g.receiver[i] == kNoIndex) continue;
    r.links.push_back(i);
    Rng none(0);
    r.plain.push_back(exactLink(g, i, plain, nullptr, none));
    Rng rng = Rng::stream(options.seed, i, "scale-exact-fading");
    r.faded.push_back(exactLink(g, i, p, &sampler, rng));
  }
  return r;
}

Accuracy measure(const Options& options, const Geometry& g, const Reference& ref, const ChannelParams& base,
                 double theta, int nearCells) {
  ChannelParams p = base;
  p.interference = config::Interference::kTree;
  p.theta = theta;
  p.nearCells = nearCells;
  Accuracy a;
  a.uavs = static_cast<int>(g.power.size());
  a.theta = theta;
  a.nearCells = nearCells;
  ChannelParams plain = p;
  plain.fading = false;
  const LinkState tree = treeLinks(g, plain, options.seed, a.treeSeconds);
  double fadedSeconds = 0.0;
  const LinkState faded = treeLinks(g, p, options.seed, fadedSeconds);
  std::vector<double> relative, sinrDb;
  int outExact = 0, outTree = 0, outExactFaded = 0, outTreeFaded = 0;
  for (std::size_t k = 0; k < ref.links.size(); ++k) {
    const std::size_t i = ref.links[k];
    const ExactLink& e = ref.plain[k];
    const ExactLink& f = ref.faded[k];
    relative.push_back(std::abs(tree.interferenceUav[i] - e.uav) / e.uav);
    const double exactSinr = e.signal / (e.uav + e.jam + p.noise);
    sinrDb.push_back(std::abs(toDb(tree.sinr[i]) - toDb(exactSinr)));
    outExact += exactSinr < p.sinrThreshold ? 1 : 0;
    outTree += tree.sinr[i] < p.sinrThreshold ? 1 : 0;
    outExactFaded += f.signal / (f.uav + f.jam + p.noise) < p.sinrThreshold ? 1 : 0;
    outTreeFaded += faded.sinr[i] < p.sinrThreshold ? 1 : 0;
  }
  a.receivers = static_cast<int>(relative.size());
  a.relMedian = quantile(relative, 0.5), a.relP99 = quantile(relative, 0.99), a.relMax = quantile(relative, 1.0);
  a.sinrDbMedian = quantile(sinrDb, 0.5), a.sinrDbP99 = quantile(sinrDb, 0.99), a.sinrDbMax = quantile(sinrDb, 1.0);
  const double count = std::max(1, a.receivers);
  a.outageExact = outExact / count, a.outageTree = outTree / count;
  a.outageExactFaded = outExactFaded / count, a.outageTreeFaded = outTreeFaded / count;
  return a;
}

void measureAccuracy(const Options& options, Result& result) {
  for (int n : options.accuracySizes) {
    const Geometry g = geometryFor(options, n);
    const ChannelParams base = ChannelParams::fromConfig(scenarioFor(options, n, 1).channel);
    const Reference ref = reference(options, g, base);
    // The default (theta 1, near_cells 2) and a setting on either side of each.
    for (const double theta : {0.5, 1.0, 1.5}) result.accuracy.push_back(measure(options, g, ref, base, theta, 2));
    for (const int near : {1, 3}) result.accuracy.push_back(measure(options, g, ref, base, 1.0, near));
    std::cout << "scale: accuracy at N = " << n << " done (" << ref.links.size() << " links)" << std::endl;
  }
}

}  // namespace

Result compute(const Options& options) {
  Result result;
  result.options = options;
  std::vector<int> sizes = options.sizes;
  std::sort(sizes.begin(), sizes.end());  // increasing N: the process's peak RSS is the largest run's
  for (int n : sizes) {
    for (int threads : options.threads) result.timings.push_back(timeSteps(options, n, threads));
  }
  omp_set_num_threads(options.threads.empty() ? 1 : options.threads.back());
  result.exponent1 = fitExponent(result.timings, 1);
  result.exponent2 = fitExponent(result.timings, 2);
  measureAccuracy(options, result);
  if (options.fullRunUavs > 0) {
    config::ScenarioConfig cfg = config::loadScenario(options.scenario);
    cfg.world.uavs = options.fullRunUavs;
    const Engine engine{Scenario(cfg)};
    RunOptions run;
    run.seed = options.seed;
    run.recordTrajectories = false;
    result.full = engine.run(run).summary;
    result.fullRun = true;
    result.fullGroups = engine.scenario().config.world.targets;
  }
  return result;
}

}  // namespace swarmtrack::experiments::scale
