#pragma once
// Shared by the binding files of swarmtrack._core.

#include "swarmtrack/core/check.hpp"
#include "swarmtrack/core/types.hpp"
#include "swarmtrack/engine/engine.hpp"
#include "swarmtrack/engine/scenario_config.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <sstream>
#include <string>

namespace swarmtrack::python {

namespace py = pybind11;

/// summary.json's content as a Python dict.
py::dict summaryDict(const RunResult& result);
/// The files `swarmtrack run` writes: the run's and config.yaml.
void writeRunFolder(const std::string& directory, const RunResult& result, const config::ScenarioConfig& cfg);

/// User variants by name (variants.cpp); the package owns one.
struct PyVariants {
  std::shared_ptr<UserVariants> variants = std::make_shared<UserVariants>();
};

/// swarmtrack._core.Simulation (simulation.cpp).
void bindSimulation(py::module_& m);
/// The algorithms on their own (algorithms.cpp).
void bindAlgorithms(py::module_& m);
/// swarmtrack._core.Variants (variants.cpp).
void bindVariants(py::module_& m);
/// swarmtrack._core.cli, the CLI's command tree in this process (cli.cpp).
void bindCli(py::module_& m);

/// An array's shape as Python prints it: "(3,)", "(12, 3)".
inline std::string shapeText(const py::array& a) {
  std::ostringstream text;
  text << "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) text << (k > 0 ? ", " : "") << a.shape(k);
  text << (a.ndim() == 1 ? ",)" : ")");
  return text.str();
}

/// A copy of `points` as an (N, 3) float64 array.
inline py::array_t<double> pointsArray(const Points& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.rows()), py::ssize_t{3}});
  auto view = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    for (int k = 0; k < 3; ++k) view(i, k) = points(i, k);
  }
  return out;
}

/// A read-only array over `data` kept alive by `owner` (no copy).
template <class T>
py::array readOnlyView(const T* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
                       py::handle owner) {
  py::array view(py::dtype::of<T>(), std::move(shape), std::move(strides), data, owner);
  py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return view;
}

}  // namespace swarmtrack::python
