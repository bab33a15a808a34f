// F6-9, write: per slot the mean field, the policy, their cross-sections, the
// geometry over the slot and the solver comparison (CSV); summary.json,
// note.md and the resolved config.
#include "fig6_9_internal.hpp"

#include "swarmtrack/io/output.hpp"

#include <sstream>

namespace swarmtrack::experiments::fig6_9 {

namespace {

void writeField(const std::filesystem::path& dir, const MfgSolution& s) {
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
}

// The density (as the probability of the node) and the policy at the kLevels.
void writeSections(const std::filesystem::path& dir, const MfgSolution& s) {
  const double dt = s.stepDuration;
  const double de = s.energyStep;
  std::vector<std::string> header = {"t_s"};
  for (double level : kLevels) {
    std::ostringstream name;
    name << "e_" << nodeOf(level, de, s.nodes) * de;
    header.push_back(name.str());
  }
  io::CsvTable densitySections(header);
  for (int t = 0; t <= s.subslots; ++t) {
    std::vector<double> row = {t * dt};
    for (double level : kLevels) row.push_back(s.m(t, nodeOf(level, de, s.nodes)) * de);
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
}

// Geometry over the slot (Fig. 9b) and the mean powers. The nearest-neighbour
// mean and median come from positions and exist only for held slots (the
// engine hands over the representative gains, not the positions).
void writeGeometry(const std::filesystem::path& dir, const SlotResult& r, const ChannelParams& params) {
  const MfgSolution& s = r.solution;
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
    std::vector<double> row = {t * s.stepDuration, linkDistance(p.linkGain[k], params)};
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
}

void writeSolvers(const std::filesystem::path& dir, const SlotResult& r) {
  io::CsvTable solver({"method", "instant_equilibrium", "iterations", "residual_w", "converged"});
  for (const auto& run : r.solverRuns) {
    solver.rowText({run["method"].get<std::string>(), run["instant_equilibrium"].get<bool>() ? "true" : "false",
                    std::to_string(run["iterations"].get<int>()), io::formatCell(run["residual_w"].get<double>()),
                    run["converged"].get<bool>() ? "true" : "false"});
  }
  solver.write(dir / "solver.csv");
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

nlohmann::json checksJson(const Checks& checks) {
  nlohmann::json out = nlohmann::json::array();
  for (const Check& c : checks)
    out.push_back({{"statement", c.name}, {"verdict", c.verdict}, {"evidence", c.evidence}});
  return out;
}

nlohmann::json slotJson(const SlotResult& r, const SlotVerdicts& verdicts) {
  const SlotSetup& setup = r.setup;
  const SlotGeometry& g = setup.geometry;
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
                          {"fig9b", geometryJson(r.test)},
                          {"fig9b_alternative", geometryJson(r.alternativeTest)},
                          {"verdicts", checksJson(verdicts.selected)},
                          {"alternative_verdicts", checksJson(verdicts.alternative)},
                          {"solver_runs", r.solverRuns}};
  if (setup.hasNearest) entry["mean_nearest_m"] = setup.meanNearest;
  if (setup.timeVarying) entry["engine"] = setup.engine;
  return entry;
}

}  // namespace

void write(const Result& result, const std::vector<SlotVerdicts>& verdicts, const std::filesystem::path& out) {
  nlohmann::json summary = {{"target", "F6-9"},
                            {"seed", result.seed},
                            {"scenario", result.cfg.name},
                            {"initial_density", result.density},
                            {"paper_slot", result.paperSlot},
                            {"slot", result.slot},
                            {"slots", nlohmann::json::array()}};
  for (std::size_t k = 0; k < result.slots.size(); ++k) {
    const SlotResult& r = result.slots[k];
    const std::filesystem::path dir = out / r.setup.id;
    writeField(dir, r.solution);
    writeSections(dir, r.solution);
    writeGeometry(dir, r, result.params);
    writeSolvers(dir, r);
    summary["slots"].push_back(slotJson(r, verdicts.at(k)));
  }
  io::writeJson(out / "summary.json", summary);
  io::writeFileAtomically(out / "note.md", noteMarkdown(result, verdicts));
  io::writeFileAtomically(out / "config.yaml", config::toYaml(result.cfg));
}

}  // namespace swarmtrack::experiments::fig6_9
