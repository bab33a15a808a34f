#pragma once
// Whose fault a failed command is. Bad input (config::ConfigError: a config
// value, flag or output path) is the user's: exit 2 with its message. Anything
// else is a bug in swarmtrack (InternalError from a failed SWARMTRACK_CHECK,
// or any other exception): "swarmtrack: internal error: ..." and exit 1.

#include <functional>
#include <iosfwd>

namespace swarmtrack::cli {

/// Runs `command` and returns its exit code, or reports what it threw on `err`
/// and returns the exit code for it.
int runGuarded(const std::function<int()>& command, std::ostream& err);

}  // namespace swarmtrack::cli
