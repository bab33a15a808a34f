#include "swarmtrack/channel/mean_field.hpp"

#include "swarmtrack/core/check.hpp"

#include <algorithm>
#include <cmath>

namespace swarmtrack {

namespace {

struct ChannelView {
  std::vector<Index> members;              // UAVs on the channel
  std::vector<double> x, y, z, unitPower;  // SoA, unit power
  std::vector<int> population;             // per label
};

// Members of the channel a link's receiver sits on, in SoA form.
void membersOf(const Points& uavs, std::span<const int> channel, int label, ChannelView& view) {
  view.members.clear();
  view.x.clear();
  view.y.clear();
  view.z.clear();
  for (Eigen::Index i = 0; i < uavs.rows(); ++i) {
    if (channel[static_cast<std::size_t>(i)] != label) continue;
    view.members.push_back(static_cast<Index>(i));
    view.x.push_back(uavs(i, 0));
    view.y.push_back(uavs(i, 1));
    view.z.push_back(uavs(i, 2));
  }
  view.unitPower.assign(view.members.size(), 1.0);
}

std::vector<int> populations(std::span<const int> channel) {
  const int count = channel.empty() ? 0 : *std::max_element(channel.begin(), channel.end()) + 1;
  std::vector<int> population(static_cast<std::size_t>(count), 0);
  for (int label : channel) ++population[static_cast<std::size_t>(label)];
  return population;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

bool selected(std::span<const int> channel, std::size_t i, int channelId) {
  return channelId < 0 || channel[i] == channelId;
}

// |estimate - exact| / exact, or 0 when there is nothing to compare with.
double relativeError(double estimate, double exact) { return exact > 0.0 ? std::abs(estimate - exact) / exact : 0.0; }

// N_c of the gains: channelId's population, or the largest channel's (channelId < 0).
int populationOf(const std::vector<int>& population, int channelId) {
  if (channelId >= 0) {
    return channelId < static_cast<int>(population.size()) ? population[static_cast<std::size_t>(channelId)] : 0;
  }
  return population.empty() ? 0 : *std::max_element(population.begin(), population.end());
}

// The link means, the representative own gain (median, or mean with
// meanRepresentative) and kappa (SPEC §5) from the sums over links.
void finishGains(double sumUav, double sumJam, std::vector<double> ownGains, const ChannelParams& params,
                 MeanFieldGains& result) {
  result.links = static_cast<int>(ownGains.size());
  if (result.links == 0) return;
  result.meanGainUav = sumUav / result.links;
  result.meanGainJammer = sumJam / result.links;
  if (params.meanRepresentative) {
    double sum = 0.0;
    for (double g : ownGains) sum += g;
    result.linkGain = sum / static_cast<double>(ownGains.size());
  } else {
    result.linkGain = median(std::move(ownGains));
  }
  result.kappa = result.linkGain > 0.0
                     ? params.sinrThreshold * std::max(0, result.population - 2) * result.meanGainUav / result.linkGain
                     : 0.0;
}

}  // namespace

MeanFieldGains exactMeanGains(const Points& uavs, const Points& jammers, std::span<const Index> receiver,
                              std::span<const int> channel, int channelId, const ChannelParams& params) {
  const auto n = static_cast<std::size_t>(uavs.rows());
  SWARMTRACK_CHECK(receiver.size() == n && channel.size() == n, "exactMeanGains: size mismatch");
  const std::vector<int> population = populations(channel);
  const auto m = static_cast<double>(jammers.rows());
  MeanFieldGains result;
  result.population = populationOf(population, channelId);

  std::vector<double> ownGains;
  double sumUav = 0.0;
  double sumJam = 0.0;
  ChannelView view;
  int viewLabel = -1;
  for (std::size_t i = 0; i < n; ++i) {
    if (!selected(channel, i, channelId) || receiver[i] == kNoIndex) continue;
    const auto j = static_cast<Eigen::Index>(receiver[i]);
    const int label = channel[i];
    if (label != viewLabel) {
      membersOf(uavs, channel, label, view);
      viewLabel = label;
    }
    const int nc = population[static_cast<std::size_t>(label)];
    const double rx = uavs(j, 0);
    const double ry = uavs(j, 1);
    const double rz = uavs(j, 2);
    const double all = sumReceivedPower(view.x.data(), view.y.data(), view.z.data(), view.unitPower.data(), nullptr,
                                        view.members.size(), rx, ry, rz, params.alpha, params.dRef);
    // Remove the receiver itself (clamped to d_ref) and the link's own transmitter.
    const double self = pathGain(0.0, params.alpha, params.dRef);
    const double own = pathGainFromSquared((uavs.row(static_cast<Eigen::Index>(i)) - uavs.row(j)).squaredNorm(),
                                           params.alpha, params.dRef);
    const double interferers = std::max(0.0, all - self - own);
    if (nc > 2) sumUav += params.nakagamiOmega * interferers / (nc - 2);
    if (m > 0) {
      double jam = 0.0;
      for (Eigen::Index k = 0; k < jammers.rows(); ++k) {
        jam += pathGainFromSquared((jammers.row(k) - uavs.row(j)).squaredNorm(), params.alpha, params.dRef);
      }
      sumJam += params.nakagamiOmega * jam / m;
    }
    ownGains.push_back(params.nakagamiOmega * own);
  }
  finishGains(sumUav, sumJam, std::move(ownGains), params, result);
  return result;
}

MeanFieldGains treeMeanGains(const Points& uavs, const Points& jammers, std::span<const Index> receiver,
                             std::span<const int> channel, int channelId, const ChannelParams& params,
                             MeanGainScratch& scratch) {
  const auto n = static_cast<std::size_t>(uavs.rows());
  SWARMTRACK_CHECK(receiver.size() == n && channel.size() == n, "treeMeanGains: size mismatch");
  const std::vector<int> population = populations(channel);
  MeanFieldGains result;
  result.population = populationOf(population, channelId);
  // The selected links grouped by receiver, ascending transmitter within each;
  // beyond kMeanGainLinks links every stride-th one (index order) is averaged.
  std::size_t links = 0;
  for (std::size_t i = 0; i < n; ++i) links += selected(channel, i, channelId) && receiver[i] != kNoIndex ? 1 : 0;
  const std::size_t stride = (links + kMeanGainLinks - 1) / kMeanGainLinks;
  std::size_t seen = 0;
  scratch.sampled.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!selected(channel, i, channelId) || receiver[i] == kNoIndex) continue;
    scratch.sampled[i] = seen++ % std::max<std::size_t>(stride, 1) == 0 ? 1 : 0;
  }
  scratch.start.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (scratch.sampled[i] != 0) ++scratch.start[receiver[i] + 1];
  }
  for (std::size_t j = 0; j < n; ++j) scratch.start[j + 1] += scratch.start[j];
  scratch.byReceiver.resize(static_cast<std::size_t>(scratch.start[n]));
  std::vector<int> cursor(scratch.start.begin(), scratch.start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (scratch.sampled[i] != 0)
      scratch.byReceiver[static_cast<std::size_t>(cursor[receiver[i]]++)] = static_cast<Index>(i);
  }
  if (scratch.links.size() != n) scratch.links.resize(n);
  std::copy(receiver.begin(), receiver.end(), scratch.links.receiver.begin());
  scratch.unitPower.assign(n, 1.0);
  scratch.tree.evaluate(uavs, jammers, scratch.unitPower, 1.0, channel, {scratch.start, scratch.byReceiver}, false, 0,
                        scratch.links);
  const auto m = static_cast<double>(jammers.rows());
  double sumUav = 0.0;
  double sumJam = 0.0;
  scratch.ownGains.clear();
  for (std::size_t i = 0; i < n; ++i) {  // in index order, as exactMeanGains sums
    if (scratch.sampled[i] == 0) continue;
    const int nc = population[static_cast<std::size_t>(channel[i])];
    if (nc > 2) sumUav += scratch.links.interferenceUav[i] / (nc - 2);
    if (m > 0) sumJam += scratch.links.jamming[i] / m;
    scratch.ownGains.push_back(scratch.links.meanGain[i]);
  }
  finishGains(sumUav, sumJam, scratch.ownGains, params, result);
  return result;
}

