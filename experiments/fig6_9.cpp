// `swarmtrack repro fig6-9`: the JA-MFG equilibrium of one slot (paper §IV-C,
// Figs. 6-9; SPEC §7 row F6-9) on two slots:
//   paper   the paper scenario's initial deployment held for the slot (the
//           engine is not there yet): constant geometry from exactMeanGains;
//   jammed  a constructed jamming-dominated slot (makeJammedCells): 5 jammers
//           on the target ring, 5 UAVs on a 3 m sphere around each.
// Writes per slot the mean field m(t, e), the policy p(t, e), cross-sections,
// the geometry over time and a solver comparison (CSV), then summary.json,
// note.md (the §IV-C statements checked against the data) and the PNGs
// (python/plot_fig6_9.py with /usr/bin/python3).
#include "commands.hpp"
#include "registry.hpp"

#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/channel/mean_field.hpp"
#include "swarmtrack/core/config/scenario.hpp"
#include "swarmtrack/io/output.hpp"
#include "swarmtrack/power/energy.hpp"
#include "swarmtrack/power/mfg_policy.hpp"
#include "swarmtrack/power/reference_slots.hpp"
#include "swarmtrack/power/slot_geometry.hpp"
#include "swarmtrack/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace swarmtrack::experiments {

namespace {

// Energy levels of the cross-sections (Figs. 7 and 9a), J; each is taken at
// the nearest grid node (0.05 J, the paper's level, falls between nodes at Z = 50).
constexpr double kLevels[] = {0.0, 0.05, 0.2, 0.4, 0.6, 0.8, 1.0};

struct SlotSetup {
  std::string id;           // directory name
  std::string description;  // one line
  MeanFieldGains gains;
  double meanNearest = 0.0;    // mean nearest-neighbour distance over links, m
  double medianNearest = 0.0;  // median, m
  int jammers = 0;
};

struct SlotResult {
  SlotSetup setup;
  MfgProblem problem;
  MfgSolution solution;     // default config (the figures)
  MfgSolution alternative;  // the other static-equilibrium selection
  MfgSolution nojam;        // mfg_nojam on the same slot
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
                   const ChannelParams& params) {
  SlotSetup setup;
  setup.id = std::move(id);
  setup.description = std::move(description);
  // One shared channel, as scenarios/paper.yaml (per-sub-swarm channels need the association).
  const std::vector<int> channel(static_cast<std::size_t>(uavs.rows()), 0);
  std::vector<Index> receiver;
  findReceivers(uavs, channel, receiver);
  setup.gains = exactMeanGains(uavs, jammers, receiver, channel, -1, params);
  std::vector<double> nearest;
  for (std::size_t i = 0; i < receiver.size(); ++i) {
    if (receiver[i] == kNoIndex) continue;
    nearest.push_back((uavs.row(static_cast<Eigen::Index>(i)) - uavs.row(receiver[i])).norm());
  }
  double sum = 0.0;
  for (double d : nearest) sum += d;
  setup.meanNearest = nearest.empty() ? 0.0 : sum / static_cast<double>(nearest.size());
  setup.medianNearest = median(nearest);
  setup.jammers = static_cast<int>(jammers.rows());
  return setup;
}

std::vector<double> initialDensity(const std::string& mode, const config::ScenarioConfig& cfg, std::uint64_t seed,
                                   int population) {
  if (mode == "uniform") return uniformDensity(cfg.power.energy_max, cfg.power.energy_grid);
  Rng rng = Rng::stream(seed, 0, "energy-budgets");
  const std::vector<double> budgets =
      drawEnergyBudgets(static_cast<std::size_t>(population), cfg.power.energy_max, rng);
  return densityFromEnergies(budgets, cfg.power.energy_max, cfg.power.energy_grid);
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
  const int subslots = cfg.time.subslots;
  const SlotGeometry geometry = constantSlotGeometry(setup.gains, setup.jammers, subslots, cfg.time.stepDuration());
  auto policy = makePowerPolicy(
      [&] {
        config::PowerConfig power = cfg.power;
        power.policy = "jamfg";
        return power;
      }(),
      cfg.channel);
  auto& mfg = dynamic_cast<MfgPowerPolicy&>(*policy);
  result.problem = mfg.makeProblem(geometry);
  const MfgSolverSettings settings = MfgPowerPolicy::settingsFrom(cfg.power.solver);
  result.selection = cfg.power.solver.selection;
  MfgSolver solver(settings);
  result.solution = solver.solve(result.problem, m0);

  MfgSolverSettings other = settings;
  other.selection = settings.selection == MfgSolverSettings::Selection::lowest ? MfgSolverSettings::Selection::highest
                                                                               : MfgSolverSettings::Selection::lowest;
  result.alternativeSelection = other.selection == MfgSolverSettings::Selection::lowest ? "lowest" : "highest";
  MfgSolver otherSolver(other);
  result.alternative = otherSolver.solve(result.problem, m0);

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

void writeTables(const std::filesystem::path& dir, const SlotResult& r) {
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

  const MfgProblem& p = r.problem;
  io::CsvTable geometry({"t_s", "d_link_m", "d_nearest_mean_m", "d_nearest_median_m", "g_link", "g_bar_uav",
                         "g_bar_jammer", "i_bar_uav_w", "i_bar_jam_w", "p_bar_w", "kappa", "p_bar_alternative_w",
                         "p_bar_nojam_w"});
  for (int t = 0; t < s.subslots; ++t) {
    const auto k = static_cast<std::size_t>(t);
    // Representative link distance: the g of the median link inverted through eq. (1) (no fading).
    const double dLink = std::pow(p.linkGain[k], -1.0 / 4.0);
    geometry.row({t * dt, dLink, r.setup.meanNearest, r.setup.medianNearest, p.linkGain[k], p.meanGainUav[k],
                  p.meanGainJammer[k], (p.population - 2) * s.meanPower[k] * p.meanGainUav[k], s.jamming[k],
                  s.meanPower[k], s.kappa[k], r.alternative.meanPower[k], r.nojam.meanPower[k]});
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

std::vector<Verdict> judge(const MfgSolution& s, double pMax) {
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
  out.push_back({"Fig. 9b: d(X_i, X_i'), g-bar^U and g-bar^J vary over time and explain the power's fluctuation",
                 "not testable here",
                 "the geometry is held constant over the slot (no engine yet), so any time variation of p comes "
                 "from the horizon (u(T) = 0) and the mean field's evolution, not from the geometry"});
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

std::string noteMarkdown(const std::vector<SlotResult>& slots, std::uint64_t seed, const std::string& density) {
  std::ostringstream md;
  md << "# F6-9: JA-MFG equilibrium of one slot (paper §IV-C, Figs. 6-9)\n\n"
     << "Generated by `swarmtrack repro fig6-9` (seed " << seed << ", initial density `" << density
     << "`). Modelling choices: docs/notes-power.md.\n\n"
     << "The geometry is held constant over each slot (the engine that would predict a slot's trajectory does not "
        "exist yet), so Fig. 9b's curves are flat and the paper's explanation of the power's fluctuation through "
        "the geometry cannot be tested here.\n\n";
  for (const auto& r : slots) {
    const MfgSolution& s = r.solution;
    const MfgProblem& p = r.problem;
    double iu = 0.0;
    for (int t = 0; t < s.subslots; ++t)
      iu += (p.population - 2) * s.meanPower[static_cast<std::size_t>(t)] * p.meanGainUav[static_cast<std::size_t>(t)];
    iu /= s.subslots;
    const double ij = s.jamming[0];
    md << "## Slot `" << r.setup.id << "`: " << r.setup.description << "\n\n"
       << "- N_c = " << p.population << ", M = " << p.jammers << ", g = " << fmt(p.linkGain[0]) << " (link "
       << fmt(std::pow(p.linkGain[0], -0.25)) << " m; mean nearest neighbour " << fmt(r.setup.meanNearest) << " m), "
       << "g-bar^U = " << fmt(p.meanGainUav[0]) << ", g-bar^J = " << fmt(p.meanGainJammer[0]) << "\n"
       << "- Equilibrium (`selection: " << r.selection << "`): " << statsLine(s.stats) << "\n"
       << "- Slot means at the equilibrium: I-bar^U = " << fmt(iu) << " W, I-bar^J = " << fmt(ij) << " W (ratio J/U "
       << fmt(iu > 0 ? ij / iu : 0.0) << "); at p_max everywhere I-bar^U would be "
       << fmt((p.population - 2) * p.pMax * p.meanGainUav[0]) << " W\n"
       << "- Other selection (`" << r.alternativeSelection << "`): " << statsLine(r.alternative.stats) << "\n"
       << "- mfg_nojam on the same slot: " << statsLine(r.nojam.stats) << "\n";
    if (!s.stats.note.empty()) md << "- Solver note: " << s.stats.note << "\n";
    md << "\n| statement (paper §IV-C) | verdict (" << r.selection << ") | evidence | verdict ("
       << r.alternativeSelection << ") |\n|---|---|---|---|\n";
    const auto main = judge(s, p.pMax);
    const auto alt = judge(r.alternative, r.problem.pMax);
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

int runFig69(const std::string& scenarioFile, std::optional<std::uint64_t> seedOption, const std::string& out,
             const std::string& density, bool plot) {
  const config::ScenarioConfig cfg = config::loadScenario(scenarioFile);
  const std::uint64_t seed = seedOption.value_or(cfg.seed);
  const Scenario scenario(cfg);
  const WorldState state = makeInitialState(scenario, seed, 0);
  const ChannelParams params = ChannelParams::fromConfig(cfg.channel);

  std::vector<SlotSetup> setups;
  setups.push_back(describe("paper",
                            "the paper scenario's initial deployment (seed " + std::to_string(seed) +
                                "), held for the slot, one shared channel",
                            state.uavs, state.jammers, params));
  const JammedCells cells =
      makeJammedCells(cfg.world.targets, 5, 3.0, cfg.world.target.ring_radius, cfg.world.target.altitude);
  setups.push_back(describe("jammed",
                            "constructed: " + std::to_string(cfg.world.targets) +
                                " jammers on the target ring, 5 UAVs on a 3 m sphere around each (every receiver 3 m "
                                "from a jammer)",
                            cells.uavs, cells.jammers, params));

  const std::filesystem::path directory(out);
  std::vector<SlotResult> results;
  nlohmann::json summary = {{"target", "F6-9"},
                            {"seed", seed},
                            {"scenario", cfg.name},
                            {"initial_density", density},
                            {"slots", nlohmann::json::array()}};
  for (const auto& setup : setups) {
    const std::vector<double> m0 = initialDensity(density, cfg, seed, setup.gains.population);
    SlotResult r = solveSlot(setup, cfg, m0);
    writeTables(directory / setup.id, r);
    summary["slots"].push_back({{"id", setup.id},
                                {"description", setup.description},
                                {"population", setup.gains.population},
                                {"jammers", setup.jammers},
                                {"link_gain", setup.gains.linkGain},
                                {"mean_gain_uav", setup.gains.meanGainUav},
                                {"mean_gain_jammer", setup.gains.meanGainJammer},
                                {"mean_nearest_m", setup.meanNearest},
                                {"selection", r.selection},
                                {"equilibrium", statsJson(r.solution.stats)},
                                {"alternative_selection", r.alternativeSelection},
                                {"alternative", statsJson(r.alternative.stats)},
                                {"nojam", statsJson(r.nojam.stats)},
                                {"verdicts", verdictsJson(judge(r.solution, r.problem.pMax))},
                                {"alternative_verdicts", verdictsJson(judge(r.alternative, r.problem.pMax))},
                                {"solver_runs", r.solverRuns}});
    std::cout << "slot " << setup.id << ": " << statsLine(r.solution.stats) << "\n";
    results.push_back(std::move(r));
  }
  io::writeJson(directory / "summary.json", summary);
  io::writeFileAtomically(directory / "note.md", noteMarkdown(results, seed, density));
  io::writeFileAtomically(directory / "config.yaml", config::toYaml(cfg));
  std::cout << "wrote CSV, summary.json, note.md to " << directory.string() << std::endl;
  if (!plot) return cli::kExitOk;
  const std::string command = std::string(SWARMTRACK_PYTHON) + " " + SWARMTRACK_SOURCE_DIR +
                              "/python/plot_fig6_9.py \"" + directory.string() + "\"";
  if (std::system(command.c_str()) != 0) {
    std::cerr << "error: plotting failed: " << command << "\n";
    return cli::kExitFailure;
  }
  return cli::kExitOk;
}

}  // namespace

void registerFig6_9(CLI::App& repro, cli::Invocation& invocation) {
  auto* command = repro.add_subcommand("fig6-9", "Figs. 6-9: JA-MFG equilibrium (mean field, policy) on two slots");
  auto out = std::make_shared<std::string>("results/fig6-9");
  auto seed = std::make_shared<std::optional<std::uint64_t>>();
  auto scenario = std::make_shared<std::string>(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/paper.yaml");
  auto density = std::make_shared<std::string>("uniform");
  auto noPlot = std::make_shared<bool>(false);
  command->add_option("--out", *out, "output directory")->capture_default_str();
  command->add_option("--seed", *seed, "seed (default: the scenario's)");
  command->add_option("--scenario", *scenario, "scenario file")->capture_default_str();
  command->add_option("--density", *density, "initial density: uniform (the paper's U(0, e0]) or budgets (drawn)")
      ->check(CLI::IsMember({"uniform", "budgets"}))
      ->capture_default_str();
  command->add_flag("--no-plot", *noPlot, "write data only");
  command->callback([&invocation, out, seed, scenario, density, noPlot] {
    invocation.run = [=] { return runFig69(*scenario, *seed, *out, *density, !*noPlot); };
  });
}

}  // namespace swarmtrack::experiments
