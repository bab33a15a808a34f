// Channel hot loops: the all-pairs received-power sum and the fading draws.
// Items per second = link terms (or draws) per second. Goals (one core):
// >= 2e9 link terms/s without fading, >= 1e8 fading draws/s for m = 2.
#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/core/distributions.hpp"

#include <benchmark/benchmark.h>

#include <vector>

using namespace swarmtrack;

namespace {

struct Swarm {
  std::vector<double> x, y, z, power, fading;
  explicit Swarm(std::size_t n) : x(n), y(n), z(n), power(n, 0.05), fading(n) {
    Rng rng(1);
    const double side = 12.0 * std::cbrt(static_cast<double>(n));  // paper-like density
    for (std::size_t k = 0; k < n; ++k) {
      x[k] = rng.uniform(0, side);
      y[k] = rng.uniform(0, side);
      z[k] = rng.uniform(30, 50);
    }
    GammaSampler(2.0, 0.5).fill(rng, fading);
  }
};

// All receivers against all transmitters: N^2 link terms.
void allPairs(benchmark::State& state, bool withFading) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const Swarm swarm(n);
  const double* fading = withFading ? swarm.fading.data() : nullptr;
  for (auto _ : state) {
    double total = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      total += sumReceivedPower(swarm.x.data(), swarm.y.data(), swarm.z.data(), swarm.power.data(), fading, n,
                                swarm.x[j], swarm.y[j], swarm.z[j], 4.0, 1.0);
    }
    benchmark::DoNotOptimize(total);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n * n));
  state.counters["link_terms_per_s"] =
      benchmark::Counter(static_cast<double>(n * n), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_LinkTermsNoFading(benchmark::State& state) { allPairs(state, false); }
void BM_LinkTermsFadedGains(benchmark::State& state) { allPairs(state, true); }

// A whole channel evaluation (receivers, draws, sums, SINR) of one step.
void evaluateStep(benchmark::State& state, bool withFading) {
  const auto n = static_cast<Eigen::Index>(state.range(0));
  const Swarm swarm(static_cast<std::size_t>(n));
  Points uavs(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    uavs.row(i) << swarm.x[static_cast<std::size_t>(i)], swarm.y[static_cast<std::size_t>(i)],
        swarm.z[static_cast<std::size_t>(i)];
  }
  Points jammers = uavs.topRows(5);
  ChannelParams params;
  params.fading = withFading;
  ChannelModel model(params);
  LinkState links;
  const std::vector<double> power(static_cast<std::size_t>(n), 0.05);
  const std::vector<int> channel(static_cast<std::size_t>(n), 0);
  Rng rng(2);
  for (auto _ : state) {
    model.evaluate(uavs, jammers, power, channel, rng, links);
    benchmark::DoNotOptimize(links.sinr.data());
  }
  state.counters["link_terms_per_s"] = benchmark::Counter(static_cast<double>(n) * static_cast<double>(n),
                                                          benchmark::Counter::kIsIterationInvariantRate);
}
void BM_ChannelStepNoFading(benchmark::State& state) { evaluateStep(state, false); }
void BM_ChannelStepFading(benchmark::State& state) { evaluateStep(state, true); }

// 4096 draws per iteration, one at a time (fill) or from the eight-lane bulk path.
void fillDraws(benchmark::State& state, const GammaSampler& sampler, bool bulk) {
  std::vector<double> out(4096);
  Rng rng(3);
  for (auto _ : state) {
    if (bulk) {
      sampler.fillBulk(rng, out);
    } else {
      sampler.fill(rng, out);
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["draws_per_s"] = benchmark::Counter(4096.0, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_FadingDrawsProductMethod(benchmark::State& state) {
  const auto m = static_cast<double>(state.range(0));
  fillDraws(state, GammaSampler(m, 1.0 / m), false);
}

void BM_FadingDrawsBulk(benchmark::State& state) {
  const auto m = static_cast<double>(state.range(0));
  fillDraws(state, GammaSampler(m, 1.0 / m), true);
}

// One step's fading of an N-UAV swarm: N rows of N draws (m = 2, product method).
void BM_FadingDrawsSwarmStep(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const GammaSampler sampler(2.0, 0.5);
  std::vector<double> row(n);
  Rng rng(3);
  for (auto _ : state) {
    for (std::size_t j = 0; j < n; ++j) {
      sampler.fill(rng, row);
      benchmark::DoNotOptimize(row.data());
    }
  }
  state.counters["draws_per_s"] = benchmark::Counter(static_cast<double>(n) * static_cast<double>(n),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}

void BM_FadingDrawsGeneralMethod(benchmark::State& state) {
  const GammaSampler sampler(2.0, 0.5);
  std::vector<double> out(4096);
  Rng rng(3);
  for (auto _ : state) {
    for (double& v : out) v = sampler.drawGeneral(rng);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["draws_per_s"] = benchmark::Counter(4096.0, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_FadingDrawsNonInteger(benchmark::State& state) { fillDraws(state, GammaSampler(2.5, 0.4), false); }

// Nearest receivers of one step, shared channel (all-pairs scan below 512
// UAVs, KD-tree above). Items = UAVs.
void BM_FindReceivers(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const Swarm swarm(n);
  Points uavs(static_cast<Eigen::Index>(n), 3);
  for (std::size_t k = 0; k < n; ++k) uavs.row(static_cast<Eigen::Index>(k)) << swarm.x[k], swarm.y[k], swarm.z[k];
  const std::vector<int> channel(n, 0);
  std::vector<Index> receiver;
  for (auto _ : state) {
    findReceivers(uavs, channel, receiver);
    benchmark::DoNotOptimize(receiver.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n));
}

}  // namespace

BENCHMARK(BM_FindReceivers)->Arg(100)->Arg(400)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LinkTermsNoFading)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LinkTermsFadedGains)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ChannelStepNoFading)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ChannelStepFading)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FadingDrawsProductMethod)->Arg(1)->Arg(2)->Arg(5);
BENCHMARK(BM_FadingDrawsBulk)->Arg(1)->Arg(2)->Arg(5);
BENCHMARK(BM_FadingDrawsSwarmStep)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FadingDrawsGeneralMethod);
BENCHMARK(BM_FadingDrawsNonInteger);
BENCHMARK_MAIN();
