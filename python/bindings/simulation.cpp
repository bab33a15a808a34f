// swarmtrack._core.Simulation: a run stepped from Python (engine/simulation.hpp),
// its state as zero-copy read-only numpy arrays, its summary and files.
#include "bindings.hpp"

#include "swarmtrack/engine/simulation.hpp"

#include <pybind11/stl.h>

#include <memory>
#include <sstream>

namespace swarmtrack::python {

namespace {

/// The engine (shared: its algorithms) and one run of it.
struct PySimulation {
  std::shared_ptr<const Engine> engine;
  std::unique_ptr<Simulation> simulation;
  config::ScenarioConfig config;
};

// The engine takes a snapshot of the variants: a later registration does not change a running simulation.
std::unique_ptr<PySimulation> makeSimulation(const config::ScenarioConfig& cfg, std::uint64_t seed, std::uint64_t run,
                                             bool recordTrajectories, bool reusePrediction,
                                             const PyVariants& variants) {
  auto sim = std::make_unique<PySimulation>();
  sim->config = cfg;
  sim->engine = std::make_shared<const Engine>(Scenario(cfg), std::make_shared<const UserVariants>(*variants.variants));
  RunOptions options;
  options.seed = seed;
  options.run = run;
  options.recordTrajectories = recordTrajectories;
  options.reusePrediction = reusePrediction;
  sim->simulation = std::make_unique<Simulation>(*sim->engine, options);
  return sim;
}

// A real-valued array of exactly `shape` (columns 0: any rows), as float64.
py::array_t<double, py::array::f_style | py::array::forcecast> checked(const py::object& value, const char* name,
                                                                       std::vector<py::ssize_t> shape) {
  const py::array raw = py::array::ensure(value);
  if (!raw) throw py::type_error(std::string(name) + ": expected an array");
  const char kind = raw.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::type_error(std::string(name) + ": expected a real-valued array, got dtype " +
                         py::str(raw.dtype()).cast<std::string>());
  }
  bool ok = raw.ndim() == static_cast<py::ssize_t>(shape.size());
  for (std::size_t k = 0; ok && k < shape.size(); ++k) ok = raw.shape(static_cast<py::ssize_t>(k)) == shape[k];
  if (!ok) {
    std::string expected = "(" + std::to_string(shape[0]) + (shape.size() == 1 ? ",)" : ", 3)");
    throw py::value_error(std::string(name) + ": expected shape " + expected + ", got " + shapeText(raw));
  }
  return py::array_t<double, py::array::f_style | py::array::forcecast>::ensure(raw);
}

bool step(PySimulation& s, const py::object& powers, const py::object& moves) {
  const auto n = static_cast<py::ssize_t>(s.config.world.uavs);
  StepOverride override;
  if (!powers.is_none()) {
    const auto p = checked(powers, "powers", {n});
    override.powers.emplace(p.data(), p.data() + n);
  }
  if (!moves.is_none()) {
    const auto q = checked(moves, "moves", {n, 3});
    override.moves.emplace(Eigen::Map<const Points>(q.data(), n, 3));
  }
  const py::gil_scoped_release release;  // a Python policy takes it back
  return s.simulation->step(override);
}

py::array pointsView(const Points& points, py::handle owner) {
  const auto rows = static_cast<py::ssize_t>(points.rows());
  const auto size = static_cast<py::ssize_t>(sizeof(double));
  return readOnlyView(points.data(), {rows, 3}, {size, size * std::max<py::ssize_t>(rows, 1)}, owner);
}

template <class T>
py::array spanView(std::span<const T> values, py::handle owner) {
  return readOnlyView(values.data(), {static_cast<py::ssize_t>(values.size())}, {static_cast<py::ssize_t>(sizeof(T))},
                      owner);
}

py::list slotReports(const Simulation& sim) {
  py::list reports;
  for (const SlotRecord& r : sim.slotReports()) {
    py::dict d;
    d["slot"] = r.slot;
    d["channel"] = r.channel;
    d["kappa"] = r.power.kappa;
    d["iterations"] = r.power.iterations;
    d["residual"] = r.power.residual;
    d["mass_error"] = r.power.massError;
    d["converged"] = r.power.converged;
    d["note"] = r.power.note;
    reports.append(d);
  }
  return reports;
}

void bindViews(py::class_<PySimulation>& c) {
  using S = PySimulation;
  c.def_property_readonly("positions",
                          [](py::object self) { return pointsView(self.cast<S&>().simulation->world().uavs, self); });
  c.def_property_readonly(
      "targets", [](py::object self) { return pointsView(self.cast<S&>().simulation->world().targets, self); });
  c.def_property_readonly(
      "jammers", [](py::object self) { return pointsView(self.cast<S&>().simulation->world().jammers, self); });
  c.def_property_readonly("association",
                          [](py::object self) { return spanView(self.cast<S&>().simulation->association(), self); });
  c.def_property_readonly("receivers",
                          [](py::object self) { return spanView(self.cast<S&>().simulation->receivers(), self); });
  c.def_property_readonly("powers",
                          [](py::object self) { return spanView(self.cast<S&>().simulation->powers(), self); });
  c.def_property_readonly("sinr", [](py::object self) { return spanView(self.cast<S&>().simulation->sinr(), self); });
  c.def_property_readonly("interference_uav", [](py::object self) {
    return spanView(self.cast<S&>().simulation->interferenceUav(), self);
  });
  c.def_property_readonly("jamming",
                          [](py::object self) { return spanView(self.cast<S&>().simulation->jamming(), self); });
  c.def_property_readonly("energies",
                          [](py::object self) { return spanView(self.cast<S&>().simulation->energies(), self); });
}

}  // namespace

void bindSimulation(py::module_& m) {
  using S = PySimulation;
  py::class_<S> c(m, "Simulation", "One run of the engine, stepped from Python (swarmtrack.Simulation wraps it).");
  c.def(py::init(&makeSimulation), py::arg("config"), py::arg("seed"), py::arg("run") = 0,
        py::arg("record_trajectories"), py::arg("reuse_prediction"), py::arg("variants"));
  c.def("step", &step, py::arg("powers") = py::none(), py::arg("moves") = py::none());
  c.def("run_slot", [](S& s) { return s.simulation->runSlot(); });
  c.def(
      "run", [](S& s, int maxSteps) { return s.simulation->run(maxSteps); }, py::arg("max_steps") = -1);
  c.def_property_readonly("done", [](const S& s) { return s.simulation->done(); });
  c.def_property_readonly("step_index", [](const S& s) { return s.simulation->stepIndex(); });
  c.def_property_readonly("slot_index", [](const S& s) { return s.simulation->slotIndex(); });
  c.def_property_readonly("gains", [](const S& s) {
    const PlannerGains g = s.simulation->gains();
    return py::make_tuple(g.kRep, g.kJam);
  });
  c.def_property_readonly("slot_reports", [](const S& s) { return slotReports(*s.simulation); });
  c.def_property_readonly("config", [](const S& s) { return s.config; });
  c.def("summary", [](const S& s) {
    (void)s.simulation->summary();
    return summaryDict(s.simulation->result());
  });
  c.def("write", [](const S& s, const std::string& directory) {
    (void)s.simulation->summary();
    writeRunFolder(directory, s.simulation->result(), s.config);
  });
  bindViews(c);
}

}  // namespace swarmtrack::python
