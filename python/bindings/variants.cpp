// swarmtrack._core.Variants: power policies written in Python, under names a
// scenario then selects (`power.policy: mine`). The Python package owns one
// Variants value and passes it to every load and engine it makes; the library
// keeps no global list (engine.hpp, UserVariants).
#include "bindings.hpp"

#include "swarmtrack/association/clusterer.hpp"
#include "swarmtrack/planning/planner.hpp"
#include "swarmtrack/power/power_policy.hpp"

#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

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

// `value` as an array of `rows` x `columns` (columns 0: 1-d) of dtype kind `kinds`
// ("fiu": real, "iu": integer); ValueError / TypeError naming `what` and the expected shape.
py::array checkedAnswer(const py::object& value, const std::string& what, py::ssize_t rows, py::ssize_t columns,
                        const char* kinds) {
  const std::string expected =
      "(" + std::to_string(rows) + (columns == 0 ? std::string(",)") : ", " + std::to_string(columns) + ")");
  const py::array raw = py::array::ensure(value);
  if (!raw) throw py::type_error(what + ": expected an array of shape " + expected);
  if (std::string(kinds).find(raw.dtype().kind()) == std::string::npos) {
    throw py::type_error(what + ": expected a" + std::string(kinds[0] == 'i' ? "n integer" : " real-valued") +
                         " array, got dtype " + py::str(raw.dtype()).cast<std::string>());
  }
  const bool ok = columns == 0 ? raw.ndim() == 1 && raw.shape(0) == rows
                               : raw.ndim() == 2 && raw.shape(0) == rows && raw.shape(1) == columns;
  if (!ok) throw py::value_error(what + ": expected shape " + expected + ", got " + shapeText(raw));
  return raw;
}

py::object simpleNamespace(py::dict fields) { return py::module_::import("types").attr("SimpleNamespace")(**fields); }

/// A Python planner keeps nothing between steps on the engine's side.
class PythonPlannerState final : public PlannerState {
 public:
  [[nodiscard]] std::unique_ptr<PlannerState> clone() const override { return std::make_unique<PythonPlannerState>(); }
  void assign(const PlannerState& /*other*/) override {}
};

// The obstacles' bounding boxes, (K, 6): min x y z, max x y z.
py::array_t<double> obstacleBounds(const Obstacles* obstacles) {
  const auto count = static_cast<py::ssize_t>(obstacles != nullptr ? obstacles->size() : 0);
  py::array_t<double> out({count, py::ssize_t{6}});
  auto view = out.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < count; ++k) {
    const Box& box = (*obstacles)[static_cast<std::size_t>(k)].bounds();
    for (int a = 0; a < 3; ++a) {
      view(k, a) = box.min[a];
      view(k, 3 + a) = box.max[a];
    }
  }
  return out;
}

/// A planner that calls `fn(step)` once per planner step (docs/python.md);
/// `fn` returns the UAVs' next positions, (N, 3); a move longer than L is
/// shortened to L.
class PythonPlanner final : public Planner {
 public:
  PythonPlanner(std::string name, std::shared_ptr<py::object> fn) : name_(std::move(name)), fn_(std::move(fn)) {}
  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] std::unique_ptr<PlannerState> initialState(int /*uavCount*/) const override {
    return std::make_unique<PythonPlannerState>();
  }

  void step(const PlanningInput& input, PlannerState& /*state*/, Points& next, Rng& /*rng*/) const override {
    py::gil_scoped_acquire gil;
    const Points& uavs = *input.uavs;
    const auto n = static_cast<py::ssize_t>(uavs.rows());
    py::dict fields;
    fields["positions"] = pointsArray(uavs);
    fields["goals"] = pointsArray(*input.goals);
    fields["jammers"] = pointsArray(*input.jammers);
    fields["obstacles"] = obstacleBounds(input.obstacles);
    fields["k_rep"] = input.gains.kRep;
    fields["k_jam"] = input.gains.kJam;
    fields["step_length"] = input.stepLength;
    fields["hold_radius"] = input.holdRadius;
    fields["step_duration"] = input.stepDuration;
    fields["max_speed"] = input.maxSpeed;
    const py::object answer = (*fn_)(simpleNamespace(fields));
    const auto positions = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
        checkedAnswer(answer, "planner '" + name_ + "'", n, 3, "fiu"));
    const double* p = positions.data();
    next.resize(uavs.rows(), 3);
    for (Eigen::Index i = 0; i < uavs.rows(); ++i) {
      const Vec3 to(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
      if (!to.allFinite())
        throw py::value_error("planner '" + name_ + "': non-finite position of UAV " + std::to_string(i));
      const Vec3 from = uavs.row(i).transpose();
      const double length = (to - from).norm();
      next.row(i) =
          (length > input.stepLength ? Vec3(from + (to - from) * (input.stepLength / length)) : to).transpose();
    }
  }

 private:
  std::string name_;
  std::shared_ptr<py::object> fn_;
};

