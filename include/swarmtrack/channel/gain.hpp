#pragma once
// Path gain of eq. (1) and the vectorised received-power kernel.

#include "swarmtrack/channel/config.hpp"

#include <cmath>
#include <cstddef>

namespace swarmtrack {

/// Channel constants taken from the config once (no string compares in loops).
struct ChannelParams {
  double alpha = 4.0;                         ///< path loss exponent
  double dRef = 1.0;                          ///< clamp distance, m
  bool fading = true;                         ///< Nakagami-m fading on
  double nakagamiM = 2.0;                     ///< shape m
  double nakagamiOmega = 1.0;                 ///< spread Omega = E[h]
  double noise = 1e-8;                        ///< sigma^2, W
  double sinrThreshold = 1.9952623149688795;  ///< gamma_th, linear
  double pMax = 0.1;                          ///< W
  double jammerPower = 0.4;                   ///< W
  bool perSubswarm = false;                   ///< channel plan: labels per UAV (not shared)
  int kChannels = 0;                          ///< k_channels: K (0: per_subswarm)
  bool spatialColouring = false;              ///< k_channels: spatial (else round robin)
  bool meanRepresentative = false;  ///< representative g: mean over links (else the median; power.representative_gain)
  config::Interference interference = config::Interference::kExact;  ///< exact | tree | auto
  int treeAbove = 5000;                                              ///< auto: tree from this many UAVs on
  int nearCells = 2;                                                 ///< tree: leaf widths summed exactly
  double theta = 1.0;                                                ///< tree: opening criterion
  int leafSize = 16;                                                 ///< tree: sources per leaf
  bool momentMatched = true;                                         ///< tree: far_fading moment_matched (else mean)

  /// Whether a channel with `uavs` UAVs sums I^U with the tree.
  [[nodiscard]] bool useTree(std::size_t uavs) const {
    return interference == config::Interference::kTree ||
           (interference == config::Interference::kAuto && uavs >= static_cast<std::size_t>(treeAbove));
  }

  static ChannelParams fromConfig(const config::ChannelConfig& channel);
};

/// Path gain max(d, d_ref)^(-alpha) (eq. 1 without fading).
inline double pathGain(double distance, double alpha, double dRef) {
  return std::pow(std::fmax(distance, dRef), -alpha);
}

/// The same from a squared distance; alpha = 4 needs no root and no pow.
inline double pathGainFromSquared(double squaredDistance, double alpha, double dRef) {
  const double clamped = std::fmax(squaredDistance, dRef * dRef);
  if (alpha == 4.0) {
    const double inverse = 1.0 / clamped;
    return inverse * inverse;
  }
  return std::pow(clamped, -0.5 * alpha);
}

/// Sum over k < count of power[k] · fading[k] · pathGain(|source_k − receiver|)
/// for sources in structure-of-arrays form. `fading` may be null (h = 1).
/// This is the hot loop of every run: vectorised, no allocation.
double sumReceivedPower(const double* x, const double* y, const double* z, const double* power, const double* fading,
                        std::size_t count, double receiverX, double receiverY, double receiverZ, double alpha,
                        double dRef);

/// Far nodes of an interference tree in structure-of-arrays form: centroid,
/// Sum w, Sum w^2 and the second moment about the centroid (xx, xy, xz, yy,
/// yz, zz) with its trace, one entry per node.
struct FarNodeColumns {
  const double* x = nullptr;
  const double* y = nullptr;
  const double* z = nullptr;
  const double* w = nullptr;
  const double* w2 = nullptr;
  const double* moment[6] = {};
  const double* trace = nullptr;
  std::size_t count = 0;
};

/// Over the nodes, s1 = Sum of the monopole-and-quadrupole terms
/// (interference_tree.hpp, farTerm) and s2 = Sum w^2 g^2, at the receiver.
/// Vectorised like sumReceivedPower: fixed order for a given binary and CPU.
void sumFarTerms(const FarNodeColumns& nodes, double receiverX, double receiverY, double receiverZ, double alpha,
                 double dRef, double& s1, double& s2);

}  // namespace swarmtrack
