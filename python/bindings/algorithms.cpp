// The algorithms on their own (swarmtrack.association, .channel, .power):
// numpy in, numpy out, each configured by a scenario's config.
#include "bindings.hpp"

#include "swarmtrack/association/clusterer.hpp"
#include "swarmtrack/association/matching.hpp"
#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/core/streams.hpp"
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/planning/planner.hpp"
#include "swarmtrack/planning/safety.hpp"
#include "swarmtrack/power/power_policy.hpp"

#include <pybind11/stl.h>

namespace swarmtrack::python {

namespace {

using Dense = py::array_t<double, py::array::f_style | py::array::forcecast>;

Points pointsOf(const Dense& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 3) {
    throw py::value_error(
        std::string(name) + ": expected shape (n, 3), got " +
        py::str(py::cast(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()))).cast<std::string>());
  }
  return Eigen::Map<const Points>(a.data(), a.shape(0), 3);
}

template <class T>
py::array_t<T> arrayOf(const std::vector<T>& values) {
  py::array_t<T> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::array_t<double> arrayOf(const Points& points) { return pointsArray(points); }

config::AssociationConfig associationWith(const config::ScenarioConfig& cfg, const std::string& clusterer) {
  if (clustererRegistry().find(clusterer) == nullptr) {
    throw py::value_error("clusterer '" + clusterer + "': not a clusterer (swarmtrack list)");
  }
  config::AssociationConfig a = cfg.association;
  a.clusterer = clusterer;
  return a;
}

py::dict cluster(const Dense& points, int groups, const std::string& clusterer, std::uint64_t seed,
                 const config::ScenarioConfig& cfg) {
  const Points p = pointsOf(points, "points");
  if (groups < 1 || groups > p.rows()) throw py::value_error("groups: expected 1 <= M <= n");
  const auto method = makeClusterer(associationWith(cfg, clusterer));
  Rng rng = Rng::stream(seed, 0, streams::kAssociation);
  const Clustering c = method->cluster(p, groups, rng);
  py::dict out;
  out["labels"] = arrayOf(c.labels);
  out["centres"] = arrayOf(c.centres);
  out["iterations"] = c.iterations;
  return out;
}

py::dict associateAll(const Dense& uavs, const Dense& targets, const std::string& clusterer, std::uint64_t seed,
                      const config::ScenarioConfig& cfg) {
  const Points u = pointsOf(uavs, "uavs");
  const Points t = pointsOf(targets, "targets");
  if (t.rows() < 1 || t.rows() > u.rows()) throw py::value_error("targets: expected 1 <= M <= N");
  const config::AssociationConfig a = associationWith(cfg, clusterer);
  Rng rng = Rng::stream(seed, 0, streams::kAssociation);
  const Association result = associate(*makeClusterer(a), a, u, t, rng);
  py::dict out;
  out["subswarm"] = arrayOf(result.subswarm);
  out["target_of_subswarm"] = arrayOf(result.targetOfSubswarm);
  out["target_of_uav"] = arrayOf(result.targetOfUav);
  out["centroids"] = arrayOf(result.centroids);
  return out;
}

py::tuple match(const py::array_t<double, py::array::c_style | py::array::forcecast>& cost, bool nearest) {
  if (cost.ndim() != 2) throw py::value_error("cost: expected a 2-d array");
  Eigen::MatrixXd m(cost.shape(0), cost.shape(1));
  for (py::ssize_t i = 0; i < cost.shape(0); ++i) {
    for (py::ssize_t j = 0; j < cost.shape(1); ++j) m(i, j) = cost.at(i, j);
  }
  if (!nearest && m.rows() > m.cols()) throw py::value_error("cost: hungarian needs rows <= columns");
  const Matching result = nearest ? nearestColumns(m) : hungarian(m);
  return py::make_tuple(arrayOf(result.columnOfRow), result.cost);
}

py::dict evaluate(const Dense& positions, const py::array_t<double, py::array::forcecast>& powers, const Dense& jammers,
                  const config::ScenarioConfig& cfg, std::uint64_t seed) {
  const Points u = pointsOf(positions, "positions");
  const Points j = pointsOf(jammers, "jammers");
  if (powers.ndim() != 1 || powers.shape(0) != u.rows()) {
    throw py::value_error("powers: expected shape (" + std::to_string(u.rows()) + ",)");
  }
  const ChannelParams params = ChannelParams::fromConfig(cfg.channel);
  ChannelModel model(params);
  const std::vector<int> channel(static_cast<std::size_t>(u.rows()), 0);
  Rng rng = Rng::stream(seed, 0, streams::kFading);
  LinkState links;
  model.evaluate(u, j, std::span<const double>(powers.data(), static_cast<std::size_t>(powers.shape(0))), channel, rng,
                 links);
  py::dict out;
  out["receiver"] = arrayOf(links.receiver);
  out["distance"] = arrayOf(links.distance);
  out["gain"] = arrayOf(links.gain);
  out["signal"] = arrayOf(links.signal);
  out["interference_uav"] = arrayOf(links.interferenceUav);
  out["jamming"] = arrayOf(links.jamming);
  out["sinr"] = arrayOf(links.sinr);
  return out;
}

/// A power policy solved for one slot (swarmtrack.power.solve_slot).
struct SolvedSlot {
  std::unique_ptr<PowerPolicy> policy;
  SlotReport report;
};

std::unique_ptr<SolvedSlot> solveSlot(const std::vector<double>& linkGain, const std::vector<double>& meanGainUav,
                                      const std::vector<double>& meanGainJammer, const std::vector<double>& energies,
                                      int jammers, const config::ScenarioConfig& cfg) {
  if (meanGainUav.size() != linkGain.size() || meanGainJammer.size() != linkGain.size() || linkGain.empty()) {
    throw py::value_error("geometry: link_gain, mean_gain_uav and mean_gain_jammer need the same length Y >= 1");
  }
  SlotGeometry geometry{
      linkGain, meanGainUav, meanGainJammer, static_cast<int>(energies.size()), jammers, cfg.time.stepDuration()};
  auto solved = std::make_unique<SolvedSlot>();
  solved->policy = makePowerPolicy(cfg.power, cfg.channel);
  solved->report = solved->policy->planSlot(geometry, energies);
  return solved;
}

py::array_t<double> powersOf(const SolvedSlot& s, int subslot, const py::array_t<double, py::array::forcecast>& energy,
                             const py::array_t<double, py::array::forcecast>& linkGain,
                             const py::array_t<double, py::array::forcecast>& interferenceUav,
                             const py::array_t<double, py::array::forcecast>& jamming) {
  const py::ssize_t n = energy.size();
  if (linkGain.size() != n || interferenceUav.size() != n || jamming.size() != n) {
    throw py::value_error("power: energy, link_gain, interference_uav and jamming need the same length");
  }
  py::array_t<double> out(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    out.mutable_data()[i] = s.policy->transmitPower(subslot, energy.data()[i], linkGain.data()[i],
                                                    interferenceUav.data()[i], jamming.data()[i]);
  }
  return out;
}

// One planner step as the engine takes it (engine.cpp, EngineSettings; the
// planner stream of (seed, run 0), so the first step of a run): the planner
// named `planner` (empty: the scenario's; a user planner of `variants` first),
// then the safety layer when `planning.safety: project`.
py::tuple planStep(const Dense& positions, const Dense& goals, const Dense& jammers, double kRep, double kJam,
                   const std::string& planner, std::uint64_t seed, const config::ScenarioConfig& cfg,
                   const PyVariants& variants) {
  const Points u = pointsOf(positions, "positions");
  const Points g = pointsOf(goals, "goals");
  const Points j = pointsOf(jammers, "jammers");
  if (g.rows() != u.rows()) throw py::value_error("goals: expected shape (" + std::to_string(u.rows()) + ", 3)");
  config::PlanningConfig planning = cfg.planning;
  if (!planner.empty()) planning.planner = planner;
  const auto user = variants.variants->planners.find(planning.planner);
  if (user == variants.variants->planners.end() && plannerRegistry().find(planning.planner) == nullptr) {
    throw py::value_error("planner '" + planning.planner + "': not a planner (swarmtrack list)");
  }
  const std::unique_ptr<Planner> method =
      user != variants.variants->planners.end() ? user->second(planning) : makePlanner(planning);
  const Scenario scenario(cfg);
  const Points goalVelocities = Points::Zero(u.rows(), 3);
  PlanningInput input;
  input.uavs = &u;
  input.goals = &g;
  input.jammers = &j;
  input.obstacles = &scenario.obstacles;
  input.gains = PlannerGains{kRep, kJam};
  input.stepLength = cfg.world.step_length;
  input.holdRadius = cfg.world.d_max;
  input.hold = cfg.planning.hold;
  input.goalVelocities = &goalVelocities;
  input.stepDuration = cfg.time.stepDuration();
  input.maxSpeed = cfg.world.v_max;
  input.followRadius = cfg.planning.follow_radius * cfg.world.d_max;
  const std::unique_ptr<PlannerState> state = method->initialState(static_cast<int>(u.rows()));
  Rng rng = Rng::stream(seed, 0, streams::kPlanner);
  Points next;
  {
    const py::gil_scoped_release release;  // a Python planner takes it back
    method->step(input, *state, next, rng);
  }
  int changed = 0;
  if (cfg.planning.safety == config::Safety::kProject) {
    const planning::SafetySettings safety{cfg.world.r_collide, cfg.planning.safety_clearance, cfg.world.step_length};
    planning::SafetyScratch scratch;
    changed = planning::applySafety(u, next, scenario.obstacles, j, safety, scratch).changed;
  }
  return py::make_tuple(arrayOf(next), changed);
}

}  // namespace

