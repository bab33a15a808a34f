// k_channels colourings and the representative gain of the mean field.
#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/channel/mean_field.hpp"

#include <gtest/gtest.h>

using namespace swarmtrack;

namespace {

// Four UAVs per group around each centroid's x (y = z = 0).
Points groupsAt(const std::vector<double>& xs, std::vector<int>& group) {
  Points uavs(static_cast<Eigen::Index>(4 * xs.size()), 3);
  group.clear();
  for (std::size_t g = 0; g < xs.size(); ++g) {
    for (int k = 0; k < 4; ++k) {
      uavs.row(static_cast<Eigen::Index>(4 * g + k)) << xs[g] + (k % 2 == 0 ? -0.1 : 0.1), k < 2 ? -0.1 : 0.1, 40.0;
      group.push_back(static_cast<int>(g));
    }
  }
  return uavs;
}

}  // namespace

TEST(KChannels, RoundRobinAndChannelCount) {
  EXPECT_EQ(roundRobinColours(5, 2), (std::vector<int>{0, 1, 0, 1, 0}));
  EXPECT_EQ(roundRobinColours(3, 5), (std::vector<int>{0, 1, 2}));
  ChannelParams params;
  params.perSubswarm = true;
  params.kChannels = 2;
  EXPECT_EQ(channelCount(params, 5), 2);
  params.kChannels = 10;
  EXPECT_EQ(channelCount(params, 5), 5);
  params.kChannels = 0;  // per_subswarm
  EXPECT_EQ(channelCount(params, 5), 5);
  params.perSubswarm = false;
  EXPECT_EQ(channelCount(params, 5), 1);
}

TEST(KChannels, SpatialColouringGivesNeighboursDifferentChannels) {
  std::vector<int> group;
  // Groups 0 and 2 are neighbours (1 m apart), so are 1 and 3: round robin
  // puts each pair on one channel, the spatial colouring splits both.
  const Points uavs = groupsAt({0.0, 100.0, 1.0, 101.0}, group);
  EXPECT_EQ(roundRobinColours(4, 2), (std::vector<int>{0, 1, 0, 1}));
  EXPECT_EQ(spatialColours(uavs, group, 4, 2), (std::vector<int>{0, 1, 1, 0}));
  // With as many channels as groups every group has its own.
  EXPECT_EQ(spatialColours(uavs, group, 4, 4), (std::vector<int>{0, 1, 2, 3}));
  ChannelParams params;
  params.perSubswarm = true;
  params.kChannels = 2;
  params.spatialColouring = true;
  const std::vector<int> labels = channelLabels(params, group, group.size(), &uavs);
  EXPECT_EQ(labels[0], 0);
  EXPECT_EQ(labels[8], 1);  // group 2
  EXPECT_EQ(labels[12], 0);
}

// kappa = gamma_th (N_c - 2) g-bar^U / g, by hand for four UAVs on a line at
// x = 0, 1, 3, 7 with alpha = 2 (gains 1/d^2), no fading, links 0->1, 1->0,
// 2->1, 3->2. Each link's interferers are the other two UAVs at its receiver.
TEST(RepresentativeGain, MeanAndMedianGiveTheKappaOfAHandComputation) {
  Points uavs(4, 3);
  uavs << 0, 0, 40, 1, 0, 40, 3, 0, 40, 7, 0, 40;
  const Points jammers = Points::Zero(0, 3);
  const std::vector<Index> receiver{1, 0, 1, 2};
  const std::vector<int> channel(4, 0);
  ChannelParams params;
  params.alpha = 2.0;
  params.fading = false;
  const double interferers = ((1.0 / 4 + 1.0 / 36) + (1.0 / 9 + 1.0 / 49) + (1.0 + 1.0 / 36) + (1.0 / 9 + 1.0 / 4)) / 2;
  const double meanGainUav = interferers / 4;
  const double meanOwn = (1.0 + 1.0 + 1.0 / 4 + 1.0 / 16) / 4;  // 0.578125
  const double medianOwn = (1.0 / 4 + 1.0) / 2;                 // 0.625
  const double gamma = std::pow(10.0, 0.3);

  const MeanFieldGains median = exactMeanGains(uavs, jammers, receiver, channel, -1, params);
  EXPECT_NEAR(median.meanGainUav, meanGainUav, 1e-14);
  EXPECT_NEAR(median.linkGain, medianOwn, 1e-14);
  EXPECT_NEAR(median.kappa, gamma * 2 * meanGainUav / medianOwn, 1e-12);

  params.meanRepresentative = true;
  const MeanFieldGains mean = exactMeanGains(uavs, jammers, receiver, channel, -1, params);
  EXPECT_NEAR(mean.linkGain, meanOwn, 1e-14);
  EXPECT_NEAR(mean.kappa, gamma * 2 * meanGainUav / meanOwn, 1e-12);
  EXPECT_NEAR(mean.kappa, 1.551504, 1e-6);  // the number itself, so a wrong formula cannot hide in both sides
}
