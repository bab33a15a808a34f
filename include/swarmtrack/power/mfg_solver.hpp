#pragma once
// Mean-field-game solver over one slot (SPEC §5; paper §III-C, eqs. 17-29,
// Algorithm 3).
//
// State: energy e on the nodes e_z = z·Δe, z = 0..Z, Δe = e0/Z; each node
// stands for a cell of width Δe, so mass is Σ_z m_z Δe. Time: sub-slots
// y = 0..Y-1 of Δt; m has Y + 1 time levels, the policy and the value
// gradient one row per sub-slot.
//
//   FPK forward (SPEC §5 erratum, upwind, zero flux):
//     m' = m + δt/Δe [p(z+1) m(z+1) − p(z) m(z)] + ν²δt/(2Δe²) [m(z+1) − 2m(z) + m(z−1)]
//   HJB backward (eq. 29, backward difference D⁻u, Neumann ghosts, u(Y) = 0):
//     u' = u + δt [c(p) − p D⁻u] + ν²δt/(2Δe²) [u(z+1) − 2u(z) + u(z−1)]
//   Policy (eq. 21, clipped): p = clip(γ(Ī + σ²)/g + D⁻u/(2 ω1 g²), 0, p_max), p(e = 0) = 0
//   Coupling: Ī^U(y) = (N_c − 2) p̄(y) ḡ^U(y), p̄(y) = Σ_z p m Δe; Ī^J(y) = M p^J ḡ^J(y)
//   Cost (eqs. 19/20, ω1 once): c = ω1 (p g − γ(Ī + σ²))² + ω2 Ī², Ī = Ī^U + Ī^J
//
// ω2 multiplies a term that does not depend on the agent's own power, so it
// shifts u by a function of time only and never changes D⁻u or the policy;
// the policy depends on u only through D⁻u/ω1. For a given mean field u is
// ω1 u₁ + ω2 u₂ with u₂ independent of e, so D⁻u/ω1 = D⁻u₁: ω1 does not move
// the equilibrium policy either (only the value).
//
// When δt_max = Δt (p_max/Δe + ν²/Δe²) > 1 each sub-slot is split into
// ceil(that) equal steps (same policy within the sub-slot), which keeps both
// schemes monotone: m ≥ 0 and a maximum principle for u.
//
// The fixed point is sought in the Y numbers p̄(y), the only channel through
// which the population acts on an agent. Φ(p̄): the best response to Ī(p̄)
// (HJB backward), its density (FPK forward) and the mean power they generate
// (Algorithm 3's alternation). Φ₂(p̄) (default, `instantEquilibrium`): the
// same backward sweep, but in the forward sweep each sub-slot's p̄ is the
// static equilibrium of that sub-slot given its density and value gradient,
// so the strong same-instant coupling (slope κ) is solved exactly and only
// the weaker coupling through the future is iterated. A fixed point of either
// map is a mean-field equilibrium; for κ ≥ 1 there can be many, and the
// static step's `selection` picks one (default: the highest, the "loud"
// equilibrium). Iterations: plain Picard (default; measured to be the most
// robust on Φ₂), damped, Anderson, fictitious play. See docs/model.md §5.

#include "swarmtrack/power/mfg_solver_config.hpp"

#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace swarmtrack {

/// One slot's problem on one channel: representative geometry per sub-slot
/// and the constants of the game.
struct MfgProblem {
  std::vector<double> linkGain;               ///< g(y), representative own-link gain
  std::vector<double> meanGainUav;            ///< ḡ^U(y)
  std::vector<double> meanGainJammer;         ///< ḡ^J(y)
  int population = 0;                         ///< N_c
  int jammers = 0;                            ///< M
  double stepDuration = 0.1;                  ///< Δt, s
  double noisePower = 1e-8;                   ///< σ², W
  double sinrThreshold = 1.9952623149688795;  ///< γ_th, linear
  double pMax = 0.1;                          ///< W
  double jammerPower = 0.4;                   ///< p^J, W
  bool jammingAware = true;                   ///< false: Ī^J dropped from cost and policy (mfg_nojam)
  double energyMax = 1.0;                     ///< e0, J
  int energyIntervals = 50;                   ///< Z
  double energyNoise = 0.01;                  ///< ν
  double omega1 = 1.0;                        ///< SINR cost weight
  double omega2 = 1.0;                        ///< interference cost weight

  [[nodiscard]] int subslots() const { return static_cast<int>(linkGain.size()); }
  [[nodiscard]] int nodes() const { return energyIntervals + 1; }
  [[nodiscard]] double energyStep() const { return energyMax / energyIntervals; }
  /// Throws InternalError on inconsistent sizes or non-positive gains.
  void validate() const;
};

