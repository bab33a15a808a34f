// F6-9, compute: each slot's MFE from the chosen initial density, with the
// other selection, mfg_nojam, the frozen-geometry counterfactual and every
// solver method on the same slot.
#include "fig6_9_internal.hpp"

#include "swarmtrack/core/config/archive.hpp"
#include "swarmtrack/power/mfg_policy.hpp"

namespace swarmtrack::experiments::fig6_9 {

namespace {

std::vector<double> initialDensity(bool uniform, const config::ScenarioConfig& cfg,
                                   const std::vector<double>& energies) {
  if (uniform) return uniformDensity(cfg.power.energy_max, cfg.power.energy_grid);
  return densityFromEnergies(energies, cfg.power.energy_max, cfg.power.energy_grid);
}

// Oscillation: sign changes of the successive residual differences in the last 50 iterations.
int residualTurns(const std::vector<double>& h) {
  int turns = 0;
  for (std::size_t k = h.size() > 52 ? h.size() - 50 : 2; k < h.size(); ++k) {
    if ((h[k] - h[k - 1]) * (h[k - 1] - h[k - 2]) < 0.0) ++turns;
  }
  return turns;
}

// Every method, with and without the static-equilibrium step.
nlohmann::json compareSolvers(const MfgProblem& problem, const MfgSolverSettings& settings,
                              const std::vector<double>& m0) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& method : config::kFixedPointMethodNames) {
    for (bool instant : {true, false}) {
      MfgSolverSettings s = settings;
      s.method = method.value;
      s.instantEquilibrium = instant;
      const MfgSolution run = MfgSolver(s).solve(problem, m0);
      runs.push_back({{"method", method.name},
                      {"instant_equilibrium", instant},
                      {"iterations", run.stats.iterations},
                      {"residual_w", run.stats.residual},
                      {"mean_power_residual_w", run.stats.meanPowerResidual},
                      {"converged", run.stats.converged},
                      {"residual_turns_last50", residualTurns(run.stats.residualHistory)}});
    }
  }
  return runs;
}

MfgProblem slotProblem(const SlotSetup& setup, const config::ScenarioConfig& cfg) {
  config::PowerConfig power = cfg.power;
  power.policy = "jamfg";
  auto policy = makePowerPolicy(power, cfg.channel);
  auto& mfg = dynamic_cast<MfgPowerPolicy&>(*policy);
  MfgProblem problem = mfg.makeProblem(setup.geometry);
  problem.validate();
  return problem;
}

SlotResult solveSlot(const SlotSetup& setup, const config::ScenarioConfig& cfg, const std::vector<double>& m0) {
  SlotResult result;
  result.setup = setup;
  result.problem = slotProblem(setup, cfg);
  result.frozenProblem = result.problem;
  for (auto* series :
       {&result.frozenProblem.linkGain, &result.frozenProblem.meanGainUav, &result.frozenProblem.meanGainJammer}) {
    series->assign(series->size(), series->front());
  }
  const MfgSolverSettings settings = MfgPowerPolicy::settingsFrom(cfg.power.solver);
  result.selection = config::nameOf(cfg.power.solver.selection, config::kEquilibriumSelectionNames);
  MfgSolver solver(settings);
  result.solution = solver.solve(result.problem, m0);
  result.frozen = solver.solve(result.frozenProblem, m0);

  MfgSolverSettings other = settings;
  const bool lowest = settings.selection == MfgSolverSettings::Selection::kLowest;
  other.selection = lowest ? MfgSolverSettings::Selection::kHighest : MfgSolverSettings::Selection::kLowest;
  result.alternativeSelection = lowest ? "highest" : "lowest";
  MfgSolver otherSolver(other);
  result.alternative = otherSolver.solve(result.problem, m0);
  result.frozenAlternative = otherSolver.solve(result.frozenProblem, m0);

  MfgProblem unaware = result.problem;
  unaware.jammingAware = false;
  result.nojam = solver.solve(unaware, m0);
  result.solverRuns = compareSolvers(result.problem, settings, m0);
  return result;
}

}  // namespace

Result compute(const Options& options) {
  Result result;
  result.cfg = config::loadScenario(options.scenario);
  result.seed = options.seed.value_or(result.cfg.seed);
  result.params = ChannelParams::fromConfig(result.cfg.channel);
  result.density = options.density;
  result.uniformDensity = config::valueOf(options.density, kDensityIsUniform);
  result.paperSlot = options.paperSlot;
  result.engineSlot = config::valueOf(options.paperSlot, kPaperSlotIsEngine);
  result.slot = options.slot;
  if (!result.engineSlot && options.slot != 0) {
    throw config::ConfigError("--slot needs --paper-slot engine (the held slot is the initial deployment)");
  }
  for (const SlotSetup& setup : setUpSlots(result)) {
    SlotResult r = solveSlot(setup, result.cfg, initialDensity(result.uniformDensity, result.cfg, setup.energies));
    r.test = testGeometry(r.problem, r.solution, r.frozen, result.params, setup.timeVarying);
    r.alternativeTest = testGeometry(r.problem, r.alternative, r.frozenAlternative, result.params, setup.timeVarying);
    result.slots.push_back(std::move(r));
  }
  return result;
}

}  // namespace swarmtrack::experiments::fig6_9
