// swarmtrack._core.Variants: power policies written in Python, under names a
// scenario then selects (`power.policy: mine`). The Python package owns one
// Variants value and passes it to every load and engine it makes; the library
// keeps no global list (engine.hpp, UserVariants).
#include "bindings.hpp"

#include "swarmtrack/power/power_policy.hpp"

#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>

namespace swarmtrack::python {

namespace {

/// A Python object that may be released from any thread (takes the GIL).
std::shared_ptr<py::object> shared(py::object object) {
  return std::shared_ptr<py::object>(new py::object(std::move(object)), [](py::object* p) {
    py::gil_scoped_acquire gil;
    delete p;
  });
}

py::array_t<double> copyOf(const std::vector<double>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

/// A power policy that calls `fn(slot)` once per slot per channel; `fn`
/// returns the slot's powers, (Y,) or (Y, N_c) (docs/python.md).
class PythonPowerPolicy final : public PowerPolicy {
 public:
  PythonPowerPolicy(std::string name, std::shared_ptr<py::object> fn, double pMax)
      : name_(std::move(name)), fn_(std::move(fn)), pMax_(pMax) {}
  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] std::string_view description() const override { return "a power policy written in Python"; }

  SlotReport planSlot(const SlotGeometry& geometry, const std::vector<double>& energies) override {
    py::gil_scoped_acquire gil;
    subslots_ = static_cast<int>(geometry.linkGain.size());
    members_ = static_cast<int>(energies.size());
    stepDuration_ = geometry.stepDuration;
    py::dict slot;
    slot["link_gain"] = copyOf(geometry.linkGain);
    slot["mean_gain_uav"] = copyOf(geometry.meanGainUav);
    slot["mean_gain_jammer"] = copyOf(geometry.meanGainJammer);
    slot["energies"] = copyOf(energies);
    slot["population"] = geometry.population;
    slot["jammers"] = geometry.jammers;
    slot["step_duration"] = geometry.stepDuration;
    slot["p_max"] = pMax_;
    if (!namespace_) namespace_ = shared(py::module_::import("types").attr("SimpleNamespace"));
    const py::object result = (*fn_)((*namespace_)(**slot));
    store(result);
    SlotReport report;
    report.note = "";
    return report;
  }

  [[nodiscard]] double transmitPower(int subslot, double energy, double linkGain, double interferenceUav,
                                     double jamming) const override {
    return transmitPowerOf(-1, subslot, energy, linkGain, interferenceUav, jamming);
  }

  [[nodiscard]] double transmitPowerOf(int member, int subslot, double energy, double linkGain, double /*iu*/,
                                       double /*ij*/) const override {
    if (member < 0 || member >= members_ || subslot >= subslots_ || linkGain <= 0.0) return 0.0;
    const double p = table_[static_cast<std::size_t>(subslot) * static_cast<std::size_t>(members_) +
                            static_cast<std::size_t>(member)];
    return std::clamp(p, 0.0, std::min(pMax_, energy / stepDuration_));
  }

 private:
  // The slot's table, Y x N_c (a (Y,) answer is the same power for every UAV).
  void store(const py::object& result) {
    const auto powers = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(result);
    const bool row = powers && powers.ndim() == 1 && powers.shape(0) == subslots_;
    const bool full = powers && powers.ndim() == 2 && powers.shape(0) == subslots_ && powers.shape(1) == members_;
    if (!row && !full) {
      throw py::value_error(
          "power policy '" + name_ + "': expected powers of shape (" + std::to_string(subslots_) + ",) or (" +
          std::to_string(subslots_) + ", " + std::to_string(members_) +
          ") (sub-slots Y, the channel's UAVs N_c), got " +
          (powers
               ? py::str(py::tuple(py::cast(std::vector<py::ssize_t>(powers.shape(), powers.shape() + powers.ndim()))))
                     .cast<std::string>()
               : std::string("no array")));
    }
    const auto size = static_cast<std::size_t>(subslots_) * static_cast<std::size_t>(members_);
    table_.resize(size);
    const double* source = powers.data();  // C order: row y holds the channel's UAVs
    if (full) {
      std::copy(source, source + size, table_.begin());
      return;
    }
    for (int y = 0; y < subslots_; ++y) {
      const auto first = table_.begin() + static_cast<std::ptrdiff_t>(y) * members_;
      std::fill(first, first + members_, source[y]);
    }
  }

  std::string name_;
  std::shared_ptr<py::object> fn_;
  double pMax_ = 0.0;
  double stepDuration_ = 1.0;
  int subslots_ = 0;
  int members_ = 0;
  std::vector<double> table_;
  std::shared_ptr<py::object> namespace_;  ///< types.SimpleNamespace
};

void registerPowerPolicy(PyVariants& v, const std::string& name, py::object fn) {
  if (!PyCallable_Check(fn.ptr())) throw py::type_error("register_power_policy: fn must be callable");
  if (powerPolicyRegistry().find(name) != nullptr) {
    throw py::value_error("register_power_policy: '" + name + "' is a built-in power policy");
  }
  auto function = shared(std::move(fn));
  v.variants->powerPolicies[name] = [name, function](const config::PowerConfig&, const config::ChannelConfig& channel) {
    return std::make_unique<PythonPowerPolicy>(name, function, channel.p_max);
  };
}

// `calls` solves of a fixed slot (Y sub-slots, N UAVs) by the user policy
// `name`, from C++ as the engine calls it; the wall time, s (bench/bench_python.py).
double timePowerPolicy(const PyVariants& v, const std::string& name, int subslots, int uavs, int calls,
                       const config::ScenarioConfig& cfg) {
  const auto entry = v.variants->powerPolicies.find(name);
  if (entry == v.variants->powerPolicies.end()) throw py::value_error("no user power policy '" + name + "'");
  const auto policy = entry->second(cfg.power, cfg.channel);
  const auto y = static_cast<std::size_t>(subslots);
  const SlotGeometry geometry{
      std::vector<double>(y, 1e-6), std::vector<double>(y, 1e-8), std::vector<double>(y, 1e-9), uavs, 1,
      cfg.time.stepDuration()};
  const std::vector<double> energies(static_cast<std::size_t>(uavs), cfg.power.energy_max);
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < calls; ++k) (void)policy->planSlot(geometry, energies);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void bindVariants(py::module_& m) {
  m.def("time_power_policy", &timePowerPolicy, py::arg("variants"), py::arg("name"), py::arg("subslots"),
        py::arg("uavs"), py::arg("calls"), py::arg("config"));
  py::class_<PyVariants>(m, "Variants", "User algorithms by name (swarmtrack.Variants wraps it).")
      .def(py::init<>())
      .def("register_power_policy", &registerPowerPolicy, py::arg("name"), py::arg("fn"))
      .def("power_policies", [](const PyVariants& v) {
        std::vector<std::string> names;
        for (const auto& entry : v.variants->powerPolicies) names.push_back(entry.first);
        return names;
      });
}

}  // namespace swarmtrack::python