/// A clusterer that calls `fn(points, M)` (docs/python.md): labels (K,) int,
/// or (labels, centres (M, 3)).
class PythonClusterer final : public Clusterer {
 public:
  PythonClusterer(std::string name, std::shared_ptr<py::object> fn) : name_(std::move(name)), fn_(std::move(fn)) {}
  [[nodiscard]] std::string_view name() const override { return name_; }

  [[nodiscard]] Clustering cluster(const Points& uavs, int groups, Rng& /*rng*/) const override {
    py::gil_scoped_acquire gil;
    const auto k = static_cast<py::ssize_t>(uavs.rows());
    const py::object answer = (*fn_)(pointsArray(uavs), groups);
    const bool pair = py::isinstance<py::tuple>(answer) && py::len(answer) == 2;
    const std::string what = "clusterer '" + name_ + "'";
    const auto labels = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(
        checkedAnswer(pair ? py::object(answer.cast<py::tuple>()[0]) : answer, what + " labels", k, 0, "iu"));
    Clustering c;
    c.labels.resize(static_cast<std::size_t>(k));
    for (py::ssize_t i = 0; i < k; ++i) {
      const std::int64_t label = labels.data()[i];
      if (label < 0 || label >= groups) {
        throw py::value_error(what + ": label " + std::to_string(label) + " of point " + std::to_string(i) +
                              " is not in [0, " + std::to_string(groups) + ")");
      }
      c.labels[static_cast<std::size_t>(i)] = static_cast<int>(label);
    }
    c.iterations = 1;
    c.centres = Points::Zero(groups, 3);
    if (pair) {
      const auto centres = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
          checkedAnswer(answer.cast<py::tuple>()[1], what + " centres", groups, 3, "fiu"));
      for (Eigen::Index m = 0; m < groups; ++m) {
        for (int a = 0; a < 3; ++a) c.centres(m, a) = centres.data()[3 * m + a];
      }
    } else {
      std::vector<int> sizes(static_cast<std::size_t>(groups), 0);
      for (Eigen::Index i = 0; i < uavs.rows(); ++i) {
        const int m = c.labels[static_cast<std::size_t>(i)];
        c.centres.row(m) += uavs.row(i);
        ++sizes[static_cast<std::size_t>(m)];
      }
      for (int m = 0; m < groups; ++m) {
        if (sizes[static_cast<std::size_t>(m)] > 0) c.centres.row(m) /= sizes[static_cast<std::size_t>(m)];
      }
    }
    return c;
  }

 private:
  std::string name_;
  std::shared_ptr<py::object> fn_;
};

void checkRegistration(const char* call, const std::string& name, const py::object& fn, bool builtIn,
                       const char* family) {
  if (!PyCallable_Check(fn.ptr())) throw py::type_error(std::string(call) + ": fn must be callable");
  if (builtIn) throw py::value_error(std::string(call) + ": '" + name + "' is a built-in " + family);
}

void registerPlanner(PyVariants& v, const std::string& name, py::object fn) {
  checkRegistration("register_planner", name, fn, plannerRegistry().find(name) != nullptr, "planner");
  auto function = shared(std::move(fn));
  v.variants->planners[name] = [name, function](const config::PlanningConfig&) {
    return std::make_unique<PythonPlanner>(name, function);
  };
}

void registerClusterer(PyVariants& v, const std::string& name, py::object fn) {
  checkRegistration("register_clusterer", name, fn, clustererRegistry().find(name) != nullptr, "clusterer");
  auto function = shared(std::move(fn));
  v.variants->clusterers[name] = [name, function](const config::AssociationConfig&) {
    return std::make_unique<PythonClusterer>(name, function);
  };
}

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

template <class Map>
std::vector<std::string> namesOf(const Map& family) {
  std::vector<std::string> names;
  for (const auto& entry : family) names.push_back(entry.first);
  return names;
}

}  // namespace

void bindVariants(py::module_& m) {
  m.def("time_power_policy", &timePowerPolicy, py::arg("variants"), py::arg("name"), py::arg("subslots"),
        py::arg("uavs"), py::arg("calls"), py::arg("config"));
  py::class_<PyVariants>(m, "Variants", "User algorithms by name (swarmtrack.Variants wraps it).")
      .def(py::init<>())
      .def("register_power_policy", &registerPowerPolicy, py::arg("name"), py::arg("fn"))
      .def("register_planner", &registerPlanner, py::arg("name"), py::arg("fn"))
      .def("register_clusterer", &registerClusterer, py::arg("name"), py::arg("fn"))
      .def("power_policies", [](const PyVariants& v) { return namesOf(v.variants->powerPolicies); })
      .def("planners", [](const PyVariants& v) { return namesOf(v.variants->planners); })
      .def("clusterers", [](const PyVariants& v) { return namesOf(v.variants->clusterers); });
}

}  // namespace swarmtrack::python