/// How the fixed point is iterated.
struct MfgSolverSettings {
  /// picard: x ← Φ(x); damped: x ← x + θ(Φ(x) − x); anderson: Anderson
  /// acceleration (type II, mixing β); fictitious: x ← x + (Φ(x) − x)/(k + 1).
  using Method = config::FixedPointMethod;
  /// Which static equilibrium a sub-slot takes when there are several (κ ≥ 1).
  using Selection = config::EquilibriumSelection;
  Method method = Method::kPicard;
  /// Solve each sub-slot's static equilibrium in p̄ inside the forward sweep
  /// (the map Φ₂ of docs/model.md §5); false iterates the plain
  /// alternation of Algorithm 3 (map Φ).
  bool instantEquilibrium = true;
  Selection selection = Selection::kHighest;
  int maxIterations = 500;      ///< cap on evaluations of Φ
  double tolerance = 1e-9;      ///< on the policy change of one more best response, W
  double damping = 0.5;         ///< damped: weight of Φ(x)
  int andersonMemory = 5;       ///< Anderson history length (≤ 20)
  double andersonMixing = 1.0;  ///< Anderson mixing β
};

/// Convergence report of one solve.
struct MfgStats {
  int iterations = 0;              ///< evaluations of Φ (each one HJB + one FPK sweep)
  double residual = 0.0;           ///< ‖BR(p̄[p, m]) − p‖∞ of the returned policy, W
  double meanPowerResidual = 0.0;  ///< ‖Φ(p̄) − p̄‖∞ at the returned iterate, W
  double massError = 0.0;          ///< max over time levels of |Σ m Δe − 1|
  double minDensity = 0.0;         ///< min over the table (≥ 0 by construction)
  double kappaMean = 0.0;          ///< κ(y) = γ_th (N_c − 2) ḡ^U / g, mean over sub-slots
  double kappaMin = 0.0;
  double kappaMax = 0.0;
  int substeps = 1;  ///< time steps per sub-slot
  bool converged = false;
  bool warmStarted = false;
  std::string note;                     ///< e.g. "no interior equilibrium (kappa >= 1)"
  std::vector<double> residualHistory;  ///< ‖Φ(p̄_k) − p̄_k‖∞ per iteration
};

/// Tables of one slot's equilibrium; row-major by time, Z + 1 nodes per row.
struct MfgSolution {
  int subslots = 0;                      ///< Y
  int nodes = 0;                         ///< Z + 1
  double energyStep = 0.0;               ///< Δe
  double stepDuration = 0.0;             ///< Δt
  std::vector<double> density;           ///< m, (Y + 1) x nodes, 1/J
  std::vector<double> policy;            ///< p, Y x nodes, W
  std::vector<double> valueGradient;     ///< D⁻u(y + 1, z) used by the policy of sub-slot y, Y x nodes
  std::vector<double> value;             ///< u, (Y + 1) x nodes
  std::vector<double> meanPowerAssumed;  ///< p̄(y) the policy responds to (the fixed-point iterate), W
  std::vector<double> meanPower;         ///< p̄(y) = Σ_z p m Δe that policy and density generate, W
  std::vector<double> interferenceUav;   ///< Ī^U(y) the policy responds to, W
  std::vector<double> jamming;           ///< Ī^J(y), W (also when dropped from the game)
  std::vector<double> kappa;             ///< κ(y)
  MfgStats stats;

  [[nodiscard]] double m(int y, int z) const { return density[static_cast<std::size_t>(y * nodes + z)]; }
  [[nodiscard]] double p(int y, int z) const { return policy[static_cast<std::size_t>(y * nodes + z)]; }
  [[nodiscard]] double u(int y, int z) const { return value[static_cast<std::size_t>(y * nodes + z)]; }
};

// ---- building blocks (exposed for tests and the oracle) -------------------

/// Time steps per sub-slot so that δt (p_max/Δe + ν²/Δe²) ≤ 1.
int fpkSubsteps(double stepDuration, double energyStep, double pMax, double nu);

/// One explicit FPK step (see the header comment). `out` must not alias `m`.
void fpkStep(std::span<const double> m, std::span<const double> p, double dt, double energyStep, double nu,
             std::span<double> out);

/// One explicit HJB step for a fixed policy and cost per node: from u at the
/// later time to u at the earlier time. `out` must not alias `u`.
void hjbStep(std::span<const double> u, std::span<const double> p, std::span<const double> cost, double dt,
             double energyStep, double nu, std::span<double> out);