void bindAlgorithms(py::module_& m) {
  m.def("plan_step", &planStep, py::arg("positions"), py::arg("goals"), py::arg("jammers"), py::arg("k_rep"),
        py::arg("k_jam"), py::arg("planner"), py::arg("seed"), py::arg("config"), py::arg("variants"));
  m.def("cluster", &cluster, py::arg("points"), py::arg("groups"), py::arg("clusterer"), py::arg("seed"),
        py::arg("config"));
  m.def("associate", &associateAll, py::arg("uavs"), py::arg("targets"), py::arg("clusterer"), py::arg("seed"),
        py::arg("config"));
  m.def("match", &match, py::arg("cost"), py::arg("nearest"));
  m.def("evaluate_channel", &evaluate, py::arg("positions"), py::arg("powers"), py::arg("jammers"), py::arg("config"),
        py::arg("seed"));
  py::class_<SolvedSlot>(m, "SolvedSlot", "One slot solved by a power policy (swarmtrack.power.solve_slot).")
      .def_property_readonly(
          "kappa", [](const SolvedSlot& s) { return s.report.kappa; }, "the solver's kappa")
      .def_property_readonly(
          "iterations", [](const SolvedSlot& s) { return s.report.iterations; }, "iterations the solver took")
      .def_property_readonly(
          "residual", [](const SolvedSlot& s) { return s.report.residual; }, "the solver's final residual")
      .def_property_readonly(
          "mass_error", [](const SolvedSlot& s) { return s.report.massError; }, "the density's mass error")
      .def_property_readonly(
          "converged", [](const SolvedSlot& s) { return s.report.converged; }, "True when the solver converged")
      .def_property_readonly(
          "note", [](const SolvedSlot& s) { return s.report.note; }, "the solver's note (empty: none)")
      .def("powers", &powersOf, py::arg("subslot"), py::arg("energy"), py::arg("link_gain"),
           py::arg("interference_uav"), py::arg("jamming"),
           "The powers, W, of UAVs with these energies and measurements at sub-slot `subslot` (arrays of one "
           "length).");
  m.def("solve_slot", &solveSlot, py::arg("link_gain"), py::arg("mean_gain_uav"), py::arg("mean_gain_jammer"),
        py::arg("energies"), py::arg("jammers"), py::arg("config"));
}

}  // namespace swarmtrack::python
