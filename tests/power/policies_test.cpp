// The power policy variants, their registry and the execution rule (SPEC §5).
#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/channel/mean_field.hpp"
#include "swarmtrack/core/check.hpp"
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/engine/scenario_config.hpp"
#include "swarmtrack/power/mfg_policy.hpp"
#include "swarmtrack/power/power_policy.hpp"
#include "swarmtrack/power/reference_slots.hpp"
#include "swarmtrack/power/slot_geometry.hpp"
#include "swarmtrack/world/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace swarmtrack {
namespace {

config::ScenarioConfig paperConfig() {
  return config::loadScenario(std::string(SWARMTRACK_SOURCE_DIR) + "/scenarios/paper.yaml");
}

// Exact mean gains of a set of positions on one shared channel.
MeanFieldGains sharedGains(const Points& uavs, const Points& jammers, const ChannelParams& params) {
  const std::vector<int> channel(static_cast<std::size_t>(uavs.rows()), 0);
  std::vector<Index> receiver;
  findReceivers(uavs, channel, receiver);
  return exactMeanGains(uavs, jammers, receiver, channel, -1, params);
}

// A feasible geometry (κ = 0.5) with some jamming: the energy term is active.
SlotGeometry feasibleGeometry() {
  return constantSlotGeometry(3.7e-3, 0.5 * 3.7e-3 / (1.9952623149688795 * 98.0), 1e-4, 100, 5, 100, 0.1);
}

std::unique_ptr<PowerPolicy> make(const std::string& name, config::PowerConfig power = {},
                                  const config::ChannelConfig& channel = {}) {
  power.policy = name;
  return makePowerPolicy(power, channel);
}

TEST(Registry, ListsEveryVariantOnceAndBuildsIt) {
  std::set<std::string> names;
  const PowerPolicyRegistry& registry = powerPolicyRegistry();
  ASSERT_EQ(registry.names().size(), registry.entries().size());
  for (std::size_t k = 0; k < registry.entries().size(); ++k) {
    const auto& entry = registry.entries()[k];
    EXPECT_EQ(registry.names()[k], entry.name);
    EXPECT_EQ(registry.find(entry.name), &entry);
    EXPECT_TRUE(names.insert(std::string(entry.name)).second) << entry.name;
    EXPECT_FALSE(entry.description.empty());
    const auto policy = make(std::string(entry.name));
    EXPECT_EQ(policy->name(), entry.name);
    EXPECT_EQ(policy->description(), entry.description);
  }
  EXPECT_EQ(names, (std::set<std::string>{"jamfg", "mfg_nojam", "fractional", "uniform"}));
  // The config reader only lets registered names through, so an unknown one here is a bug.
  EXPECT_EQ(registry.find("nope"), nullptr);
  EXPECT_THROW(make("nope"), InternalError);
}

// Every variant: powers within [0, min(p_max, e/Δt)], silent without energy or receiver.
TEST(Conformance, EveryVariantRespectsItsLimits) {
  const SlotGeometry geometry = feasibleGeometry();
  const std::vector<double> energies = {0.1, 0.5, 0.9, 0.002, 1.0};
  Rng rng(11);
  for (const auto& entry : powerPolicyRegistry().entries()) {
    auto policy = make(std::string(entry.name));
    const SlotReport report = policy->planSlot(geometry, energies);
    EXPECT_TRUE(report.converged) << entry.name << ": " << report.note;
    for (int trial = 0; trial < 2000; ++trial) {
      const int y = static_cast<int>(rng.uniformIndex(100));
      const double e = rng.uniform01() * rng.uniform01();  // many small energies
      const double g = std::pow(10.0, rng.uniform(-7.0, 0.0));
      const double interference = std::pow(10.0, rng.uniform(-10.0, -1.0));
      for (double jammingShare : {0.0, 0.5, 1.0}) {
        const double p =
            policy->transmitPower(y, e, g, (1.0 - jammingShare) * interference, jammingShare * interference);
        ASSERT_GE(p, 0.0) << entry.name;
        ASSERT_LE(p, std::min(0.1, e / 0.1) + 1e-15) << entry.name << " e " << e << " jamming share " << jammingShare;
      }
    }
    EXPECT_EQ(policy->transmitPower(0, 0.0, 1e-3, 1e-6, 1e-6), 0.0) << entry.name;
    EXPECT_EQ(policy->transmitPower(0, 0.5, 0.0, 1e-6, 1e-6), 0.0) << entry.name;  // no receiver
  }
}

TEST(Fractional, MatchesItsFormula) {
  auto policy = make("fractional");
  policy->planSlot(feasibleGeometry(), {});
  const double reference = std::pow(10.0, -4.0);  // Ω · 10^-α at 10 m
  for (double d : {1.0, 2.0, 5.0, 10.0, 20.0, 80.0}) {
    const double g = std::pow(d, -4.0);
    const double expected = std::min(0.1, 0.1 * std::pow(g / reference, -0.5));
    EXPECT_NEAR(policy->transmitPower(3, 1.0, g, 1e-6, 1e-6), expected, 1e-15) << "d " << d;
  }
  EXPECT_DOUBLE_EQ(policy->transmitPower(3, 1.0, std::pow(5.0, -4.0), 0.0, 0.0), 0.1 * 0.25);  // (1/16)^0.5 = 1/4
  // Energy cap e/Δt.
  EXPECT_DOUBLE_EQ(policy->transmitPower(3, 0.001, 1e-6, 0.0, 0.0), 0.01);
  // A different exponent and reference distance.
  config::PowerConfig power;
  power.fractional.exponent = 1.0;
  power.fractional.reference_distance = 4.0;
  auto other = make("fractional", power);
  other->planSlot(feasibleGeometry(), {});
  EXPECT_NEAR(other->transmitPower(0, 1.0, std::pow(2.0, -4.0), 0.0, 0.0), 0.1 / 16.0,
              1e-15);  // (g/g_ref)^-1 = (2/4)^4
}

TEST(Uniform, IsEnergyBudgetOverSlotCappedAtPMax) {
  auto policy = make("uniform");
  EXPECT_THROW((void)policy->transmitPower(0, 1.0, 1e-3, 0.0, 0.0), std::logic_error);
  policy->planSlot(feasibleGeometry(), {});
  EXPECT_DOUBLE_EQ(policy->transmitPower(0, 1.0, 1e-3, 0.0, 0.0), 0.1);  // min(0.1, 1 J / 10 s) = p_max
  config::PowerConfig power;
  power.energy_max = 0.5;
  auto half = make("uniform", power);
  half->planSlot(feasibleGeometry(), {});
  EXPECT_DOUBLE_EQ(half->transmitPower(0, 0.5, 1e-3, 0.0, 0.0), 0.05);
  const SlotGeometry longSlot = constantSlotGeometry(3.7e-3, 1e-5, 1e-4, 100, 5, 200, 0.1);  // T = 20 s
  policy->planSlot(longSlot, {});
  EXPECT_DOUBLE_EQ(policy->transmitPower(0, 1.0, 1e-3, 0.0, 0.0), 0.05);
  EXPECT_DOUBLE_EQ(policy->transmitPower(0, 0.002, 1e-3, 0.0, 0.0), 0.02);  // e/Δt cap
}

TEST(MfgPolicy, ExecutionRuleReproducesTheEquilibriumPolicyOnTheGrid) {
  for (const char* name : {"jamfg", "mfg_nojam"}) {
    auto owner = make(name);
    auto& policy = dynamic_cast<MfgPowerPolicy&>(*owner);
    const SlotReport report = policy.planSlot(feasibleGeometry(), {});
    ASSERT_TRUE(report.converged) << report.note;
    const MfgSolution& s = policy.solution();
    const MfgProblem& problem = policy.problem();
    for (int y : {0, 37, 99}) {
      const auto k = static_cast<std::size_t>(y);
      // Ī^U the equilibrium density generates; a UAV with the representative gain measuring it.
      const double iu = (problem.population - 2) * s.meanPower[k] * problem.meanGainUav[k];
      for (int z = 1; z < s.nodes; ++z) {
        const double e = z * s.energyStep;
        EXPECT_NEAR(policy.transmitPower(y, e, problem.linkGain[k], iu, s.jamming[k]), s.p(y, z), 1e-12)
            << name << " y " << y << " z " << z;
        // jamfg reacts to the total alone, however it splits.
        if (policy.jammingAware()) {
          EXPECT_NEAR(policy.transmitPower(y, e, problem.linkGain[k], iu + s.jamming[k], 0.0), s.p(y, z), 1e-12);
        }
      }
    }
    // A stronger own link needs less power; between nodes the rule interpolates u_e.
    const double iu = (problem.population - 2) * s.meanPower[10] * problem.meanGainUav[10];
    const double base = policy.transmitPower(10, 1.0, problem.linkGain[10], iu, s.jamming[10]);
    ASSERT_GT(base, 0.0) << name;
    EXPECT_LT(policy.transmitPower(10, 1.0, 2.0 * problem.linkGain[10], iu, s.jamming[10]), base) << name;
    const double mid = policy.valueGradient(10, 0.51);
    EXPECT_NEAR(mid, 0.5 * (policy.valueGradient(10, 0.5) + policy.valueGradient(10, 0.52)),
                1e-12 * std::abs(mid) + 1e-30);
  }
}

TEST(MfgPolicy, NojamIgnoresJammingInExecution) {
  auto owner = make("mfg_nojam");
  auto& policy = dynamic_cast<MfgPowerPolicy&>(*owner);
  policy.planSlot(feasibleGeometry(), {});
  const double jam = policy.solution().jamming[5];
  ASSERT_GT(jam, 0.0);
  const double g = 3.7e-3;
  // Measured jamming does not move mfg_nojam's power; it moves jamfg's.
  EXPECT_EQ(policy.transmitPower(5, 0.5, g, 1e-7, 0.0), policy.transmitPower(5, 0.5, g, 1e-7, 1e-3));
  auto aware = make("jamfg");
  aware->planSlot(feasibleGeometry(), {});
  EXPECT_GT(aware->transmitPower(5, 0.5, g, 1e-7, jam), policy.transmitPower(5, 0.5, g, 1e-7, jam));
  EXPECT_GT(aware->transmitPower(5, 0.5, g, 1e-7, 1e-3), aware->transmitPower(5, 0.5, g, 1e-7, 0.0));
}

TEST(MfgPolicy, WarmStartsFromThePreviousSlot) {
  auto owner = make("jamfg");
  auto& policy = dynamic_cast<MfgPowerPolicy&>(*owner);
  const SlotGeometry a = feasibleGeometry();
  SlotGeometry b = a;
  for (double& v : b.meanGainUav) v *= 1.05;
  policy.planSlot(a, {});
  EXPECT_FALSE(policy.solution().stats.warmStarted);
  const SlotReport warm = policy.planSlot(b, {});
  EXPECT_TRUE(policy.solution().stats.warmStarted);
  config::PowerConfig cold;
  cold.solver.warm_start = false;
  auto coldOwner = make("jamfg", cold);
  const SlotReport coldReport = coldOwner->planSlot(b, {});
  EXPECT_TRUE(warm.converged && coldReport.converged);
  EXPECT_LE(warm.iterations, coldReport.iterations);
}

TEST(MfgPolicy, ReportsKappaAndConvergenceOnThePaperDeployment) {
  const config::ScenarioConfig cfg = paperConfig();
  const Scenario scenario(cfg);
  const WorldState state = makeInitialState(scenario, cfg.seed, 0);
  const ChannelParams params = ChannelParams::fromConfig(cfg.channel);
  const MeanFieldGains gains = sharedGains(state.uavs, state.jammers, params);
  auto policy = makePowerPolicy(cfg.power, cfg.channel);
  const SlotReport report = policy->planSlot(constantSlotGeometry(gains, 5, 100, 0.1), std::vector<double>(100, 0.5));
  EXPECT_NEAR(report.kappa, gains.kappa, 1e-9 * gains.kappa);
  EXPECT_GT(report.kappa, 1.0);  // SPEC §8: the shared channel at deployment is infeasible
  EXPECT_TRUE(report.converged) << report.note;
  EXPECT_LE(report.residual, 1e-9);
  EXPECT_LE(report.massError, 1e-12);
  EXPECT_NE(report.note.find("no interior equilibrium"), std::string::npos);
}

TEST(FixedPoint, ConvergesOnManyPaperDeployments) {
  // The default solver on 30 slots: 10 deployments, ḡ^U scaled to spread κ
  // from about 1 to 100, the even seeds with geometry varying within the slot.
  const config::ScenarioConfig cfg = paperConfig();
  const Scenario scenario(cfg);
  const ChannelParams params = ChannelParams::fromConfig(cfg.channel);
  int converged = 0;
  int total = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const WorldState state = makeInitialState(scenario, seed, 0);
    const MeanFieldGains gains = sharedGains(state.uavs, state.jammers, params);
    for (double scale : {0.1, 1.0, 3.0}) {
      SlotGeometry geometry =
          constantSlotGeometry(gains.linkGain, scale * gains.meanGainUav, 1e-4, gains.population, 5, 100, 0.1);
      if (seed % 2 == 0) {
        for (std::size_t y = 0; y < 100; ++y) {
          geometry.linkGain[y] *= 1.0 + 0.3 * std::sin(0.05 * static_cast<double>(y * seed));
          geometry.meanGainUav[y] *= 1.0 + 0.2 * std::cos(0.03 * static_cast<double>(y));
        }
      }
      auto policy = makePowerPolicy(cfg.power, cfg.channel);
      const SlotReport report = policy->planSlot(geometry, {});
      ++total;
      if (report.converged) ++converged;
      EXPECT_TRUE(report.converged) << "seed " << seed << " scale " << scale << ": " << report.note;
      EXPECT_LE(report.massError, 1e-12);
    }
  }
  EXPECT_EQ(converged, total);
}

