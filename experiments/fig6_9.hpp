#pragma once
// `swarmtrack repro fig6-9`: the JA-MFG equilibrium of one slot (paper §IV-C,
// Figs. 6-9; SPEC §7 row F6-9) on two slots:
//   paper   a slot of the paper scenario that the engine actually solved
//           (`--paper-slot engine`, default): the Engine runs the scenario up
//           to slot `--slot K` and RunOptions::onSlotPlanned hands over that
//           slot's predicted, time-varying geometry (SPEC §6 step a) and the
//           UAVs' energies at its start. `--paper-slot held` is the initial
//           deployment held constant over the slot (exactMeanGains at t = 0).
//   jammed  a constructed jamming-dominated slot (makeJammedCells): 5 jammers
//           on the target ring, 5 UAVs on a 3 m sphere around each.
// The experiment solves each slot's MFE itself (the solver settings of the
// scenario's power.solver, cold start) from the initial density `--density`:
// `uniform` is the paper's U(0, e0]; `budgets` is the empirical density of the
// energies the engine hands to the slot (under `energy: per_slot` these are
// the UAVs' budgets e_i(0) ~ U(0, e0] drawn by the engine's energy stream;
// with `held` the same budgets are drawn the same way).
// Writes per slot the mean field m(t, e), the policy p(t, e), cross-sections,
// the geometry over time and a solver comparison (CSV), then summary.json,
// note.md (the §IV-C statements checked against the data) and the PNGs
// (python/swarmtrack/plots/plot_fig6_9.py).
//
// The job of each file: fig6_9_slots.cpp sets the slots up, fig6_9_solve.cpp
// solves them (compute), fig6_9_measures.cpp measures the series and Fig. 9b,
// fig6_9_judge.cpp judges the §IV-C statements, fig6_9_write.cpp writes the
// tables and summary.json, fig6_9_note.cpp writes note.md, fig6_9.cpp is the
// target.

#include "fig6_9_measures.hpp"
#include "report.hpp"
#include "target.hpp"

#include "swarmtrack/engine/scenario_config.hpp"
#include "swarmtrack/power/mfg_solver.hpp"
#include "swarmtrack/power/slot_geometry.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace swarmtrack::experiments::fig6_9 {

/// The names of --density and --paper-slot (the CLI checks a flag against them).
inline constexpr std::array<config::Named<bool>, 2> kDensityIsUniform{{{"uniform", true}, {"budgets", false}}};
inline constexpr std::array<config::Named<bool>, 2> kPaperSlotIsEngine{{{"engine", true}, {"held", false}}};

struct Options {
  std::string out = "results/fig6-9";
  std::optional<std::uint64_t> seed;  ///< default: the scenario's
  std::string scenario = SWARMTRACK_SOURCE_DIR "/scenarios/paper.yaml";
  std::string density = "uniform";   ///< initial density: uniform or budgets (kDensityIsUniform)
  std::string paperSlot = "engine";  ///< the paper slot: engine or held
  int slot = 0;                      ///< with paperSlot engine: the 0-based slot of the run
  bool noPlot = false;
};

/// One slot to solve: its geometry and the energies `--density budgets` uses.
struct SlotSetup {
  std::string id;                ///< directory name
  std::string description;       ///< one line
  SlotGeometry geometry;         ///< per sub-slot (constant for held and constructed slots)
  bool timeVarying = false;      ///< geometry predicted by the engine (else held constant)
  bool hasNearest = false;       ///< nearest-neighbour statistics from positions (held slots only)
  double meanNearest = 0.0;      ///< mean nearest-neighbour distance over links, m
  double medianNearest = 0.0;    ///< median, m
  std::vector<double> energies;  ///< the energies `--density budgets` uses
  std::string energiesSource;    ///< where they come from (one line)
  nlohmann::json engine;         ///< the engine's run and its own solve of the slot (engine slots)
};

struct SlotResult {
  SlotSetup setup;
  MfgProblem problem;
  MfgProblem frozenProblem;  ///< geometry held at its sub-slot-0 values (the counterfactual of Fig. 9b)
  MfgSolution solution;      ///< default config (the figures)
  MfgSolution alternative;   ///< the other static-equilibrium selection
  MfgSolution nojam;         ///< mfg_nojam on the same slot
  MfgSolution frozen;        ///< default config, frozen geometry
  MfgSolution frozenAlternative;
  std::string selection;
  std::string alternativeSelection;
  nlohmann::json solverRuns = nlohmann::json::array();  ///< every solver method on this slot
  GeometryTest test;                                    ///< Fig. 9b on `solution`
  GeometryTest alternativeTest;                         ///< Fig. 9b on `alternative`
};

struct Result {
  config::ScenarioConfig cfg;
  std::uint64_t seed = 0;
  ChannelParams params;
  std::string density;  ///< as given
  bool uniformDensity = true;
  std::string paperSlot;   ///< as given
  bool engineSlot = true;  ///< the paper slot is one the engine solved
  int slot = 0;
  std::vector<SlotResult> slots;  ///< paper, jammed
};

/// The §IV-C statements on one slot: for the configured selection and the other one.
struct SlotVerdicts {
  Checks selected;
  Checks alternative;
};

/// Sets up and solves both slots. Throws config::ConfigError on --slot
/// without --paper-slot engine and when the run never plans --slot.
Result compute(const Options& options);
/// One entry per slot of `result`.
std::vector<SlotVerdicts> judge(const Result& result);
/// Per slot its CSV tables, then summary.json, note.md and config.yaml.
void write(const Result& result, const std::vector<SlotVerdicts>& verdicts, const std::filesystem::path& out);

/// "kappa ..., N iterations, residual ... W, mass error ..., converged", for note.md and stdout.
std::string statsLine(const MfgStats& s);

Target target();

}  // namespace swarmtrack::experiments::fig6_9