/// Density on the nodes from sample energies by cloud-in-cell (each sample
/// split between its two nodes; mass and mean kept), normalised to Σ m Δe = 1.
/// Energies are clamped to [0, e0]. Empty input gives the uniform law.
std::vector<double> densityFromEnergies(std::span<const double> energies, double energyMax, int energyIntervals);

/// U(0, e0] on the nodes (end nodes half weight), Σ m Δe = 1.
std::vector<double> uniformDensity(double energyMax, int energyIntervals);

/// Scratch space for staticEquilibrium (no allocation once sized).
struct EquilibriumWorkspace {
  std::vector<std::pair<double, int>> on, full, events;
  std::vector<double> onAt, fullAt;  ///< per node: where a x + c reaches 0 and p_max (highest selection)
};

/// One sub-slot's static equilibrium: a root in [0, p_max] of
///   h(x) = Δe Σ_{z≥1} m_z clip(a x + c_z, 0, p_max) − x,
/// where a = κ (the slope of the SINR-target power in p̄) and c_z =
/// γ(Ī^J + σ²)/g + D⁻u_z/(2 ω1 g²). h(0) ≥ 0 ≥ h(p_max), so a root exists;
/// h is piecewise linear and is scanned exactly over its kinks. For κ < 1 the
/// root is unique; otherwise `selection` picks the lowest, the highest or the
/// one nearest to `hint` (the current iterate).
double staticEquilibrium(std::span<const double> m, std::span<const double> c, double a, double pMax, double energyStep,
                         MfgSolverSettings::Selection selection, double hint, EquilibriumWorkspace& workspace);

class FixedPointMethod;  // one rule of the fixed-point iteration (settings.method)

/// Solves the game of one slot. Keeps its work buffers between calls.
class MfgSolver {
 public:
  explicit MfgSolver(MfgSolverSettings settings = {});
  ~MfgSolver();
  MfgSolver(MfgSolver&&) noexcept;
  MfgSolver& operator=(MfgSolver&&) noexcept;

  [[nodiscard]] const MfgSolverSettings& settings() const { return settings_; }

  /// The equilibrium for `problem` from initial density `m0` (nodes values,
  /// Σ m0 Δe = 1). `warmMeanPower` (size Y) starts the iteration there; empty
  /// means a cold start.
  MfgSolution solve(const MfgProblem& problem, std::span<const double> m0, std::span<const double> warmMeanPower = {});

  /// Φ at a given p̄: the best response, its density and its mean power,
  /// written into `out` (stats untouched). For tests and the oracle.
  void evaluate(const MfgProblem& problem, std::span<const double> m0, std::span<const double> meanPowerIn,
                MfgSolution& out);

  /// The value of a fixed policy (Y x nodes) for a fixed cost (Y x nodes):
  /// the HJB without the minimisation. Returns u, (Y + 1) x nodes.
  static std::vector<double> policyValue(const MfgProblem& problem, std::span<const double> policy,
                                         std::span<const double> cost);

  /// Density from m0 under a fixed policy (Y x nodes). Returns (Y + 1) x nodes.
  static std::vector<double> propagate(const MfgProblem& problem, std::span<const double> m0,
                                       std::span<const double> policy);

 private:
  void prepare(const MfgProblem& problem, MfgSolution& out) const;
  // Best response to the interference of `meanPowerIn`, then its density and mean power.
  void bestResponse(const MfgProblem& problem, std::span<const double> meanPowerIn, MfgSolution& out);
  // Density forward under out.policy; with `instant`, each sub-slot's policy
  // is first rebuilt around that sub-slot's static equilibrium in p̄.
  void forward(const MfgProblem& problem, std::span<const double> m0, bool instant, MfgSolution& out);
  std::vector<double> coldStart(const MfgProblem& problem, std::span<const double> m0) const;
  // The fixed-point loop from x (clipped to [0, p_max]) until converged or
  // maxIterations; leaves the last evaluation of Φ and its stats in `out`.
  void iterate(const MfgProblem& problem, std::span<const double> m0, std::vector<double>& x, MfgSolution& out);
  // ‖BR(p̄[p, m]) − p‖∞ of `out`'s policy: one more best response, into trial_.
  double policyChange(const MfgProblem& problem, const MfgSolution& out);

  MfgSolverSettings settings_;
  std::unique_ptr<FixedPointMethod> method_;  // chosen once from settings_.method
  int substeps_ = 1;
  std::vector<double> cost_, bufferA_, bufferB_;
  EquilibriumWorkspace workspace_;
  MfgSolution trial_;  // one more best response, for the reported residual
};

}  // namespace swarmtrack
