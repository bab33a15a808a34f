// `swarmtrack repro fig6-9`: the JA-MFG equilibrium of one slot (paper §IV-C,
// Figs. 6-9; SPEC §7 row F6-9) on two slots:
//   paper   a slot of the paper scenario that the engine actually solved
//           (`--paper-slot engine`, default): the Engine runs the scenario up
//           to slot `--slot K` and RunOptions::onSlotPlanned hands over that
//           slot's predicted, time-varying geometry (SPEC §6 step a) and the
//           UAVs' energies at its start. `--paper-slot held` is the former
//           slot: the initial deployment held constant over the slot
//           (exactMeanGains at t = 0).
//   jammed  a constructed jamming-dominated slot (makeJammedCells): 5 jammers
//           on the target ring, 5 UAVs on a 3 m sphere around each.
// The experiment solves each slot's MFE itself (the solver settings of the
// scenario's power.solver, cold start) from the initial density `--density`:
// `uniform` is the paper's U(0, e0]; `budgets` is the empirical density of the
// energies the engine hands to the slot (under `energy: per_slot` these are
// the UAVs' budgets e_i(0) ~ U(0, e0] drawn by the engine's "energy" stream;
// with `held` the same budgets are drawn the same way).
// Writes per slot the mean field m(t, e), the policy p(t, e), cross-sections,
// the geometry over time and a solver comparison (CSV), then summary.json,
// note.md (the §IV-C statements checked against the data) and the PNGs
// (python/plot_fig6_9.py with /usr/bin/python3).
#include "commands.hpp"
#include "process.hpp"
#include "registry.hpp"

#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/channel/mean_field.hpp"
#include "swarmtrack/core/config/scenario.hpp"
#include "swarmtrack/engine/engine.hpp"
#include "swarmtrack/io/output.hpp"
#include "swarmtrack/power/energy.hpp"
#include "swarmtrack/power/mfg_policy.hpp"
#include "swarmtrack/power/reference_slots.hpp"
#include "swarmtrack/power/slot_geometry.hpp"
#include "swarmtrack/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace swarmtrack::experiments {

