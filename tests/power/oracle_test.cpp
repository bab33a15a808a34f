// The C++ solver against an independent numpy implementation of the same
// discretisation (tests/power/mfg_oracle.py), run with /usr/bin/python3.
#include "swarmtrack/power/mfg_solver.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace swarmtrack {
namespace {

MfgProblem makeProblem(double kappa, double meanGainJammer) {
  MfgProblem problem;
  const double g = 3.7e-3;
  problem.population = 100;
  problem.jammers = 5;
  problem.linkGain.assign(100, g);
  problem.meanGainUav.assign(100, kappa * g / (problem.sinrThreshold * 98.0));
  problem.meanGainJammer.assign(100, meanGainJammer);
  // Geometry that changes within the slot, so time-dependence is exercised.
  for (std::size_t k = 0; k < 100; ++k) {
    const double phase = 1.0 + 0.3 * std::sin(0.07 * static_cast<double>(k));
    problem.linkGain[k] *= phase;
    problem.meanGainJammer[k] *= 2.0 - phase;
  }
  return problem;
}

nlohmann::json caseJson(const std::string& name, const MfgProblem& p, const std::vector<double>& m0,
                        const MfgSolution& s, bool solve) {
  nlohmann::json problem = {{"link_gain", p.linkGain},
                            {"mean_gain_uav", p.meanGainUav},
                            {"mean_gain_jammer", p.meanGainJammer},
                            {"population", p.population},
                            {"jammers", p.jammers},
                            {"step_duration", p.stepDuration},
                            {"noise_power", p.noisePower},
                            {"sinr_threshold", p.sinrThreshold},
                            {"p_max", p.pMax},
                            {"jammer_power", p.jammerPower},
                            {"jamming_aware", p.jammingAware},
                            {"energy_max", p.energyMax},
                            {"energy_intervals", p.energyIntervals},
                            {"energy_noise", p.energyNoise},
                            {"omega1", p.omega1},
                            {"omega2", p.omega2}};
  return {{"name", name},
          {"problem", problem},
          {"m0", m0},
          {"policy", s.policy},
          {"density", s.density},
          {"value", s.value},
          {"value_gradient", s.valueGradient},
          {"mean_power_assumed", s.meanPowerAssumed},
          {"mean_power", s.meanPower},
          {"solve", solve}};
}

TEST(Oracle, NumpyImplementationAgreesWithTheSolver) {
  MfgSolverSettings settings;
  settings.tolerance = 1e-13;
  settings.maxIterations = 2000;
  MfgSolver solver(settings);

  struct Case {
    std::string name;
    MfgProblem problem;
    std::vector<double> m0;
    bool solve;
  };
  std::vector<Case> cases;
  {
    Case c{"feasible", makeProblem(0.5, 1e-4), {}, true};
    c.m0 = uniformDensity(c.problem.energyMax, c.problem.energyIntervals);
    cases.push_back(c);
  }
  {
    Case c{"infeasible_kappa2", makeProblem(2.0, 1e-4), {}, false};
    c.m0 = densityFromEnergies(std::vector<double>{0.05, 0.2, 0.21, 0.5, 0.77, 0.9, 0.93, 1.0}, 1.0, 50);
    cases.push_back(c);
  }
  {
    Case c{"fine_grid_substeps", makeProblem(0.5, 1e-4), {}, true};
    c.problem.energyIntervals = 120;  // Courant 1.2 + 0.58: two sub-steps per sub-slot
    c.problem.energyNoise = 0.02;
    c.problem.omega2 = 3.0;
    c.m0 = uniformDensity(c.problem.energyMax, c.problem.energyIntervals);
    cases.push_back(c);
  }
  {
    Case c{"nojam_kappa2", makeProblem(2.0, 1e-4), {}, false};
    c.problem.jammingAware = false;
    c.m0 = uniformDensity(c.problem.energyMax, c.problem.energyIntervals);
    cases.push_back(c);
  }
  nlohmann::json input = {{"cases", nlohmann::json::array()}};
  for (const Case& c : cases) {
    const MfgSolution s = solver.solve(c.problem, c.m0);
    ASSERT_TRUE(s.stats.converged) << c.name << ": " << s.stats.note;
    input["cases"].push_back(caseJson(c.name, c.problem, c.m0, s, c.solve));
  }

  const auto directory = std::filesystem::temp_directory_path() / ("swarmtrack-oracle-" + std::to_string(::getpid()));
  std::filesystem::create_directories(directory);
  const auto in = directory / "in.json";
  const auto out = directory / "out.json";
  std::ofstream(in) << input.dump();
  const std::string command = std::string(SWARMTRACK_PYTHON) + " " + SWARMTRACK_TEST_DIR + "/power/mfg_oracle.py " +
                              in.string() + " " + out.string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  nlohmann::json result;
  std::ifstream(out) >> result;
  std::filesystem::remove_all(directory);
  std::cout << "oracle differences: " << result.dump() << "\n";

  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const auto& r = result["cases"][c.name];
    EXPECT_EQ(r["substeps"].get<int>(),
              fpkSubsteps(c.problem.stepDuration, c.problem.energyStep(), c.problem.pMax, c.problem.energyNoise));
    EXPECT_LE(r["density"].get<double>(), 1e-10);
    EXPECT_LE(r["mass"].get<double>(), 1e-12);
    EXPECT_GE(r["min_density"].get<double>(), 0.0);
    EXPECT_LE(r["mean_power"].get<double>(), 1e-12);
    EXPECT_LE(r["value_relative"].get<double>(), 1e-10);
    EXPECT_LE(r["value_gradient_relative"].get<double>(), 1e-10);
    EXPECT_LE(r["policy_vs_best_response"].get<double>(), 1e-10);
    if (c.solve) {
      EXPECT_LE(r["own_fixed_point_policy"].get<double>(), 1e-10);
      EXPECT_LT(r["own_fixed_point_iterations"].get<int>(), 20000);
    }
  }
}

}  // namespace
}  // namespace swarmtrack
