// Table III's comparison loop, shared by `repro table3`, the benchmark and tests.
#include "swarmtrack/association/comparison.hpp"

#include "swarmtrack/core/streams.hpp"

#include "swarmtrack/association/ceta.hpp"
#include "swarmtrack/association/metrics.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <set>

namespace swarmtrack {

std::vector<ClustererSetting> table3Settings(const config::AssociationConfig& base) {
  std::vector<ClustererSetting> settings;
  auto add = [&settings, &base](std::string label, auto edit) {
    config::AssociationConfig c = base;
    edit(c);
    settings.push_back({std::move(label), std::move(c)});
  };
  add("ceta (index)", [](config::AssociationConfig& c) {
    c.clusterer = "ceta";
    c.ceta.ties = config::CetaTies::kIndex;
  });
  add("ceta (strict)", [](config::AssociationConfig& c) {
    c.clusterer = "ceta";
    c.ceta.ties = config::CetaTies::kStrict;
  });
  add("kmeans (kmeans++)", [](config::AssociationConfig& c) {
    c.clusterer = "kmeans";
    c.kmeans.init = config::KmeansInit::kPlusPlus;
  });
  add("kmeans (random)", [](config::AssociationConfig& c) {
    c.clusterer = "kmeans";
    c.kmeans.init = config::KmeansInit::kRandom;
  });
  add("fcm", [](config::AssociationConfig& c) { c.clusterer = "fcm"; });
  return settings;
}

std::vector<int> launchGroups(const config::WorldConfig& world) {
  std::vector<int> groups;
  if (world.deployment.kind != config::DeploymentKind::kClustered) return groups;
  const int n = world.uavs;
  const int g = world.deployment.groups;
  for (int group = 0; group < g; ++group) {
    const int members = n / g + (group < n % g ? 1 : 0);
    groups.insert(groups.end(), static_cast<std::size_t>(members), group);
  }
  return groups;
}

PartitionScore scorePartition(const Points& uavs, const Clustering& clustering, int groups,
                              const std::vector<int>& launch) {
  PartitionScore score;
  score.iterations = clustering.iterations;
  score.sse = sumSquaredErrors(uavs, clustering.labels, groups);
  score.silhouette = silhouetteScore(uavs, clustering.labels, groups);
  if (launch.size() != clustering.labels.size()) return score;
  std::set<int> hit;
  for (Eigen::Index c = 0; c < clustering.centres.rows(); ++c) {
    Eigen::Index nearest = 0;
    (uavs.rowwise() - clustering.centres.row(c)).rowwise().squaredNorm().minCoeff(&nearest);
    hit.insert(launch[static_cast<std::size_t>(nearest)]);
  }
  score.centreGroups = static_cast<int>(hit.size());
  // Recovered: the label <-> launch-group relation is a bijection.
  std::map<int, int> groupOfLabel;
  std::map<int, int> labelOfGroup;
  score.recovered = true;
  for (std::size_t i = 0; i < launch.size() && score.recovered; ++i) {
    const auto [a, newA] = groupOfLabel.emplace(clustering.labels[i], launch[i]);
    const auto [b, newB] = labelOfGroup.emplace(launch[i], clustering.labels[i]);
    score.recovered = a->second == launch[i] && b->second == clustering.labels[i];
  }
  return score;
}

ComparisonRun compareClusterers(const config::WorldConfig& world, const std::vector<ClustererSetting>& settings,
                                std::uint64_t seed, std::uint64_t run) {
  ComparisonRun out;
  out.uavs = makeInitialState(world, seed, run).uavs;
  const int groups = world.targets;
  const std::vector<int> launch = launchGroups(world);
  const Rng stream = Rng::stream(seed, run, streams::kAssociation);
  for (const ClustererSetting& setting : settings) {
    const std::unique_ptr<Clusterer> clusterer = makeClusterer(setting.config);
    Rng rng = stream;
    PartitionScore score;
    if (const auto* ceta = dynamic_cast<const CetaClusterer*>(clusterer.get())) {
      DensityPeaks peaks;
      std::vector<int> centres;
      out.partitions.push_back(ceta->cluster(out.uavs, groups, rng, peaks, centres));
      score = scorePartition(out.uavs, out.partitions.back(), groups, launch);
      const int top = *std::max_element(peaks.rho.begin(), peaks.rho.end());
      score.topDensityTies = static_cast<int>(std::count(peaks.rho.begin(), peaks.rho.end(), top));
    } else {
      out.partitions.push_back(clusterer->cluster(out.uavs, groups, rng));
      score = scorePartition(out.uavs, out.partitions.back(), groups, launch);
    }
    out.scores.push_back(score);
  }
  return out;
}

}  // namespace swarmtrack