namespace {

// Energy levels of the cross-sections (Figs. 7 and 9a), J; each is taken at
// the nearest grid node (0.05 J, the paper's level, falls between nodes at Z = 50).
constexpr double kLevels[] = {0.0, 0.05, 0.2, 0.4, 0.6, 0.8, 1.0};

// Fig. 9b thresholds (docs/model.md §5, "F6-9 on an engine slot").
constexpr double kVariesRelativeRange = 0.05;  // geometry "varies": (max - min)/mean of a series >= 5 %
constexpr double kAlignedCorrelation = 0.5;    // the fluctuation "lines up": |r| of the increments >= 0.5
constexpr double kTrackCorrelation = 0.5;      // the course "tracks" the geometry: |r| of the values >= 0.5 ...
constexpr double kFrozenGap = 0.1;             // ... and freezing the geometry moves p by >= 10 % of p_max on average

struct SlotSetup {
  std::string id;                // directory name
  std::string description;       // one line
  SlotGeometry geometry;         // per sub-slot (constant for held and constructed slots)
  bool timeVarying = false;      // geometry predicted by the engine (else held constant)
  bool hasNearest = false;       // nearest-neighbour statistics from positions (held slots only)
  double meanNearest = 0.0;      // mean nearest-neighbour distance over links, m
  double medianNearest = 0.0;    // median, m
  std::vector<double> energies;  // the energies `--density budgets` uses
  std::string energiesSource;    // where they come from (one line)
  nlohmann::json engine;         // the engine's run and its own solve of the slot (engine slots)
};

struct SlotResult {
  SlotSetup setup;
  MfgProblem problem;
  MfgProblem frozenProblem;  // geometry held at its sub-slot-0 values (the counterfactual of Fig. 9b)
  MfgSolution solution;      // default config (the figures)
  MfgSolution alternative;   // the other static-equilibrium selection
  MfgSolution nojam;         // mfg_nojam on the same slot
  MfgSolution frozen;        // default config, frozen geometry
  MfgSolution frozenAlternative;
  std::string selection;
  std::string alternativeSelection;
  nlohmann::json solverRuns = nlohmann::json::array();
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t mid = v.size() / 2;
  return v.size() % 2 == 1 ? v[mid] : 0.5 * (v[mid - 1] + v[mid]);
}

SlotSetup describe(std::string id, std::string description, const Points& uavs, const Points& jammers,
                   const ChannelParams& params, int subslots, double stepDuration) {
  SlotSetup setup;
  setup.id = std::move(id);
  setup.description = std::move(description);
  // One shared channel, as scenarios/paper.yaml (per-sub-swarm channels need the association).
  const std::vector<int> channel(static_cast<std::size_t>(uavs.rows()), 0);
  std::vector<Index> receiver;
  findReceivers(uavs, channel, receiver);
  const MeanFieldGains gains = exactMeanGains(uavs, jammers, receiver, channel, -1, params);
  setup.geometry = constantSlotGeometry(gains, static_cast<int>(jammers.rows()), subslots, stepDuration);
  std::vector<double> nearest;
  for (std::size_t i = 0; i < receiver.size(); ++i) {
    if (receiver[i] == kNoIndex) continue;
    nearest.push_back((uavs.row(static_cast<Eigen::Index>(i)) - uavs.row(receiver[i])).norm());
  }
  double sum = 0.0;
  for (double d : nearest) sum += d;
  setup.hasNearest = true;
  setup.meanNearest = nearest.empty() ? 0.0 : sum / static_cast<double>(nearest.size());
  setup.medianNearest = median(nearest);
  return setup;
}

nlohmann::json reportJson(const SlotReport& r) {
  return {{"kappa_mean", r.kappa},     {"iterations", r.iterations}, {"residual_w", r.residual},
          {"mass_error", r.massError}, {"converged", r.converged},   {"note", r.note}};
}

// The paper slot the engine solved: run the scenario up to slot `slotIndex`
// and keep what onSlotPlanned hands over for channel 0 (the only channel of
// a shared plan).
SlotSetup engineSlot(const config::ScenarioConfig& cfg, std::uint64_t seed, int slotIndex) {
  config::ScenarioConfig runCfg = cfg;
  // The engine plans slot K before its first step, and plans it only while
  // step < max_steps: K·Y + 1 steps run (the slots before K and one step of K).
  const long long steps = static_cast<long long>(slotIndex) * cfg.time.subslots + 1;
  if (steps > std::numeric_limits<int>::max()) throw std::invalid_argument("fig6-9: --slot too large");
  runCfg.time.max_steps = static_cast<int>(steps);
  const Engine engine{Scenario(runCfg)};
  RunOptions options;
  options.seed = seed;
  options.recordTrajectories = false;
  bool captured = false;
  SlotSetup setup;
  SlotReport engineReport;
  options.onSlotPlanned = [&](int slot, int channel, const SlotGeometry& geometry, const std::vector<double>& energies,
                              const SlotReport& report) {
    if (slot != slotIndex || channel != 0) return;
    captured = true;
    setup.geometry = geometry;
    setup.energies = energies;
    engineReport = report;
  };
  const RunResult run = engine.run(options);
  if (!captured) {
    throw std::runtime_error("fig6-9: the engine never planned slot " + std::to_string(slotIndex) + " (the run " +
                             (run.summary.completed ? "completed at step " + std::to_string(run.summary.completionStep)
                                                    : "stopped after " + std::to_string(run.summary.steps) + " steps") +
                             "); choose a smaller --slot");
  }
  const int channels = ChannelParams::fromConfig(cfg.channel).perSubswarm ? cfg.world.targets : 1;
  setup.id = "paper";
  setup.timeVarying = true;
  std::ostringstream description;
  description << "slot " << slotIndex << " of the paper scenario as the engine solved it (seed " << seed << ", "
              << cfg.association.clusterer << " + " << cfg.planning.planner << " + " << cfg.power.policy
              << "; t = " << slotIndex * cfg.time.slot_duration << " to " << (slotIndex + 1) * cfg.time.slot_duration
              << " s): geometry per sub-slot from the predicted trajectory, "
              << (channels == 1 ? "one shared channel" : "channel 0 of " + std::to_string(channels));
  setup.description = description.str();
  setup.energiesSource = "the energies the engine handed to slot " + std::to_string(slotIndex) +
                         "'s solve (`energy: " + cfg.power.energy + "`" +
                         (cfg.power.energy == "per_slot" ? ": the UAVs' budgets, reset at each slot start" : "") + ")";
  setup.engine = {{"slot", slotIndex},
                  {"channel", 0},
                  {"channels", channels},
                  {"max_steps", runCfg.time.max_steps},
                  {"steps_run", run.summary.steps},
                  {"power_policy", cfg.power.policy},
                  {"initial_density", cfg.power.solver.initial_density},
                  {"warm_start", cfg.power.solver.warm_start && slotIndex > 0},
                  {"energy", cfg.power.energy},
                  {"report", reportJson(engineReport)}};
  return setup;
}

std::vector<double> initialDensity(const std::string& mode, const config::ScenarioConfig& cfg,
                                   const std::vector<double>& energies) {
  if (mode == "uniform") return uniformDensity(cfg.power.energy_max, cfg.power.energy_grid);
  return densityFromEnergies(energies, cfg.power.energy_max, cfg.power.energy_grid);
}

nlohmann::json statsJson(const MfgStats& s) {
  return {{"iterations", s.iterations},
          {"residual_w", s.residual},
          {"mean_power_residual_w", s.meanPowerResidual},
          {"mass_error", s.massError},
          {"min_density", s.minDensity},
          {"kappa_mean", s.kappaMean},
          {"kappa_min", s.kappaMin},
          {"kappa_max", s.kappaMax},
          {"substeps", s.substeps},
          {"converged", s.converged},
          {"note", s.note}};
}

SlotResult solveSlot(const SlotSetup& setup, const config::ScenarioConfig& cfg, const std::vector<double>& m0) {
  SlotResult result;
  result.setup = setup;
  auto policy = makePowerPolicy(
      [&] {
        config::PowerConfig power = cfg.power;
        power.policy = "jamfg";
        return power;
      }(),
      cfg.channel);
  auto& mfg = dynamic_cast<MfgPowerPolicy&>(*policy);
  result.problem = mfg.makeProblem(setup.geometry);
  result.problem.validate();
  result.frozenProblem = result.problem;
  for (auto* series :
       {&result.frozenProblem.linkGain, &result.frozenProblem.meanGainUav, &result.frozenProblem.meanGainJammer}) {
    series->assign(series->size(), series->front());
  }
  const MfgSolverSettings settings = MfgPowerPolicy::settingsFrom(cfg.power.solver);
  result.selection = cfg.power.solver.selection;
  MfgSolver solver(settings);
  result.solution = solver.solve(result.problem, m0);
  result.frozen = solver.solve(result.frozenProblem, m0);

  MfgSolverSettings other = settings;
  other.selection = settings.selection == MfgSolverSettings::Selection::lowest ? MfgSolverSettings::Selection::highest
                                                                               : MfgSolverSettings::Selection::lowest;
  result.alternativeSelection = other.selection == MfgSolverSettings::Selection::lowest ? "lowest" : "highest";
  MfgSolver otherSolver(other);
  result.alternative = otherSolver.solve(result.problem, m0);
  result.frozenAlternative = otherSolver.solve(result.frozenProblem, m0);

  MfgProblem unaware = result.problem;
  unaware.jammingAware = false;
  result.nojam = solver.solve(unaware, m0);

  // Solver comparison on this slot: every method, with and without the static-equilibrium step.
  for (auto method : {MfgSolverSettings::Method::picard, MfgSolverSettings::Method::damped,
                      MfgSolverSettings::Method::anderson, MfgSolverSettings::Method::fictitious}) {
    for (bool instant : {true, false}) {
      MfgSolverSettings s = settings;
      s.method = method;
      s.instantEquilibrium = instant;
      MfgSolver trial(s);
      const MfgSolution run = trial.solve(result.problem, m0);
      const char* name = method == MfgSolverSettings::Method::picard     ? "picard"
                         : method == MfgSolverSettings::Method::anderson ? "anderson"
                         : method == MfgSolverSettings::Method::damped   ? "damped"
                                                                         : "fictitious";
      // Oscillation: sign changes of the successive residual differences in the last 50 iterations.
      const auto& h = run.stats.residualHistory;
      int turns = 0;
      for (std::size_t k = h.size() > 52 ? h.size() - 50 : 2; k < h.size(); ++k) {
        if ((h[k] - h[k - 1]) * (h[k - 1] - h[k - 2]) < 0.0) ++turns;
      }
      result.solverRuns.push_back({{"method", name},
                                   {"instant_equilibrium", instant},
                                   {"iterations", run.stats.iterations},
                                   {"residual_w", run.stats.residual},
                                   {"mean_power_residual_w", run.stats.meanPowerResidual},
                                   {"converged", run.stats.converged},
                                   {"residual_turns_last50", turns}});
    }
  }
  return result;
}

int nodeOf(double energy, double de, int nodes) {
  return std::clamp(static_cast<int>(std::lround(energy / de)), 0, nodes - 1);
}

// Representative link distance: the g of the median link inverted through
// eq. (1) without fading, d = (g/Ω)^(-1/α) (d_ref where the link is shorter).
double linkDistance(double gain, const ChannelParams& params) {
  return std::pow(gain / params.nakagamiOmega, -1.0 / params.alpha);
}

// Fig. 9a's curves in one series: the policy at the cross-section levels
// above e = 0 (p = 0 there), averaged over the levels, per sub-slot.
std::vector<double> levelPower(const MfgSolution& s) {
  std::vector<double> out(static_cast<std::size_t>(s.subslots), 0.0);
  int levels = 0;
  for (double level : kLevels) {
    const int z = nodeOf(level, s.energyStep, s.nodes);
    if (z == 0) continue;
    ++levels;
    for (int t = 0; t < s.subslots; ++t) out[static_cast<std::size_t>(t)] += s.p(t, z);
  }
  for (double& v : out) v /= std::max(levels, 1);
  return out;
}

void writeTables(const std::filesystem::path& dir, const SlotResult& r, const ChannelParams& params) {
  const MfgSolution& s = r.solution;
  const double dt = s.stepDuration;
  const double de = s.energyStep;
  io::CsvTable field({"t_s", "e_j", "m_per_j"});
  for (int t = 0; t <= s.subslots; ++t) {
    for (int z = 0; z < s.nodes; ++z) field.row({t * dt, z * de, s.m(t, z)});
  }
  field.write(dir / "mean_field.csv");
  io::CsvTable policy({"t_s", "e_j", "p_w", "value_gradient"});
  for (int t = 0; t < s.subslots; ++t) {
    for (int z = 0; z < s.nodes; ++z) {
      policy.row({t * dt, z * de, s.p(t, z), s.valueGradient[static_cast<std::size_t>(t * s.nodes + z)]});
    }
  }
  policy.write(dir / "policy.csv");

  std::vector<std::string> header = {"t_s"};
  for (double level : kLevels) {
    std::ostringstream name;
    name << "e_" << nodeOf(level, de, s.nodes) * de;
    header.push_back(name.str());
  }
  io::CsvTable densitySections(header);
  for (int t = 0; t <= s.subslots; ++t) {
    std::vector<double> row = {t * dt};
    for (double level : kLevels) row.push_back(s.m(t, nodeOf(level, de, s.nodes)) * de);  // probability of the node
    densitySections.row(row);
  }
  densitySections.write(dir / "density_sections.csv");
  io::CsvTable policySections(header);
  for (int t = 0; t < s.subslots; ++t) {
    std::vector<double> row = {t * dt};
    for (double level : kLevels) row.push_back(s.p(t, nodeOf(level, de, s.nodes)));
    policySections.row(row);
  }
  policySections.write(dir / "policy_sections.csv");

  // Geometry over the slot (Fig. 9b) and the mean powers. The nearest-neighbour
  // mean and median come from positions and exist only for held slots (the
  // engine hands over the representative gains, not the positions).
  const MfgProblem& p = r.problem;
  std::vector<std::string> columns = {"t_s", "d_link_m"};
  if (r.setup.hasNearest) {
    columns.emplace_back("d_nearest_mean_m");
    columns.emplace_back("d_nearest_median_m");
  }
  for (const char* c : {"g_link", "g_bar_uav", "g_bar_jammer", "i_bar_uav_w", "i_bar_jam_w", "p_bar_w", "kappa",
                        "p_bar_alternative_w", "p_bar_nojam_w", "p_bar_frozen_w", "p_levels_w", "p_levels_frozen_w"}) {
    columns.emplace_back(c);
  }
  io::CsvTable geometry(columns);
  const std::vector<double> levels = levelPower(s);
  const std::vector<double> levelsFrozen = levelPower(r.frozen);
  for (int t = 0; t < s.subslots; ++t) {
    const auto k = static_cast<std::size_t>(t);
    std::vector<double> row = {t * dt, linkDistance(p.linkGain[k], params)};
    if (r.setup.hasNearest) {
      row.push_back(r.setup.meanNearest);
      row.push_back(r.setup.medianNearest);
    }
    for (double v :
         {p.linkGain[k], p.meanGainUav[k], p.meanGainJammer[k], (p.population - 2) * s.meanPower[k] * p.meanGainUav[k],
          s.jamming[k], s.meanPower[k], s.kappa[k], r.alternative.meanPower[k], r.nojam.meanPower[k],
          r.frozen.meanPower[k], levels[k], levelsFrozen[k]}) {
      row.push_back(v);
    }
    geometry.row(row);
  }
  geometry.write(dir / "geometry.csv");
  io::CsvTable solver({"method", "instant_equilibrium", "iterations", "residual_w", "converged"});
  for (const auto& run : r.solverRuns) {
    solver.rowText({run["method"].get<std::string>(), run["instant_equilibrium"].get<bool>() ? "true" : "false",
                    std::to_string(run["iterations"].get<int>()), io::formatCell(run["residual_w"].get<double>()),
                    run["converged"].get<bool>() ? "true" : "false"});
  }
  solver.write(dir / "solver.csv");
}

// ---- the §IV-C statements, measured -----------------------------------------

struct Verdict {
  std::string statement;
  std::string verdict;  // holds | does not hold | partly | not testable here
  std::string evidence;
};

std::string fmt(double v, int precision = 3) {
  std::ostringstream out;
  out << std::setprecision(precision) << v;
  return out.str();
}

// ---- Fig. 9b: does the geometry vary, and does the power follow it? ---------

struct SeriesVariation {
  double start = 0.0, end = 0.0, min = 0.0, max = 0.0, mean = 0.0;
  double relativeRange = 0.0;  // (max - min) / mean
};

SeriesVariation variation(const std::vector<double>& x) {
  SeriesVariation v;
  if (x.empty()) return v;
  v.start = x.front();
  v.end = x.back();
  v.min = *std::min_element(x.begin(), x.end());
  v.max = *std::max_element(x.begin(), x.end());
  double sum = 0.0;
  for (double e : x) sum += e;
  v.mean = sum / static_cast<double>(x.size());
  v.relativeRange = v.mean != 0.0 ? (v.max - v.min) / std::abs(v.mean) : 0.0;
  return v;
}

// Pearson correlation; nullopt when either series is constant (to rounding).
std::optional<double> correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n < 3) return std::nullopt;
  double ma = 0.0;
  double mb = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    ma += a[k];
    mb += b[k];
  }
  ma /= static_cast<double>(n);
  mb /= static_cast<double>(n);
  double sab = 0.0;
  double saa = 0.0;
  double sbb = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    sab += (a[k] - ma) * (b[k] - mb);
    saa += (a[k] - ma) * (a[k] - ma);
    sbb += (b[k] - mb) * (b[k] - mb);
  }
  const double scaleA = std::max(std::abs(ma), 1e-300);
  const double scaleB = std::max(std::abs(mb), 1e-300);
  if (std::sqrt(saa / static_cast<double>(n)) <= 1e-12 * scaleA ||
      std::sqrt(sbb / static_cast<double>(n)) <= 1e-12 * scaleB || saa <= 0.0 || sbb <= 0.0) {
    return std::nullopt;
  }
  return sab / std::sqrt(saa * sbb);
}