TEST(MfgPolicy, Proposition1EstimatorDrivesJamfgLikeExactGains) {
  // Without fading the two-probe estimator recovers ḡ^U, ḡ^J, so the policy is the exact-gain one.
  config::ScenarioConfig cfg = paperConfig();
  cfg.channel.fading = config::Fading::kNone;
  cfg.world.jammer.offset_left = 3.0;  // bring jamming into play
  const Scenario scenario(cfg);
  WorldState state = makeInitialState(scenario, cfg.seed, 0);
  // Put the jammers near the swarm so that Ī^J matters in the game.
  for (int k = 0; k < state.jammers.rows(); ++k)
    state.jammers.row(k) = state.uavs.row(k * 20) + Eigen::RowVector3d(0, 0, 6);
  const ChannelParams params = ChannelParams::fromConfig(cfg.channel);
  const std::vector<int> channel(100, 0);
  std::vector<Index> receiver;
  findReceivers(state.uavs, channel, receiver);
  const MeanFieldGains exact = exactMeanGains(state.uavs, state.jammers, receiver, channel, -1, params);
  Rng probes(5);
  const MeanGainEstimate estimate = estimateMeanGains(state.uavs, state.jammers, receiver, channel, -1, params,
                                                      cfg.channel.probe_power_1, cfg.channel.probe_power_2, 8, probes);
  EXPECT_LT(estimate.relativeErrorUav, 1e-9);
  EXPECT_LT(estimate.relativeErrorJammer, 1e-9);
  auto fromExact = makePowerPolicy(cfg.power, cfg.channel);
  auto fromEstimate = makePowerPolicy(cfg.power, cfg.channel);
  const SlotGeometry exactGeometry = constantSlotGeometry(exact, 5, 100, 0.1);
  const SlotGeometry estimatedGeometry = constantSlotGeometry(exact.linkGain, estimate.meanGainUav,
                                                              estimate.meanGainJammer, exact.population, 5, 100, 0.1);
  const std::vector<double> energies(100, 0.6);
  ASSERT_TRUE(fromExact->planSlot(exactGeometry, energies).converged);
  ASSERT_TRUE(fromEstimate->planSlot(estimatedGeometry, energies).converged);
  const auto& a = dynamic_cast<const MfgPowerPolicy&>(*fromExact).solution();
  const auto& b = dynamic_cast<const MfgPowerPolicy&>(*fromEstimate).solution();
  double worst = 0.0;
  for (std::size_t i = 0; i < a.policy.size(); ++i) worst = std::max(worst, std::abs(a.policy[i] - b.policy[i]));
  EXPECT_LT(worst, 1e-6);         // W, against p_max = 0.1 W
  EXPECT_GT(a.jamming[0], 1e-9);  // and jamming does enter this slot
}

