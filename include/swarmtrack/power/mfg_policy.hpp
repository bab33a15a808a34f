#pragma once
// The mean-field-game power policies: jamfg (JA-MFG, paper §III-C,
// Algorithm 3) and mfg_nojam (the [06] baseline: the same game with the
// jamming mean field Ī^J dropped from cost and policy). Each variant is its own
// file (jamfg.cpp, mfg_nojam.cpp); this is their shared machinery.
//
// planSlot solves the slot's game (warm-started from the previous slot's
// mean power p̄(y)). In execution each UAV uses (SPEC §5)
//   p_i = clip(γ(I_i + σ²)/g_{i,i'} + u_e(t, e_i)/(2 ω1 g²), 0, min(p_max, e_i/Δt))
// with its own link gain and measured interference in the first term and the
// representative g of the sub-slot in the energy term; u_e(t, e) is the
// backward difference D⁻u of the equilibrium, interpolated linearly between
// nodes (constant below Δe and above e0).

#include "swarmtrack/channel/gain.hpp"
#include "swarmtrack/power/mfg_solver.hpp"
#include "swarmtrack/power/power_policy.hpp"

namespace swarmtrack {

class MfgPowerPolicy : public PowerPolicy {
 public:
  MfgPowerPolicy(const config::PowerConfig& power, const config::ChannelConfig& channel, bool jammingAware);

  SlotReport planSlot(const SlotGeometry& geometry, const std::vector<double>& energies) override;
  /// jamfg reacts to I^U + I^J, mfg_nojam to I^U alone.
  [[nodiscard]] double transmitPower(int subslot, double energy, double linkGain, double interferenceUav,
                                     double jamming) const override;

  /// The last slot's equilibrium (tables m, p, u, D⁻u, p̄, Ī) and its problem.
  [[nodiscard]] const MfgSolution& solution() const { return solution_; }
  [[nodiscard]] const MfgProblem& problem() const { return problem_; }
  [[nodiscard]] bool jammingAware() const { return problem_.jammingAware; }
  /// u_e(t, e) at sub-slot y, interpolated as described above.
  [[nodiscard]] double valueGradient(int subslot, double energy) const;

  /// The problem planSlot would solve (constants from the config).
  [[nodiscard]] MfgProblem makeProblem(const SlotGeometry& geometry) const;
  /// The solver settings from the config.
  static MfgSolverSettings settingsFrom(const config::MfgSolverConfig& solver);

 private:
  // Execution rule with the interference the variant reacts to.
  [[nodiscard]] double executionPower(int subslot, double energy, double linkGain, double interference) const;
  [[nodiscard]] int clampSubslot(int subslot) const;

  config::PowerConfig config_;
  ChannelParams channel_;
  MfgProblem problem_;
  MfgSolver solver_;
  MfgSolution solution_;
  bool planned_ = false;
};

}  // namespace swarmtrack