std::vector<double> increments(const std::vector<double>& x) {
  std::vector<double> out;
  for (std::size_t k = 1; k < x.size(); ++k) out.push_back(x[k] - x[k - 1]);
  return out;
}

double totalVariation(const std::vector<double>& x) {
  double tv = 0.0;
  for (std::size_t k = 1; k < x.size(); ++k) tv += std::abs(x[k] - x[k - 1]);
  return tv;
}

struct GeometryTest {
  bool timeVarying = false;
  std::vector<std::string> names;                               // d_link, g-bar^U, g-bar^J, kappa
  std::vector<SeriesVariation> variations;                      // per series
  std::vector<std::optional<double>> levelCorrelation;          // r(p_levels, series)
  std::vector<std::optional<double>> stepCorrelation;           // r(Δp_levels, Δseries)
  std::vector<std::optional<double>> meanPowerStepCorrelation;  // r(Δp-bar, Δseries)
  double variationLevels = 0.0;                                 // total variation of p_levels over the slot, W
  double variationLevelsFrozen = 0.0;                           // the same on the frozen geometry, W
  double variationMean = 0.0;                                   // total variation of p-bar, W
  double variationMeanFrozen = 0.0;
  double maxLevelGap = 0.0;   // max_t |p_levels - p_levels frozen|, W
  double meanLevelGap = 0.0;  // mean_t of the same, W
  double pMax = 0.0;
  bool varies = false;
  bool aligned = false;   // the fluctuation (increments) lines up with the geometry's
  bool tracks = false;    // the slow course follows the geometry, and the geometry changes it
  double bestStep = 0.0;  // the r of the increments with the largest magnitude (d_link, g-bar^U, g-bar^J)
  std::string bestStepName;
  double bestLevel = 0.0;  // the r of the values with the largest magnitude
  std::string bestLevelName;
};

