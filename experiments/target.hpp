#pragma once
// A reproduction target of SPEC §7 as a command line sees it: a name, one line
// of help, its options, and what runs once they are parsed. The CLI builds
// `swarmtrack repro <name>` from this list; the drivers know nothing of the CLI.

#include <functional>
#include <string>
#include <vector>

// Declared only: CLI11 is header-only and slow to compile, so only the
// files that declare options include it.
namespace CLI {
class App;
}  // namespace CLI

namespace swarmtrack::experiments {

/// Runs a target with its parsed options. Throws config::ConfigError on bad
/// input and any other exception on failure.
using Run = std::function<void()>;

struct Target {
  std::string name;  ///< `repro <name>`
  std::string help;  ///< one line for `repro --help`
  /// Declares the target's options on `command` (bound to an options struct
  /// it owns) and returns what runs the target with their parsed values.
  std::function<Run(CLI::App& command)> addOptions;
};

/// Every target, in the order `repro --help` lists them.
std::vector<Target> targets();

}  // namespace swarmtrack::experiments
