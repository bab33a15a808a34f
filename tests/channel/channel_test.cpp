#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/channel/mean_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace swarmtrack;

namespace {

ChannelParams noFading() {
  ChannelParams p;
  p.fading = false;
  return p;
}

// Four UAVs and one jammer, all values below worked out by hand.
//   U0 (0,0,0), U1 (2,0,0), U2 (0,4,0), U3 (6,0,0); jammer J (0,0,3).
//   Nearest: U0->U1 (2), U1->U0 (2), U2->U0 (4), U3->U1 (4).
//   Powers 0.1, 0.05, 0.08, 0.02 W; alpha 4; sigma^2 1e-8; p^J 0.4.
struct FourUavs {
  Points uavs{4, 3};
  Points jammers{1, 3};
  std::vector<double> power{0.1, 0.05, 0.08, 0.02};
  FourUavs() {
    uavs << 0, 0, 0, 2, 0, 0, 0, 4, 0, 6, 0, 0;
    jammers << 0, 0, 3;
  }
};

}  // namespace

TEST(Gain, ClampBelowReferenceDistance) {
  EXPECT_DOUBLE_EQ(pathGain(0.0, 4.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(pathGain(0.5, 4.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(pathGain(1.0, 4.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(pathGain(2.0, 4.0, 1.0), 1.0 / 16.0);
  EXPECT_DOUBLE_EQ(pathGain(0.1, 2.0, 0.5), 4.0);
  EXPECT_DOUBLE_EQ(pathGainFromSquared(0.25, 4.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(pathGainFromSquared(9.0, 4.0, 1.0), 1.0 / 81.0);
  EXPECT_NEAR(pathGainFromSquared(9.0, 3.0, 1.0), 1.0 / 27.0, 1e-15);
}

TEST(Gain, KernelMatchesNaiveSum) {
  Rng rng(3);
  const std::size_t n = 1001;  // odd: exercises the vector remainder
  std::vector<double> x(n), y(n), z(n), p(n), h(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = rng.uniform(-50, 50);
    y[k] = rng.uniform(-50, 50);
    z[k] = rng.uniform(0, 5);
    p[k] = rng.uniform(0, 0.1);
    h[k] = rng.uniform(0, 2);
  }
  for (double alpha : {4.0, 3.0}) {
    double naive = 0.0;
    double naiveFaded = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double d = std::sqrt(x[k] * x[k] + y[k] * y[k] + (z[k] - 1) * (z[k] - 1));
      naive += p[k] * pathGain(d, alpha, 1.0);
      naiveFaded += p[k] * h[k] * pathGain(d, alpha, 1.0);
    }
    EXPECT_NEAR(sumReceivedPower(x.data(), y.data(), z.data(), p.data(), nullptr, n, 0, 0, 1, alpha, 1.0), naive,
                1e-12 * naive);
    EXPECT_NEAR(sumReceivedPower(x.data(), y.data(), z.data(), p.data(), h.data(), n, 0, 0, 1, alpha, 1.0), naiveFaded,
                1e-12 * naiveFaded);
  }
}

TEST(Channel, HandComputedFourUavsSharedChannel) {
  const FourUavs w;
  ChannelModel model(noFading());
  LinkState links;
  Rng rng(1);
  const std::vector<int> channel(4, 0);
  model.evaluate(w.uavs, w.jammers, w.power, channel, rng, links);
  EXPECT_EQ(links.receiver, (std::vector<Index>{1, 0, 0, 1}));

  const double jamAtU0 = 0.4 / 81.0;   // d(J,U0) = 3
  const double jamAtU1 = 0.4 / 169.0;  // d(J,U1)^2 = 13
  // Link 0 -> 1: interferers at U1 are U2 (d^2 = 20) and U3 (d = 4).
  const double signal0 = 0.1 / 16.0;
  const double interference0 = 0.08 / 400.0 + 0.02 / 256.0;
  EXPECT_NEAR(links.signal[0], signal0, 1e-15);
  EXPECT_NEAR(links.interferenceUav[0], interference0, 1e-15);
  EXPECT_NEAR(links.jamming[0], jamAtU1, 1e-15);
  EXPECT_NEAR(links.sinr[0], signal0 / (interference0 + jamAtU1 + 1e-8), 1e-12);
  // Link 1 -> 0: interferers at U0 are U2 (d = 4) and U3 (d = 6).
  const double interference1 = 0.08 / 256.0 + 0.02 / 1296.0;
  EXPECT_NEAR(links.interferenceUav[1], interference1, 1e-15);
  EXPECT_NEAR(links.sinr[1], (0.05 / 16.0) / (interference1 + jamAtU0 + 1e-8), 1e-12);
  // Link 2 -> 0: interferers at U0 are U1 (d = 2) and U3 (d = 6).
  const double interference2 = 0.05 / 16.0 + 0.02 / 1296.0;
  EXPECT_NEAR(links.signal[2], 0.08 / 256.0, 1e-15);
  EXPECT_NEAR(links.interferenceUav[2], interference2, 1e-15);
  // Link 3 -> 1: interferers at U1 are U0 (d = 2) and U2 (d^2 = 20).
  const double interference3 = 0.1 / 16.0 + 0.08 / 400.0;
  EXPECT_NEAR(links.interferenceUav[3], interference3, 1e-15);
  EXPECT_NEAR(links.sinr[3], (0.02 / 256.0) / (interference3 + jamAtU1 + 1e-8), 1e-12);

  const SwarmMetrics metrics = summarize(links, std::pow(10.0, 0.3));
  const double meanTotal =
      (interference0 + jamAtU1 + interference1 + jamAtU0 + interference2 + jamAtU0 + interference3 + jamAtU1) / 4.0;
  EXPECT_NEAR(metrics.meanInterference, meanTotal, 1e-15);
  EXPECT_NEAR(metrics.meanInterferenceDbm, 10.0 * std::log10(meanTotal) + 30.0, 1e-12);
  double sinrMean = 0.0;
  double sinrDbMean = 0.0;
  int outage = 0;
  for (double s : links.sinr) {
    sinrMean += s / 4.0;
    sinrDbMean += 10.0 * std::log10(s) / 4.0;
    if (s < std::pow(10.0, 0.3)) ++outage;
  }
  EXPECT_NEAR(metrics.meanSinrLinear, sinrMean, 1e-12);
  EXPECT_NEAR(metrics.meanSinrDb, sinrDbMean, 1e-12);
  EXPECT_DOUBLE_EQ(metrics.outageFraction, outage / 4.0);
  EXPECT_GT(outage, 0);  // the example has both kinds of link
  EXPECT_LT(outage, 4);
  EXPECT_DOUBLE_EQ(metrics.silentFraction, 0.0);
}

TEST(Channel, HandComputedFourUavsPerSubswarmChannels) {
  const FourUavs w;
  ChannelParams params = noFading();
  params.perSubswarm = true;
  ChannelModel model(params);
  LinkState links;
  Rng rng(1);
  const std::vector<int> subswarm{0, 0, 1, 1};
  const std::vector<int> channel = channelLabels(params, subswarm, 4);
  model.evaluate(w.uavs, w.jammers, w.power, channel, rng, links);
  // Each UAV can only reach the other member of its sub-swarm.
  EXPECT_EQ(links.receiver, (std::vector<Index>{1, 0, 3, 2}));
  // Only one UAV per channel besides the link's ends: no inter-UAV interference.
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(links.interferenceUav[i], 0.0);
  EXPECT_NEAR(links.jamming[0], 0.4 / 169.0, 1e-15);
  EXPECT_NEAR(links.jamming[2], 0.4 / (36.0 + 9.0) / (36.0 + 9.0), 1e-15);  // J to U3: d^2 = 45
  EXPECT_NEAR(links.signal[2], 0.08 / (52.0 * 52.0), 1e-15);                // U2-U3: d^2 = 52
  EXPECT_NEAR(links.sinr[2], (0.08 / 2704.0) / (0.4 / 2025.0 + 1e-8), 1e-12);
}

TEST(Channel, ThreeOnAChannelHearEachOther) {
  // Sub-swarm {0, 1, 3}: link 0 -> 1 hears U3 only; U2 is alone (no receiver).
  const FourUavs w;
  ChannelParams params = noFading();
  params.perSubswarm = true;
  ChannelModel model(params);
  LinkState links;
  Rng rng(1);
  const std::vector<int> channel{0, 0, 1, 0};
  model.evaluate(w.uavs, w.jammers, w.power, channel, rng, links);
  EXPECT_EQ(links.receiver, (std::vector<Index>{1, 0, kNoIndex, 1}));
  EXPECT_NEAR(links.interferenceUav[0], 0.02 / 256.0, 1e-15);
  const SwarmMetrics metrics = summarize(links, 2.0);
  EXPECT_GE(metrics.outageFraction, 0.25);  // the lone UAV counts as outage
}

TEST(Channel, SilentLinksCountAsOutage) {
  const FourUavs w;
  ChannelModel model(noFading());
  LinkState links;
  Rng rng(1);
  std::vector<double> power = w.power;
  power[2] = 0.0;
  model.evaluate(w.uavs, w.jammers, power, std::vector<int>(4, 0), rng, links);
  const SwarmMetrics metrics = summarize(links, 1e-12);
  EXPECT_DOUBLE_EQ(metrics.silentFraction, 0.25);
  EXPECT_DOUBLE_EQ(metrics.outageFraction, 0.25);
  EXPECT_EQ(metrics.transmitting, 3);
}

TEST(Channel, FadingIsSeededAndAveragesToTheMeanGain) {
  const FourUavs w;
  ChannelParams params;  // Nakagami m = 2
  ChannelModel model(params);
  LinkState a;
  LinkState b;
  Rng rngA(9);
  Rng rngB(9);
  const std::vector<int> channel(4, 0);
  model.evaluate(w.uavs, w.jammers, w.power, channel, rngA, a);
  model.evaluate(w.uavs, w.jammers, w.power, channel, rngB, b);
  EXPECT_EQ(a.sinr, b.sinr);
  // Mean over many steps of the faded interference tends to the unfaded value.
  ChannelModel plain(noFading());
  LinkState reference;
  Rng unused(0);
  plain.evaluate(w.uavs, w.jammers, w.power, channel, unused, reference);
  const int steps = 20000;
  double sum = 0.0;
  Rng rng(77);
  for (int s = 0; s < steps; ++s) {
    model.evaluate(w.uavs, w.jammers, w.power, channel, rng, a);
    sum += a.interferenceUav[0];
  }
  // Two Gamma(2) terms, weights w: sd of the mean = sqrt(sum w^2 / 2 / steps).
  const double w1 = 0.08 / 400.0;
  const double w2 = 0.02 / 256.0;
  EXPECT_NEAR(sum / steps, reference.interferenceUav[0], 5.0 * std::sqrt((w1 * w1 + w2 * w2) / 2.0 / steps));
}

TEST(Channel, NearestReceiverMatchesBruteForceOnLargeSwarm) {
  Rng rng(4);
  const int n = 500;  // above the KD-tree threshold
  Points uavs(n, 3);
  for (int i = 0; i < n; ++i) uavs.row(i) << rng.uniform(0, 100), rng.uniform(0, 100), rng.uniform(0, 20);
  std::vector<int> channel(n);
  for (int i = 0; i < n; ++i) channel[i] = i % 3;
  std::vector<Index> receiver;
  findReceivers(uavs, channel, receiver);
  for (int i = 0; i < n; ++i) {
    double best = 1e300;
    Index bestIndex = kNoIndex;
    for (int j = 0; j < n; ++j) {
      if (j == i || channel[j] != channel[i]) continue;
      const double d = (uavs.row(i) - uavs.row(j)).squaredNorm();
      if (d < best) {
        best = d;
        bestIndex = j;
      }
    }
    ASSERT_EQ(receiver[i], bestIndex) << "UAV " << i;
  }
}

// Every UAV's receiver (UAV i on channel i % channels) is the naive first
// minimum of the squared distance over its channel: the lower index on a tie.
void expectNaiveNearestReceivers(const Points& uavs, int channels, const std::string& what) {
  const auto n = static_cast<int>(uavs.rows());
  std::vector<int> channel(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) channel[static_cast<std::size_t>(i)] = i % channels;
  std::vector<Index> receiver;
  findReceivers(uavs, channel, receiver);
  for (int i = 0; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    Index bestIndex = kNoIndex;
    for (int j = 0; j < n; ++j) {
      if (j == i || channel[static_cast<std::size_t>(j)] != channel[static_cast<std::size_t>(i)]) continue;
      const Eigen::RowVector3d d = uavs.row(j) - uavs.row(i);
      const double d2 = d(0) * d(0) + d(1) * d(1) + d(2) * d(2);
      if (d2 < best) {
        best = d2;
        bestIndex = j;
      }
    }
    ASSERT_EQ(receiver[static_cast<std::size_t>(i)], bestIndex) << what << ", channels " << channels << ", UAV " << i;
  }
}

TEST(Channel, NearestReceiverScanBreaksTiesToTheLowerIndex) {
  // Points on an integer lattice (exact squared distances, many ties), in a
  // shuffled order, for every remainder of the scan's 8 lanes; one channel and
  // two. The scan must give the naive first minimum: the lower index on a tie.
  Rng rng(11);
  for (int n : {2, 3, 7, 8, 9, 15, 16, 17, 31, 100, 101}) {
    Points uavs(n, 3);
    for (int i = 0; i < n; ++i) {
      uavs.row(i) << std::floor(rng.uniform(0, 4)), std::floor(rng.uniform(0, 4)), std::floor(rng.uniform(0, 2));
    }
    for (int channels : {1, 2}) expectNaiveNearestReceivers(uavs, channels, "n " + std::to_string(n));
  }
}

TEST(Channel, NearestReceiverGridBreaksTiesToTheLowerIndex) {
  // Above the scan's 512 members the receivers come from a grid searched in
  // shells: on an integer lattice (exact ties, coincident points), a flat
  // swarm (one z) and a spread one with far outliers, every UAV's receiver is
  // the naive first minimum over its channel.
  Rng rng(12);
  for (int layout = 0; layout < 3; ++layout) {
    const int n = 1500;
    Points uavs(n, 3);
    for (int i = 0; i < n; ++i) {
      if (layout == 0) {
        uavs.row(i) << std::floor(rng.uniform(0, 40)), std::floor(rng.uniform(0, 40)), std::floor(rng.uniform(0, 3));
      } else if (layout == 1) {
        uavs.row(i) << rng.uniform(0, 500), rng.uniform(0, 500), 40.0;
      } else {
        const double scale = i % 100 == 0 ? 5000.0 : 200.0;
        uavs.row(i) << rng.uniform(0, scale), rng.uniform(0, scale), rng.uniform(30, 60);
      }
    }
    for (int channels : {1, 2}) expectNaiveNearestReceivers(uavs, channels, "layout " + std::to_string(layout));
  }
}

TEST(MeanField, ExactGainsOnTheFourUavExample) {
  const FourUavs w;
  std::vector<Index> receiver;
  const std::vector<int> channel(4, 0);
  findReceivers(w.uavs, channel, receiver);
  const ChannelParams params = noFading();
  const MeanFieldGains gains = exactMeanGains(w.uavs, w.jammers, receiver, channel, -1, params);
  // Per link, the (N-2) = 2 interferers' mean gain at the receiver.
  const double g0 = (1.0 / 400.0 + 1.0 / 256.0) / 2.0;
  const double g1 = (1.0 / 256.0 + 1.0 / 1296.0) / 2.0;
  const double g2 = (1.0 / 16.0 + 1.0 / 1296.0) / 2.0;
  const double g3 = (1.0 / 16.0 + 1.0 / 400.0) / 2.0;
  EXPECT_NEAR(gains.meanGainUav, (g0 + g1 + g2 + g3) / 4.0, 1e-15);
  EXPECT_NEAR(gains.meanGainJammer, (1.0 / 169.0 + 1.0 / 81.0 + 1.0 / 81.0 + 1.0 / 169.0) / 4.0, 1e-15);
  // Own-link gains 1/16, 1/16, 1/256, 1/256: median 0.5 (1/16 + 1/256).
  EXPECT_NEAR(gains.linkGain, 0.5 * (1.0 / 16.0 + 1.0 / 256.0), 1e-15);
  EXPECT_NEAR(gains.kappa, params.sinrThreshold * 2.0 * gains.meanGainUav / gains.linkGain, 1e-12);
  EXPECT_EQ(gains.population, 4);
  EXPECT_EQ(gains.links, 4);
}

namespace {
Points randomSwarm(int n, Rng& rng) {
  Points uavs(n, 3);
  for (int i = 0; i < n; ++i) uavs.row(i) << rng.uniform(0, 60), rng.uniform(0, 60), rng.uniform(30, 50);
  return uavs;
}
}  // namespace

TEST(MeanField, TwoProbeEstimatorIsExactWithoutFading) {
  Rng rng(21);
  const Points uavs = randomSwarm(60, rng);
  Points jammers(3, 3);
  jammers << 10, 10, 40, 50, 20, 35, 30, 55, 45;
  const std::vector<int> channel(60, 0);
  std::vector<Index> receiver;
  findReceivers(uavs, channel, receiver);
  const ChannelParams params = noFading();
  const MeanFieldGains exact = exactMeanGains(uavs, jammers, receiver, channel, -1, params);
  Rng probeRng(1);
  const MeanGainEstimate estimate =
      estimateMeanGains(uavs, jammers, receiver, channel, -1, params, 0.1, 0.05, 1, probeRng);
  EXPECT_NEAR(estimate.meanGainUav, exact.meanGainUav, 1e-12 * exact.meanGainUav);
  EXPECT_NEAR(estimate.meanGainJammer, exact.meanGainJammer, 1e-9 * exact.meanGainJammer);
  EXPECT_LT(estimate.relativeErrorUav, 1e-12);
}

TEST(MeanField, TwoProbeErrorShrinksWithProbesUnderFading) {
  // Jammers near the swarm so that both unknowns matter. Average the relative
  // error over independent repetitions; averaging P pairs cuts the standard
  // deviation by sqrt(P), so 32 pairs should be at least ~2x better than 2.
  Rng rng(8);
  const Points uavs = randomSwarm(40, rng);
  Points jammers(2, 3);
  jammers << 20, 20, 40, 40, 40, 40;
  const std::vector<int> channel(40, 0);
  std::vector<Index> receiver;
  findReceivers(uavs, channel, receiver);
  const ChannelParams params;  // Nakagami m = 2
  auto meanError = [&](int probes) {
    double total = 0.0;
    const int repetitions = 40;
    for (int r = 0; r < repetitions; ++r) {
      Rng probeRng = Rng::stream(5, static_cast<std::uint64_t>(r), "probes");
      total +=
          estimateMeanGains(uavs, jammers, receiver, channel, -1, params, 0.1, 0.05, probes, probeRng).relativeErrorUav;
    }
    return total / repetitions;
  };
  const double error1 = meanError(1);
  const double error8 = meanError(8);
  const double error32 = meanError(32);
  RecordProperty("relative_error_1_probe", std::to_string(error1));
  RecordProperty("relative_error_8_probes", std::to_string(error8));
  RecordProperty("relative_error_32_probes", std::to_string(error32));
  std::printf("Prop. 1 estimator, mean relative error of g-bar^U: 1 pair %.4f, 8 pairs %.4f, 32 pairs %.4f\n", error1,
              error8, error32);
  EXPECT_LT(error8, error1);
  EXPECT_LT(error32, error8);
  EXPECT_LT(error32, 0.5 * error1);
}