GeometryTest testGeometry(const MfgProblem& p, const MfgSolution& s, const MfgSolution& frozen,
                          const ChannelParams& params, bool timeVarying) {
  GeometryTest g;
  g.timeVarying = timeVarying;
  std::vector<double> dLink;
  for (double gain : p.linkGain) dLink.push_back(linkDistance(gain, params));
  const std::vector<std::vector<double>> series = {dLink, p.meanGainUav, p.meanGainJammer, s.kappa};
  g.names = {"d_link", "g-bar^U", "g-bar^J", "kappa"};
  const std::vector<double> levels = levelPower(s);
  const std::vector<double> levelsFrozen = levelPower(frozen);
  const std::vector<double> dLevels = increments(levels);
  const std::vector<double> dMean = increments(s.meanPower);
  for (std::size_t k = 0; k < series.size(); ++k) {
    g.variations.push_back(variation(series[k]));
    g.levelCorrelation.push_back(correlation(levels, series[k]));
    g.stepCorrelation.push_back(correlation(dLevels, increments(series[k])));
    g.meanPowerStepCorrelation.push_back(correlation(dMean, increments(series[k])));
  }
  g.variationLevels = totalVariation(levels);
  g.variationLevelsFrozen = totalVariation(levelsFrozen);
  g.variationMean = totalVariation(s.meanPower);
  g.variationMeanFrozen = totalVariation(frozen.meanPower);
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const double gap = std::abs(levels[k] - levelsFrozen[k]);
    g.maxLevelGap = std::max(g.maxLevelGap, gap);
    g.meanLevelGap += gap / static_cast<double>(levels.size());
  }
  g.pMax = p.pMax;
  for (std::size_t k = 0; k < 3; ++k) g.varies = g.varies || g.variations[k].relativeRange >= kVariesRelativeRange;
  // Over the three geometric series of Fig. 9b (kappa, their combination, is reported only).
  for (std::size_t k = 0; k < 3; ++k) {
    if (g.stepCorrelation[k] && std::abs(*g.stepCorrelation[k]) > std::abs(g.bestStep)) {
      g.bestStep = *g.stepCorrelation[k];
      g.bestStepName = g.names[k];
    }
    if (g.levelCorrelation[k] && std::abs(*g.levelCorrelation[k]) > std::abs(g.bestLevel)) {
      g.bestLevel = *g.levelCorrelation[k];
      g.bestLevelName = g.names[k];
    }
  }
  g.aligned = std::abs(g.bestStep) >= kAlignedCorrelation;
  g.tracks = std::abs(g.bestLevel) >= kTrackCorrelation && g.meanLevelGap >= kFrozenGap * p.pMax;
  return g;
}

std::string correlationText(const std::optional<double>& r) { return r ? fmt(*r, 2) : "n/a"; }

