// swarmtrack._core: the compiled half of the Python package (docs/python.md).
// Scenarios (read, override, write), the Simulation with zero-copy read-only
// views of its state, and the run's records. The pure-Python package
// (python/swarmtrack) wraps these with docstrings, pandas and the env.
#include "bindings.hpp"

#include "swarmtrack/engine/run_output.hpp"
#include "swarmtrack/io/output.hpp"

#include <pybind11/stl.h>

#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace swarmtrack::python {

namespace {

// The config applied over a resolved config: the resolved YAML as a file of
// its own (its errors cite the override as the CLI cites --set).
config::ScenarioConfig withOverrides(const config::ScenarioConfig& base, const std::vector<std::string>& texts,
                                     const PyVariants& variants) {
  std::vector<config::Override> overrides;
  for (const auto& text : texts) overrides.push_back(config::parseOverride(text, "with_overrides"));
  char pattern[] = "/tmp/swarmtrack-scenario-XXXXXX";
  const int fd = mkstemp(pattern);
  if (fd < 0) throw std::runtime_error("with_overrides: cannot create a temporary file");
  close(fd);
  const std::string path = pattern;
  {
    std::ofstream out(path);
    out << config::toYaml(base);
  }
  try {
    config::ScenarioConfig result = config::loadScenario(path, overrides, variants.variants->choices());
    std::filesystem::remove(path);
    return result;
  } catch (...) {
    std::filesystem::remove(path);
    throw;
  }
}

void bindScenario(py::module_& m) {
  py::class_<config::ScenarioConfig>(m, "ScenarioConfig", "A resolved scenario config (swarmtrack.Scenario wraps it).")
      .def_readwrite("name", &config::ScenarioConfig::name)
      .def_property_readonly("uavs", [](const config::ScenarioConfig& c) { return c.world.uavs; })
      .def_property_readonly("targets", [](const config::ScenarioConfig& c) { return c.world.targets; })
      .def_property_readonly("max_steps", [](const config::ScenarioConfig& c) { return c.time.max_steps; })
      .def_property_readonly("subslots", [](const config::ScenarioConfig& c) { return c.time.subslots; })
      .def_property_readonly("power_policy", [](const config::ScenarioConfig& c) { return c.power.policy; })
      .def_property_readonly("p_max", [](const config::ScenarioConfig& c) { return c.channel.p_max; })
      .def_property_readonly("step_duration", [](const config::ScenarioConfig& c) { return c.time.stepDuration(); })
      .def_property_readonly("seed", [](const config::ScenarioConfig& c) { return c.seed; })
      .def_property_readonly("planner", [](const config::ScenarioConfig& c) { return c.planning.planner; })
      .def_property_readonly("clusterer", [](const config::ScenarioConfig& c) { return c.association.clusterer; })
      .def_property_readonly("k_rep", [](const config::ScenarioConfig& c) { return c.planning.k_rep; })
      .def_property_readonly("k_jam", [](const config::ScenarioConfig& c) { return c.planning.k_jam; })
      .def_property_readonly("d_max", [](const config::ScenarioConfig& c) { return c.world.d_max; })
      .def_property_readonly("step_length", [](const config::ScenarioConfig& c) { return c.world.step_length; })
      .def_property_readonly("energy_max", [](const config::ScenarioConfig& c) { return c.power.energy_max; })
      .def_property_readonly("sinr_threshold",
                             [](const config::ScenarioConfig& c) { return c.channel.sinrThresholdLinear(); })
      .def_property_readonly("env",
                             [](const config::ScenarioConfig& c) {
                               py::dict d;
                               d["reward_sinr"] = c.env.reward_sinr;
                               d["reward_energy"] = c.env.reward_energy;
                               d["reward_distance"] = c.env.reward_distance;
                               d["neighbours"] = c.env.neighbours;
                               d["heading"] = c.env.heading;
                               d["max_turn"] = c.env.max_turn;
                               return d;
                             })
      .def("to_yaml", [](const config::ScenarioConfig& c) { return config::toYaml(c); })
      .def("with_overrides", &withOverrides, py::arg("overrides"), py::arg("variants"))
      .def("__eq__", [](const config::ScenarioConfig& a, const config::ScenarioConfig& b) { return a == b; });
  m.def(
      "load_scenario",
      [](const std::string& path, const std::vector<std::string>& sets, const PyVariants& variants) {
        std::vector<config::Override> overrides;
        for (const auto& text : sets) overrides.push_back(config::parseOverride(text, "--set"));
        return config::loadScenario(path, overrides, variants.variants->choices());
      },
      py::arg("path"), py::arg("sets"), py::arg("variants"));
  m.def(
      "scenario_from_yaml",
      [](const std::string& text, const std::string& name, const PyVariants& variants) {
        return config::loadString<config::ScenarioConfig>(text, name, variants.variants->choices());
      },
      py::arg("text"), py::arg("name"), py::arg("variants"));
  m.def("default_scenario", [] { return config::ScenarioConfig{}; });
}

}  // namespace

py::dict summaryDict(const RunResult& result) {
  const py::module_ json = py::module_::import("json");
  return json.attr("loads")(runSummaryJson(result).dump());
}

void writeRunFolder(const std::string& directory, const RunResult& result, const config::ScenarioConfig& cfg) {
  const std::filesystem::path folder(directory);
  writeRun(folder, result);
  io::writeFileAtomically(folder / "config.yaml", config::toYaml(cfg));
}

}  // namespace swarmtrack::python

PYBIND11_MODULE(_core, m) {
  using namespace swarmtrack;
  m.doc() = "swarmtrack's compiled core (use the swarmtrack package, not this module)";
  pybind11::register_exception<config::ConfigError>(m, "ConfigError", PyExc_ValueError);
  pybind11::register_exception<InternalError>(m, "InternalError", PyExc_RuntimeError);
  python::bindVariants(m);
  python::bindScenario(m);
  python::bindSimulation(m);
  python::bindAlgorithms(m);
  python::bindCli(m);
}