TEST(JammedSlot, MassGathersAtZeroAndTheFullLevelEmpties) {
  const config::ScenarioConfig cfg = paperConfig();
  const ChannelParams params = ChannelParams::fromConfig(cfg.channel);
  const JammedCells cells = makeJammedCells();
  const MeanFieldGains gains = sharedGains(cells.uavs, cells.jammers, params);
  // The construction: every receiver 3 m from a jammer; jamming beats inter-UAV interference even at p_max.
  const double jamming = 5 * params.jammerPower * gains.meanGainJammer;
  EXPECT_GT(jamming, 3.0 * (gains.population - 2) * params.pMax * gains.meanGainUav);
  EXPECT_GT(params.sinrThreshold * jamming / gains.linkGain, 10.0 * params.pMax);  // out of reach by jamming alone
  config::PowerConfig power = cfg.power;
  power.solver.initial_density = config::InitialDensity::kUniform;
  auto owner = makePowerPolicy(power, cfg.channel);
  const SlotReport report = owner->planSlot(constantSlotGeometry(gains, 5, 100, 0.1), {});
  ASSERT_TRUE(report.converged) << report.note;
  const MfgSolution& s = dynamic_cast<const MfgPowerPolicy&>(*owner).solution();
  const double de = s.energyStep;
  // Full-energy level: below 1 % within the first second, gone (< 1e-6) after three.
  EXPECT_LT(s.m(10, s.nodes - 1), 1e-2 * s.m(0, s.nodes - 1));
  EXPECT_LT(s.m(30, s.nodes - 1), 1e-6 * s.m(0, s.nodes - 1));
  // Mass at e = 0 grows and ends with most of the population.
  for (int t = 1; t <= s.subslots; ++t) EXPECT_GE(s.m(t, 0), s.m(t - 1, 0) - 1e-12);
  EXPECT_GT(s.m(s.subslots, 0) * de, 0.8);
}

}  // namespace
}  // namespace swarmtrack