std::vector<Verdict> judgeGeometry(const GeometryTest& g) {
  const std::string varyStatement = "Fig. 9b: d(X_i, X_i'), g-bar^U and g-bar^J vary over time";
  const std::string explainStatement = "Fig. 9b: the geometry's variation explains the power's fluctuation (Fig. 9a)";
  if (!g.timeVarying) {
    const std::string why =
        "the geometry is held constant over this slot by construction, so any time variation of p comes from the "
        "horizon (u(T) = 0) and the mean field's evolution, not from the geometry";
    return {{varyStatement, "not testable here", why}, {explainStatement, "not testable here", why}};
  }
  std::ostringstream vary;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& v = g.variations[k];
    vary << (k > 0 ? "; " : "") << g.names[k] << " " << fmt(v.start) << " -> " << fmt(v.end) << " (range "
         << fmt(100.0 * v.relativeRange, 2) << " % of its mean)";
  }
  vary << "; kappa " << fmt(g.variations[3].start) << " -> " << fmt(g.variations[3].end) << " (threshold: a range of "
       << fmt(100.0 * kVariesRelativeRange) << " %)";
  std::ostringstream explain;
  explain << "p = the policy at the Fig. 9a levels (mean over the levels). Fluctuation: r(increments of p, increments "
             "of d_link / g-bar^U / g-bar^J / kappa) = ";
  for (std::size_t k = 0; k < 4; ++k) explain << (k > 0 ? " / " : "") << correlationText(g.stepCorrelation[k]);
  explain << " (p-bar: ";
  for (std::size_t k = 0; k < 4; ++k) explain << (k > 0 ? " / " : "") << correlationText(g.meanPowerStepCorrelation[k]);
  explain << "). Course: r(p, the same) = ";
  for (std::size_t k = 0; k < 4; ++k) explain << (k > 0 ? " / " : "") << correlationText(g.levelCorrelation[k]);
  explain << "; with the geometry frozen at t = 0, p differs by " << fmt(g.meanLevelGap) << " W on average (max "
          << fmt(g.maxLevelGap) << " W) and its total variation is " << fmt(g.variationLevelsFrozen) << " W against "
          << fmt(g.variationLevels) << " W. Fluctuation lines up: " << (g.aligned ? "yes" : "no")
          << "; course tracks the geometry: " << (g.tracks ? "yes" : "no")
          << " (thresholds: |r| of increments >= " << fmt(kAlignedCorrelation)
          << "; |r| of values >= " << fmt(kTrackCorrelation) << " and a mean gap >= " << fmt(kFrozenGap * g.pMax)
          << " W)";
  const std::string explainVerdict = !g.varies               ? "does not hold"
                                     : g.aligned && g.tracks ? "holds"
                                     : g.aligned || g.tracks ? "partly"
                                                             : "does not hold";
  return {{varyStatement, g.varies ? "holds" : "does not hold", vary.str()},
          {explainStatement, explainVerdict, explain.str()}};
}

nlohmann::json geometryJson(const GeometryTest& g) {
  nlohmann::json series = nlohmann::json::array();
  auto opt = [](const std::optional<double>& r) { return r ? nlohmann::json(*r) : nlohmann::json(nullptr); };
  for (std::size_t k = 0; k < g.names.size(); ++k) {
    const auto& v = g.variations[k];
    series.push_back({{"name", g.names[k]},
                      {"start", v.start},
                      {"end", v.end},
                      {"min", v.min},
                      {"max", v.max},
                      {"mean", v.mean},
                      {"relative_range", v.relativeRange},
                      {"r_levels", opt(g.levelCorrelation[k])},
                      {"r_increments", opt(g.stepCorrelation[k])},
                      {"r_increments_mean_power", opt(g.meanPowerStepCorrelation[k])}});
  }
  return {{"time_varying", g.timeVarying},
          {"series", series},
          {"total_variation_p_levels_w", g.variationLevels},
          {"total_variation_p_levels_frozen_w", g.variationLevelsFrozen},
          {"total_variation_p_bar_w", g.variationMean},
          {"total_variation_p_bar_frozen_w", g.variationMeanFrozen},
          {"max_gap_p_levels_w", g.maxLevelGap},
          {"mean_gap_p_levels_w", g.meanLevelGap},
          {"varies", g.varies},
          {"aligned", g.aligned},
          {"tracks", g.tracks},
          {"best_increment_correlation", g.bestStep},
          {"best_increment_series", g.bestStepName},
          {"best_value_correlation", g.bestLevel},
          {"best_value_series", g.bestLevelName}};
}

