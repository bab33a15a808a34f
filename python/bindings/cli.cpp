// swarmtrack._core.cli: the CLI's command tree (apps/, the commands that read
// user input: config, scenario, list, run, sweep, merge) inside this process,
// with the package's user variants visible to `run`, `sweep` and `config`.
#include "bindings.hpp"

#include "commands.hpp"
#include "guard.hpp"

#include <pybind11/stl.h>

#include <exception>
#include <iostream>

namespace swarmtrack::python {

namespace {

// Parses `argv` (without the program name) as main() does and runs the command
// with the GIL released; returns the exit code. A Python exception raised by a
// user variant during `run` propagates (in a sweep it fails that run only).
int runCli(const std::vector<std::string>& argv, const PyVariants& variants) {
  CLI::App app{"swarmtrack: UAV swarms tracking moving targets under jamming (in-process command tree)"};
  cli::Invocation invocation;
  invocation.variants = std::make_shared<const UserVariants>(*variants.variants);
  cli::addInputCommands(app, invocation);
  std::vector<std::string> words{"swarmtrack"};
  words.insert(words.end(), argv.begin(), argv.end());
  std::vector<char*> pointers;
  for (auto& word : words) pointers.push_back(word.data());
  if (const auto stop = cli::parseCommandLine(app, invocation, static_cast<int>(pointers.size()), pointers.data())) {
    return *stop;
  }
  std::exception_ptr pythonError;
  int code = 0;
  {
    const py::gil_scoped_release release;  // a Python variant takes it back
    code = cli::runGuarded(
        [&]() {
          try {
            return invocation.run();
          } catch (const py::error_already_set&) {
            pythonError = std::current_exception();
            return cli::kExitFailure;
          }
        },
        std::cerr);
    std::cout.flush();
    std::cerr.flush();
  }
  if (pythonError) std::rethrow_exception(pythonError);
  return code;
}

}  // namespace

void bindCli(py::module_& m) { m.def("cli", &runCli, py::arg("argv"), py::arg("variants")); }

}  // namespace swarmtrack::python
