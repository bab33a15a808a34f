#pragma once
// Channel parameters (SPEC §2, eq. 1). Units: W, m.

#include "swarmtrack/core/config/archive.hpp"

#include <string>

namespace swarmtrack::config {

/// One shared channel, one orthogonal channel per sub-swarm, or K orthogonal
/// channels shared out among the sub-swarms.
enum class ChannelPlan { kShared, kPerSubswarm, kKChannels };
inline constexpr std::array<Named<ChannelPlan>, 3> kChannelPlanNames{{{"shared", ChannelPlan::kShared},
                                                                      {"per_subswarm", ChannelPlan::kPerSubswarm},
                                                                      {"k_channels", ChannelPlan::kKChannels}}};

/// k_channels: sub-swarm s on channel s mod K, or a greedy colouring that
/// puts each sub-swarm on the channel whose nearest user is farthest.
enum class ChannelColouring { kRoundRobin, kSpatial };
inline constexpr std::array<Named<ChannelColouring>, 2> kChannelColouringNames{
    {{"round_robin", ChannelColouring::kRoundRobin}, {"spatial", ChannelColouring::kSpatial}}};

/// Small-scale power fading.
enum class Fading { kNakagami, kNone };
inline constexpr std::array<Named<Fading>, 2> kFadingNames{{{"nakagami", Fading::kNakagami}, {"none", Fading::kNone}}};

/// How I^U is summed: every pair (exact), the interference tree (tree), or
/// the tree from `tree_above` UAVs on (auto; the paper's N = 100 stays exact).
enum class Interference { kExact, kTree, kAuto };
inline constexpr std::array<Named<Interference>, 3> kInterferenceNames{
    {{"exact", Interference::kExact}, {"tree", Interference::kTree}, {"auto", Interference::kAuto}}};

/// Fading of the tree's far field: its mean, or one Gamma per receiver with
/// the faded far sum's first two moments (docs/model.md, "Interference tree").
enum class FarFading { kMean, kMomentMatched };
inline constexpr std::array<Named<FarFading>, 2> kFarFadingNames{
    {{"mean", FarFading::kMean}, {"moment_matched", FarFading::kMomentMatched}}};

struct ChannelConfig {
  double path_loss_exponent = 4.0;                             ///< alpha
  double d_ref = 1.0;                                          ///< distances below this are clamped to it, m
  Fading fading = Fading::kNakagami;                           ///< nakagami | none
  double nakagami_m = 2.0;                                     ///< Nakagami shape m (>= 0.5)
  double nakagami_omega = 1.0;                                 ///< Nakagami spread Omega = E[h]
  double noise_power = 1e-8;                                   ///< sigma^2, W
  double sinr_threshold_db = 3.0;                              ///< gamma_th, dB
  double p_max = 0.1;                                          ///< maximum UAV transmit power, W
  double jammer_power = 0.4;                                   ///< p^J, W (jammers always transmit)
  ChannelPlan plan = ChannelPlan::kShared;                     ///< shared | per_subswarm | k_channels
  int channels = 2;                                            ///< k_channels: K orthogonal channels
  ChannelColouring colouring = ChannelColouring::kRoundRobin;  ///< k_channels: round_robin | spatial
  int probes = 8;                                              ///< Proposition 1: probe pairs averaged
  double probe_power_1 = 0.1;                                  ///< Proposition 1: first UAV probe power, W
  double probe_power_2 = 0.05;                                 ///< Proposition 1: second UAV probe power, W
  Interference interference = Interference::kAuto;             ///< exact | tree | auto
  int tree_above = 5000;                                       ///< auto: the tree from this many UAVs on
  int near_cells = 2;                                          ///< tree: leaf widths summed exactly around a receiver
  double theta = 1.0;                                ///< tree: a far cell is one term when size/distance < theta
  int leaf_size = 16;                                ///< tree: most sources in a leaf cell
  FarFading far_fading = FarFading::kMomentMatched;  ///< tree: mean | moment_matched

  template <class A>
  void visit(A& a) {
    a.field("path_loss_exponent", path_loss_exponent, "alpha (eq. 1)", positive());
    a.field("d_ref", d_ref, "reference distance: gains use max(d, d_ref), m", positive());
    a.choice("fading", fading, kFadingNames, "small-scale power fading h");
    a.field("nakagami_m", nakagami_m, "Nakagami shape m", atLeast(0.5));
    a.field("nakagami_omega", nakagami_omega, "Nakagami spread Omega = E[h]", positive());
    a.field("noise_power", noise_power, "sigma^2, W", nonNegative());
    a.field("sinr_threshold_db", sinr_threshold_db, "gamma_th, dB");
    a.field("p_max", p_max, "maximum UAV transmit power, W", nonNegative());
    a.field("jammer_power", jammer_power, "jamming power p^J, W", nonNegative());
    a.choice("plan", plan, kChannelPlanNames, "channel plan");
    a.field("channels", channels, "k_channels: K orthogonal channels", atLeast(1));
    a.choice("colouring", colouring, kChannelColouringNames, "k_channels: sub-swarm to channel rule");
    a.field("probes", probes, "Proposition 1 probe pairs averaged", atLeast(1));
    a.field("probe_power_1", probe_power_1, "Proposition 1 first UAV probe power, W", positive());
    a.field("probe_power_2", probe_power_2, "Proposition 1 second UAV probe power, W", positive());
    a.choice("interference", interference, kInterferenceNames, "I^U summation: exact, tree, or auto (tree_above)");
    a.field("tree_above", tree_above, "auto: the interference tree from this many UAVs on", atLeast(2));
    a.field("near_cells", near_cells, "tree: leaf widths around a receiver's leaf summed exactly", atLeast(0));
    a.field("theta", theta, "tree: opening criterion, cell size / distance < theta", positive());
    a.field("leaf_size", leaf_size, "tree: most sources in a leaf cell", atLeast(1));
    a.choice("far_fading", far_fading, kFarFadingNames, "tree: far-field fading, mean or moment_matched Gamma");
  }
  void validate(const Scope& scope) const {
    if (probe_power_1 == probe_power_2) {
      scope.fail("probe_power_2", probe_power_2, "must differ from probe_power_1 (the two probes must be independent)");
    }
  }
  [[nodiscard]] double sinrThresholdLinear() const { return std::pow(10.0, sinr_threshold_db / 10.0); }
  bool operator==(const ChannelConfig&) const = default;
};

}  // namespace swarmtrack::config