std::vector<Verdict> judge(const MfgSolution& s, double pMax, const GeometryTest& geometry) {
  std::vector<Verdict> out;
  const double de = s.energyStep;
  const double dt = s.stepDuration;
  const int top = s.nodes - 1;
  const int y = s.subslots;
  auto massAbove = [&](int t, double energy) {
    double mass = 0.0;
    for (int z = 0; z < s.nodes; ++z) {
      if (z * de >= energy - 1e-12) mass += s.m(t, z) * de;
    }
    return mass;
  };

  {  // Fig. 6: zero energy level rises over time
    double up = 0.0;
    double down = 0.0;
    int falls = 0;
    for (int t = 1; t <= y; ++t) {
      const double change = (s.m(t, 0) - s.m(t - 1, 0)) * de;
      if (change > 0.0) up += change;
      if (change < -1e-12) {
        down -= change;
        ++falls;
      }
    }
    const double start = s.m(0, 0) * de;
    const double end = s.m(y, 0) * de;
    const bool rises = end > start + 1e-6;
    out.push_back({"Fig. 6: the probability at the zero energy level increases over time",
                   rises && down <= 0.05 * up ? "holds" : (rises ? "partly" : "does not hold"),
                   "P(e = 0) goes from " + fmt(start) + " to " + fmt(end) + "; it falls in " + std::to_string(falls) +
                       " of " + std::to_string(y) + " steps, by " + fmt(up > 0 ? 100.0 * down / up : 0.0) +
                       " % of its total rise"});
  }
  {  // Fig. 6: higher levels decrease
    const double start = massAbove(0, 0.5);
    const double end = massAbove(y, 0.5);
    int increases = 0;
    for (int t = 1; t <= y; ++t) increases += massAbove(t, 0.5) > massAbove(t - 1, 0.5) + 1e-12 ? 1 : 0;
    out.push_back({"Fig. 6: the probability at higher energy levels decreases over time",
                   end < start && increases == 0 ? "holds" : (end < start ? "partly" : "does not hold"),
                   "P(e >= 0.5 J) goes from " + fmt(start) + " to " + fmt(end) + "; it rises in " +
                       std::to_string(increases) + " steps"});
  }
  {  // Fig. 6: not everybody runs out
    const double left = massAbove(y, 0.1);
    const double empty = s.m(y, 0) * de;
    out.push_back({"Fig. 6: higher (not full) levels do not drop to 0; not all UAVs run out of energy",
                   left > 0.01 ? "holds" : "does not hold",
                   "at t = T, P(e >= 0.1 J) = " + fmt(left) + ", P(e = 0) = " + fmt(empty)});
  }
  {  // Fig. 7: 0.05 J rises rapidly at first, then stays
    const int z = nodeOf(0.05, de, s.nodes);
    const double start = s.m(0, z);
    double peak = start;
    for (int t = 0; t <= y; ++t) peak = std::max(peak, s.m(t, z));
    const double rise = peak - start;
    std::string verdict;
    std::string evidence =
        "node " + fmt(z * de) + " J: P starts at " + fmt(start * de) + ", peaks at " + fmt(peak * de);
    if (rise <= 0.05 * start) {
      verdict = "does not hold";
      evidence += " (never rises by more than 5 %)";
    } else {
      int reach = 0;  // first time within 80 % of the full rise
      while (reach < y && s.m(reach, z) - start < 0.8 * rise) ++reach;
      double lo = s.m(reach, z);
      double hi = lo;
      for (int t = reach; t <= y; ++t) {
        lo = std::min(lo, s.m(t, z));
        hi = std::max(hi, s.m(t, z));
      }
      const bool rapid = reach * dt <= 0.2 * y * dt;
      const bool flat = hi - lo <= 0.25 * peak;
      verdict = rapid && flat ? "holds" : (rapid || flat ? "partly" : "does not hold");
      evidence += "; 80 % of the rise reached after " + fmt(reach * dt) + " s, then P stays in [" + fmt(lo * de) +
                  ", " + fmt(hi * de) + "]";
    }
    out.push_back(
        {"Fig. 7: the probability at 0.05 J rises rapidly at first, then remains almost unchanged", verdict, evidence});
  }
  {  // Fig. 7: full level falls to zero immediately
    int below = -1;
    for (int t = 0; t <= y; ++t) {
      if (s.m(t, top) < 0.01 * s.m(0, top)) {
        below = t;
        break;
      }
    }
    const bool holds = below >= 0 && below * dt <= 0.1 * y * dt;
    out.push_back({"Fig. 7: the probability at the full energy level immediately falls to zero",
                   holds ? "holds" : "does not hold",
                   below >= 0 ? "P(e = e0) falls below 1 % of its start after " + fmt(below * dt) +
                                    " s (T = " + fmt(y * dt) + " s)"
                              : "P(e = e0) never falls below 1 % of its start"});
  }
  {  // Fig. 8: higher energy, higher power
    int violations = 0;
    int rising = 0;
    for (int t = 0; t < y; ++t) {
      for (int z = 1; z + 1 < s.nodes; ++z) violations += s.p(t, z + 1) < s.p(t, z) - 1e-12 ? 1 : 0;
      rising += s.p(t, top) > s.p(t, 1) + 1e-9 ? 1 : 0;
    }
    out.push_back({"Fig. 8: UAVs with higher energy transmit with higher power",
                   violations == 0 && rising > 0 ? "holds" : (violations == 0 ? "partly" : "does not hold"),
                   "p(t, e) non-decreasing in e at every t: " + std::string(violations == 0 ? "yes" : "no") + " (" +
                       std::to_string(violations) + " violations); p(e0) > p(Δe) in " + std::to_string(rising) +
                       " of " + std::to_string(y) + " sub-slots"});
  }
  {  // Fig. 9a: power fluctuates greatly with time, especially at the end
    double worstRange = 0.0;
    double lateShare = 0.0;
    int reversals = 0;
    int counted = 0;
    for (double level : kLevels) {
      const int z = nodeOf(level, de, s.nodes);
      if (z == 0) continue;  // p = 0 at e = 0
      double lo = s.p(0, z);
      double hi = lo;
      double variation = 0.0;
      double late = 0.0;
      double previous = 0.0;
      for (int t = 1; t < y; ++t) {
        lo = std::min(lo, s.p(t, z));
        hi = std::max(hi, s.p(t, z));
        const double step = s.p(t, z) - s.p(t - 1, z);
        variation += std::abs(step);
        if (2 * t >= y) late += std::abs(step);
        if (std::abs(step) > 1e-6 * pMax) {
          if (previous * step < 0.0) ++reversals;
          previous = step;
        }
      }
      worstRange = std::max(worstRange, hi - lo);
      if (variation > 0.0) {
        lateShare += late / variation;
        ++counted;
      }
    }
    lateShare = counted > 0 ? lateShare / counted : 0.0;
    const bool great = worstRange > 0.2 * pMax && reversals >= 2;
    const bool atEnd = lateShare > 0.5;
    out.push_back({"Fig. 9a: the optimal power fluctuates greatly with time, especially at the end",
                   great && atEnd ? "holds" : (great || atEnd ? "partly" : "does not hold"),
                   "largest range over time at one level: " + fmt(worstRange) + " W; " + std::to_string(reversals) +
                       " reversals over the levels; share of the variation in the second half of the slot: " +
                       fmt(100.0 * lateShare) + " % (mean over levels)"});
  }
  for (auto& v : judgeGeometry(geometry)) out.push_back(std::move(v));
  return out;
}

nlohmann::json verdictsJson(const std::vector<Verdict>& verdicts) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& v : verdicts)
    out.push_back({{"statement", v.statement}, {"verdict", v.verdict}, {"evidence", v.evidence}});
  return out;
}

std::string statsLine(const MfgStats& s) {
  std::ostringstream out;
  out << "kappa " << fmt(s.kappaMean, 4) << ", " << s.iterations << " iterations, residual " << fmt(s.residual, 3)
      << " W, mass error " << fmt(s.massError, 3) << (s.converged ? ", converged" : ", NOT converged");
  return out.str();
}

GeometryTest mainTest(const SlotResult& r, const ChannelParams& params) {
  return testGeometry(r.problem, r.solution, r.frozen, params, r.setup.timeVarying);
}

GeometryTest alternativeTest(const SlotResult& r, const ChannelParams& params) {
  return testGeometry(r.problem, r.alternative, r.frozenAlternative, params, r.setup.timeVarying);
}

std::string rangeText(const std::vector<double>& x, int precision = 3) {
  const SeriesVariation v = variation(x);
  if (v.relativeRange == 0.0) return fmt(v.start, precision);
  return fmt(v.start, precision) + " -> " + fmt(v.end, precision) + " (min " + fmt(v.min, precision) + ", max " +
         fmt(v.max, precision) + ")";
}

