#pragma once
// The one place where experiments start other programs: the plotting scripts
// and the commands `repro all` runs (each target in its own process, git).

#include <string>
#include <vector>

namespace swarmtrack::experiments {

/// `text` quoted for /bin/sh, so a path with spaces or quotes stays one word.
std::string shellQuote(const std::string& text);

struct CommandResult {
  int exitCode = 0;    ///< the command's exit status; 128 + N when killed by signal N
  std::string output;  ///< what it wrote to stdout (stderr passes through)
};

/// Runs `command` with /bin/sh and returns its exit status and stdout.
/// Throws std::runtime_error when the shell cannot be started.
CommandResult runCommand(const std::string& command);

/// Runs python/<script> with SWARMTRACK_PYTHON (Debian's /usr/bin/python3) on
/// `arguments`, forwarding its stdout to ours. Throws std::runtime_error with
/// the command when the script fails; the data files it reads stay written.
void plot(const std::string& script, const std::vector<std::string>& arguments);

}  // namespace swarmtrack::experiments