MeanFieldGains meanGains(const Points& uavs, const Points& jammers, std::span<const Index> receiver,
                         std::span<const int> channel, int channelId, const ChannelParams& params,
                         MeanGainScratch& scratch) {
  if (params.useTree(static_cast<std::size_t>(uavs.rows()))) {
    return treeMeanGains(uavs, jammers, receiver, channel, channelId, params, scratch);
  }
  return exactMeanGains(uavs, jammers, receiver, channel, channelId, params);
}

MeanGainEstimate estimateMeanGains(const Points& uavs, const Points& jammers, std::span<const Index> receiver,
                                   std::span<const int> channel, int channelId, const ChannelParams& params,
                                   double probePower1, double probePower2, int probes, Rng& rng) {
  const auto n = static_cast<std::size_t>(uavs.rows());
  SWARMTRACK_CHECK(receiver.size() == n && channel.size() == n, "estimateMeanGains: size mismatch");
  SWARMTRACK_CHECK(probePower1 != probePower2, "estimateMeanGains: probe powers must differ");
  const std::vector<int> population = populations(channel);
  const auto m = static_cast<std::size_t>(jammers.rows());
  const GammaSampler sampler(params.nakagamiM, params.nakagamiOmega / params.nakagamiM);
  const double pJ = params.jammerPower;

  std::vector<double> fading;
  std::vector<double> jammerFading(m);
  double sumUav = 0.0;
  double sumJam = 0.0;
  int links = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!selected(channel, i, channelId) || receiver[i] == kNoIndex) continue;
    const auto j = static_cast<Eigen::Index>(receiver[i]);
    const int nc = population[static_cast<std::size_t>(channel[i])];
    // Path gains seen at receiver j: every other UAV on the channel, and the jammers.
    std::vector<double> uavGain;
    std::size_t ownSlot = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (channel[k] != channel[i] || static_cast<Eigen::Index>(k) == j) continue;
      if (k == i) ownSlot = uavGain.size();
      uavGain.push_back(
          pathGain((uavs.row(static_cast<Eigen::Index>(k)) - uavs.row(j)).norm(), params.alpha, params.dRef));
    }
    std::vector<double> jamGain(m);
    for (std::size_t k = 0; k < m; ++k) {
      jamGain[k] =
          pathGain((jammers.row(static_cast<Eigen::Index>(k)) - uavs.row(j)).norm(), params.alpha, params.dRef);
    }
    fading.resize(uavGain.size());
    // One probe: every UAV at p, jammers at p^J; returns received power minus
    // the known own-link power (its instantaneous gain is known to the receiver).
    auto probe = [&](double p) {
      double uavSum = 0.0;
      double jamSum = 0.0;
      if (params.fading) {
        sampler.fill(rng, fading);
        sampler.fill(rng, jammerFading);
      }
      for (std::size_t k = 0; k < uavGain.size(); ++k) {
        if (k == ownSlot) continue;
        uavSum += (params.fading ? fading[k] : params.nakagamiOmega) * uavGain[k];
      }
      for (std::size_t k = 0; k < m; ++k)
        jamSum += (params.fading ? jammerFading[k] : params.nakagamiOmega) * jamGain[k];
      return p * uavSum + pJ * jamSum;
    };
    double estimateUav = 0.0;
    double estimateJam = 0.0;
    for (int pair = 0; pair < probes; ++pair) {
      const double received1 = probe(probePower1);
      const double received2 = probe(probePower2);
      // Solve received_k = p_k X + p^J Y for X = sum of interferer gains, Y = sum of jammer gains.
      const double x = (received1 - received2) / (probePower1 - probePower2);
      const double y =
          pJ > 0.0 ? (received1 * probePower2 - received2 * probePower1) / (pJ * (probePower2 - probePower1)) : 0.0;
      estimateUav += x;
      estimateJam += y;
    }
    estimateUav /= probes;
    estimateJam /= probes;
    if (nc > 2) sumUav += estimateUav / (nc - 2);
    if (m > 0 && pJ > 0.0) sumJam += estimateJam / static_cast<double>(m);
    ++links;
  }
  MeanGainEstimate estimate;
  estimate.probes = probes;
  if (links == 0) return estimate;
  estimate.meanGainUav = sumUav / links;
  estimate.meanGainJammer = sumJam / links;
  const MeanFieldGains exact = exactMeanGains(uavs, jammers, receiver, channel, channelId, params);
  estimate.relativeErrorUav = relativeError(estimate.meanGainUav, exact.meanGainUav);
  estimate.relativeErrorJammer = relativeError(estimate.meanGainJammer, exact.meanGainJammer);
  return estimate;
}

}  // namespace swarmtrack