std::string noteMarkdown(const std::vector<SlotResult>& slots, std::uint64_t seed, const std::string& density,
                         const std::string& paperSlot, const ChannelParams& params) {
  std::ostringstream md;
  md << "# F6-9: JA-MFG equilibrium of one slot (paper §IV-C, Figs. 6-9)\n\n"
     << "Generated by `swarmtrack repro fig6-9` (seed " << seed << ", `--paper-slot " << paperSlot
     << "`, initial density `" << density
     << "`: " << (density == "uniform" ? "the paper's U(0, e0]" : "the empirical density of the slot's energies")
     << "). Modelling choices: docs/model.md §5.\n\n";
  if (paperSlot == "engine") {
    md << "The paper slot is one the engine solved: its geometry (representative link gain g, g-bar^U, g-bar^J per "
          "sub-slot) is the engine's prediction of the slot (SPEC §6 step a, a dry run of the planner), handed over "
          "by `RunOptions::onSlotPlanned`; this experiment solves the slot's MFE again with the scenario's solver "
          "settings from a cold start and its own initial density. Fig. 9b's test compares the equilibrium with the "
          "one on the same slot with the geometry frozen at its t = 0 values (the counterfactual). The constructed "
          "jamming-dominated slot keeps a constant geometry.\n\n";
  } else {
    md << "The paper slot holds the initial deployment constant over the slot (`--paper-slot held`), so Fig. 9b's "
          "curves are flat and the paper's explanation of the power's fluctuation through the geometry cannot be "
          "tested on it; `--paper-slot engine` (the default) takes a slot the engine solved.\n\n";
  }
  for (const auto& r : slots) {
    const MfgSolution& s = r.solution;
    const MfgProblem& p = r.problem;
    double iu = 0.0;
    double ij = 0.0;
    double iuMax = 0.0;
    for (int t = 0; t < s.subslots; ++t) {
      const auto k = static_cast<std::size_t>(t);
      iu += (p.population - 2) * s.meanPower[k] * p.meanGainUav[k];
      ij += s.jamming[k];
      iuMax += (p.population - 2) * p.pMax * p.meanGainUav[k];
    }
    iu /= s.subslots;
    ij /= s.subslots;
    iuMax /= s.subslots;
    std::vector<double> dLink;
    for (double gain : p.linkGain) dLink.push_back(linkDistance(gain, params));
    md << "## Slot `" << r.setup.id << "`: " << r.setup.description << "\n\n"
       << "- N_c = " << p.population << ", M = " << p.jammers << "; over the slot: g = " << rangeText(p.linkGain)
       << ", representative link d = g^(-1/alpha) = " << rangeText(dLink) << " m";
    if (r.setup.hasNearest) md << " (mean nearest neighbour " << fmt(r.setup.meanNearest) << " m)";
    md << ", g-bar^U = " << rangeText(p.meanGainUav) << ", g-bar^J = " << rangeText(p.meanGainJammer)
       << ", kappa = " << rangeText(s.kappa) << "\n";
    if (density != "uniform") md << "- Initial density from " << r.setup.energiesSource << "\n";
    md << "- Equilibrium (`selection: " << r.selection << "`): " << statsLine(s.stats) << "\n"
       << "- Slot means at the equilibrium: I-bar^U = " << fmt(iu) << " W, I-bar^J = " << fmt(ij) << " W (ratio J/U "
       << fmt(iu > 0 ? ij / iu : 0.0) << "); at p_max everywhere I-bar^U would be " << fmt(iuMax) << " W\n"
       << "- Other selection (`" << r.alternativeSelection << "`): " << statsLine(r.alternative.stats) << "\n"
       << "- mfg_nojam on the same slot: " << statsLine(r.nojam.stats) << "\n";
    if (r.setup.timeVarying) {
      md << "- Same slot, geometry frozen at t = 0: " << statsLine(r.frozen.stats) << "\n";
      const auto& e = r.setup.engine;
      const auto& rep = e["report"];
      md << "- The engine's own solve of this slot (`" << e["power_policy"].get<std::string>() << "`, initial density `"
         << e["initial_density"].get<std::string>() << "` of its energies, "
         << (e["warm_start"].get<bool>() ? "warm-started from the previous slot" : "cold start") << "): kappa "
         << fmt(rep["kappa_mean"].get<double>(), 4) << ", " << rep["iterations"].get<int>() << " iterations, residual "
         << fmt(rep["residual_w"].get<double>()) << " W"
         << (rep["converged"].get<bool>() ? ", converged" : ", NOT converged")
         << " (steps run by the engine: " << e["steps_run"].get<int>() << ", max_steps = " << e["max_steps"].get<int>()
         << ")\n";
    }
    if (!s.stats.note.empty()) md << "- Solver note: " << s.stats.note << "\n";
    md << "\n| statement (paper §IV-C) | verdict (" << r.selection << (s.stats.converged ? "" : ", NOT converged")
       << ") | evidence | verdict (" << r.alternativeSelection
       << (r.alternative.stats.converged ? "" : ", NOT converged: read with care") << ") |\n|---|---|---|---|\n";
    const auto main = judge(s, p.pMax, mainTest(r, params));
    const auto alt = judge(r.alternative, r.problem.pMax, alternativeTest(r, params));
    for (std::size_t k = 0; k < main.size(); ++k) {
      md << "| " << main[k].statement << " | " << main[k].verdict << " | " << main[k].evidence << " | "
         << alt[k].verdict << " |\n";
    }
    md << "\nSolver comparison on this slot (tolerance " << fmt(1e-9) << " W, cap " << 500 << " iterations):\n\n"
       << "| method | static-equilibrium step | iterations | residual (W) | converged | residual turns (last 50) "
          "|\n|---|---|---|---|---|---|\n";
    for (const auto& run : r.solverRuns) {
      md << "| " << run["method"].get<std::string>() << " | " << (run["instant_equilibrium"].get<bool>() ? "yes" : "no")
         << " | " << run["iterations"].get<int>() << " | " << fmt(run["residual_w"].get<double>()) << " | "
         << (run["converged"].get<bool>() ? "yes" : "no") << " | " << run["residual_turns_last50"].get<int>() << " |\n";
    }
    md << "\n";
  }
  return md.str();
}

double seriesMean(const std::vector<double>& x) {
  double sum = 0.0;
  for (double v : x) sum += v;
  return x.empty() ? 0.0 : sum / static_cast<double>(x.size());
}

