#pragma once
// Power control (SPEC §5, Algorithm 3): one interface per family.

#include "swarmtrack/channel/config.hpp"
#include "swarmtrack/core/registry.hpp"
#include "swarmtrack/power/config.hpp"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace swarmtrack {

/// Representative geometry of one slot for one channel, per sub-slot y = 0..Y-1
/// (from the predicted trajectory, SPEC §6); the solver knows no positions.
struct SlotGeometry {
  std::vector<double> linkGain;        ///< representative g (median mean own-link gain)
  std::vector<double> meanGainUav;     ///< g-bar^U
  std::vector<double> meanGainJammer;  ///< g-bar^J
  int population = 0;                  ///< N_c, UAVs on the channel
  int jammers = 0;                     ///< M
  double stepDuration = 0.1;           ///< dt, s
};

/// What a slot's solve reports (written per slot by the engine).
struct SlotReport {
  double kappa = 0.0;      ///< feasibility number (SPEC §5), slot mean
  int iterations = 0;      ///< fixed-point iterations
  double residual = 0.0;   ///< final policy change, W
  double massError = 0.0;  ///< max |mass - 1|
  bool converged = true;
  std::string note;  ///< e.g. "no interior equilibrium (kappa >= 1)"
};

/// Turns (slot geometry, a UAV's energy, its link gain, measured interference)
/// into a transmit power. One instance per channel per run: it may keep the
/// previous slot's solution for a warm start.
class PowerPolicy {
 public:
  virtual ~PowerPolicy() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// One line for `swarmtrack list` (not pure, so test doubles need not define it).
  [[nodiscard]] virtual std::string_view description() const { return {}; }
  /// Prepares the slot (solves the MFG for the MFG variants). `energies` are
  /// the channel's UAV energies at the slot start (the initial distribution).
  virtual SlotReport planSlot(const SlotGeometry& geometry, const std::vector<double>& energies) = 0;
  /// Power of one UAV at sub-slot y: its energy e (J), own link gain g_{i,i'},
  /// and the interference it measures as its two parts, inter-UAV interference
  /// I^U and jamming I^J (W). The parts are separate so that a variant that
  /// ignores jamming (mfg_nojam) can leave I^J out exactly instead of
  /// subtracting an estimate of it. Clipped to [0, min(p_max, e/dt)].
  [[nodiscard]] virtual double transmitPower(int subslot, double energy, double linkGain, double interferenceUav,
                                             double jamming) const = 0;
  /// The same for the channel's UAV `member`: its rank among the channel's
  /// UAVs at the slot start, the order of planSlot's `energies` (-1: a UAV
  /// that joined the channel since). The engine calls this one; the built-in
  /// variants ignore the rank, a per-UAV table (a Python policy) uses it.
  /// From 16384 UAVs the engine calls it from several threads at once.
  [[nodiscard]] virtual double transmitPowerOf(int /*member*/, int subslot, double energy, double linkGain,
                                               double interferenceUav, double jamming) const {
    return transmitPower(subslot, energy, linkGain, interferenceUav, jamming);
  }
};

/// The power policies by the name `power.policy` uses, each with its line for
/// `swarmtrack list` and its factory, in a fixed order.
using PowerPolicyRegistry = Registry<PowerPolicy, const config::PowerConfig&, const config::ChannelConfig&>;
const PowerPolicyRegistry& powerPolicyRegistry();

/// The policy named by `power.policy`. The config reader has checked the
/// name, so an unknown one is a bug (InternalError).
std::unique_ptr<PowerPolicy> makePowerPolicy(const config::PowerConfig& power, const config::ChannelConfig& channel);

}  // namespace swarmtrack