int runFig69(const std::string& scenarioFile, std::optional<std::uint64_t> seedOption, const std::string& out,
             const std::string& density, const std::string& paperSlot, int slotIndex, bool plotted) {
  const config::ScenarioConfig cfg = config::loadScenario(scenarioFile);
  const std::uint64_t seed = seedOption.value_or(cfg.seed);
  const ChannelParams params = ChannelParams::fromConfig(cfg.channel);
  const int subslots = cfg.time.subslots;
  const double dt = cfg.time.stepDuration();
  if (paperSlot == "held" && slotIndex != 0) {
    std::cerr << "error: --slot needs --paper-slot engine (the held slot is the initial deployment)\n";
    return cli::kExitBadInput;
  }

  std::vector<SlotSetup> setups;
  if (paperSlot == "engine") {
    setups.push_back(engineSlot(cfg, seed, slotIndex));
  } else {
    const Scenario scenario(cfg);
    const WorldState state = makeInitialState(scenario, seed, 0);
    SlotSetup held = describe("paper",
                              "the paper scenario's initial deployment (seed " + std::to_string(seed) +
                                  "), held for the slot, one shared channel",
                              state.uavs, state.jammers, params, subslots, dt);
    // The budgets as the engine draws them (stream "energy", run 0).
    Rng rng = Rng::stream(seed, 0, "energy");
    held.energies = drawEnergyBudgets(static_cast<std::size_t>(cfg.world.uavs), cfg.power.energy_max, rng);
    held.energiesSource = "the UAVs' budgets e_i(0) ~ U(0, e0], drawn as the engine draws them (stream \"energy\")";
    setups.push_back(std::move(held));
  }
  const JammedCells cells =
      makeJammedCells(cfg.world.targets, 5, 3.0, cfg.world.target.ring_radius, cfg.world.target.altitude);
  SlotSetup jammed = describe("jammed",
                              "constructed: " + std::to_string(cfg.world.targets) +
                                  " jammers on the target ring, 5 UAVs on a 3 m sphere around each (every receiver 3 m "
                                  "from a jammer)",
                              cells.uavs, cells.jammers, params, subslots, dt);
  {
    Rng rng = Rng::stream(seed, 0, "energy");
    jammed.energies = drawEnergyBudgets(static_cast<std::size_t>(cells.uavs.rows()), cfg.power.energy_max, rng);
    jammed.energiesSource = "budgets U(0, e0] for its " + std::to_string(cells.uavs.rows()) +
                            " UAVs, drawn as the engine draws them (stream \"energy\")";
  }
  setups.push_back(std::move(jammed));

  const std::filesystem::path directory(out);
  std::vector<SlotResult> results;
  nlohmann::json summary = {{"target", "F6-9"},
                            {"seed", seed},
                            {"scenario", cfg.name},
                            {"initial_density", density},
                            {"paper_slot", paperSlot},
                            {"slot", slotIndex},
                            {"slots", nlohmann::json::array()}};
  for (const auto& setup : setups) {
    const std::vector<double> m0 = initialDensity(density, cfg, setup.energies);
    SlotResult r = solveSlot(setup, cfg, m0);
    writeTables(directory / setup.id, r, params);
    const GeometryTest test = mainTest(r, params);
    const GeometryTest alternative = alternativeTest(r, params);
    const auto& g = setup.geometry;
    nlohmann::json entry = {{"id", setup.id},
                            {"description", setup.description},
                            {"time_varying", setup.timeVarying},
                            {"population", g.population},
                            {"jammers", g.jammers},
                            {"link_gain", g.linkGain.front()},
                            {"mean_gain_uav", g.meanGainUav.front()},
                            {"mean_gain_jammer", g.meanGainJammer.front()},
                            {"link_gain_slot_mean", seriesMean(g.linkGain)},
                            {"mean_gain_uav_slot_mean", seriesMean(g.meanGainUav)},
                            {"mean_gain_jammer_slot_mean", seriesMean(g.meanGainJammer)},
                            {"selection", r.selection},
                            {"equilibrium", statsJson(r.solution.stats)},
                            {"alternative_selection", r.alternativeSelection},
                            {"alternative", statsJson(r.alternative.stats)},
                            {"nojam", statsJson(r.nojam.stats)},
                            {"frozen", statsJson(r.frozen.stats)},
                            {"frozen_alternative", statsJson(r.frozenAlternative.stats)},
                            {"fig9b", geometryJson(test)},
                            {"fig9b_alternative", geometryJson(alternative)},
                            {"verdicts", verdictsJson(judge(r.solution, r.problem.pMax, test))},
                            {"alternative_verdicts", verdictsJson(judge(r.alternative, r.problem.pMax, alternative))},
                            {"solver_runs", r.solverRuns}};
    if (setup.hasNearest) entry["mean_nearest_m"] = setup.meanNearest;
    if (setup.timeVarying) entry["engine"] = setup.engine;
    summary["slots"].push_back(entry);
    std::cout << "slot " << setup.id << ": " << statsLine(r.solution.stats) << "\n";
    results.push_back(std::move(r));
  }
  io::writeJson(directory / "summary.json", summary);
  io::writeFileAtomically(directory / "note.md", noteMarkdown(results, seed, density, paperSlot, params));
  io::writeFileAtomically(directory / "config.yaml", config::toYaml(cfg));
  std::cout << "wrote CSV, summary.json, note.md to " << directory.string() << std::endl;
  if (plotted) plot("plot_fig6_9.py", {directory.string()});
  return cli::kExitOk;
}

}  // namespace

void registerFig6_9(CLI::App& repro, cli::Invocation& invocation) {
  auto* command = repro.add_subcommand("fig6-9", "Figs. 6-9: JA-MFG equilibrium (mean field, policy) on two slots");
  auto out = std::make_shared<std::string>("results/fig6-9");
  auto seed = std::make_shared<std::optional<std::uint64_t>>();
  auto scenario = std::make_shared<std::string>(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/paper.yaml");
  auto density = std::make_shared<std::string>("uniform");
  auto paperSlot = std::make_shared<std::string>("engine");
  auto slot = std::make_shared<int>(0);
  auto noPlot = std::make_shared<bool>(false);
  command->add_option("--out", *out, "output directory")->capture_default_str();
  command->add_option("--seed", *seed, "seed (default: the scenario's)");
  command->add_option("--scenario", *scenario, "scenario file")->capture_default_str();
  command
      ->add_option("--paper-slot", *paperSlot,
                   "the paper slot: engine (a slot the engine solved, time-varying geometry) or held (the initial "
                   "deployment held over the slot)")
      ->check(CLI::IsMember({"engine", "held"}))
      ->capture_default_str();
  command->add_option("--slot", *slot, "with --paper-slot engine: the 0-based slot of the run to take")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command
      ->add_option("--density", *density,
                   "initial density: uniform (the paper's U(0, e0]) or budgets (the empirical density of the slot's "
                   "energies: the UAVs' budgets under energy: per_slot)")
      ->check(CLI::IsMember({"uniform", "budgets"}))
      ->capture_default_str();
  command->add_flag("--no-plot", *noPlot, "write data only");
  command->callback([&invocation, out, seed, scenario, density, paperSlot, slot, noPlot] {
    invocation.run = [=] { return runFig69(*scenario, *seed, *out, *density, *paperSlot, *slot, !*noPlot); };
  });
}

}  // namespace swarmtrack::experiments
