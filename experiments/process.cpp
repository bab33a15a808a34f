#include "process.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <iostream>
#include <stdexcept>

namespace swarmtrack::experiments {

std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

CommandResult runCommand(const std::string& command) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot start /bin/sh for: " + command);
  CommandResult result;
  std::array<char, 4096> buffer{};
  std::size_t read = 0;
  while ((read = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), read);
  const int status = ::pclose(pipe);
  if (status == -1) throw std::runtime_error("lost the status of: " + command);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

void plot(const std::string& script, const std::vector<std::string>& arguments) {
  std::string command =
      shellQuote(SWARMTRACK_PYTHON) + " " + shellQuote(SWARMTRACK_SOURCE_DIR "/python/swarmtrack/plots/" + script);
  for (const auto& argument : arguments) command += " " + shellQuote(argument);
  const CommandResult result = runCommand(command);
  std::cout << result.output;
  if (result.exitCode != 0) {
    throw std::runtime_error("plotting failed (python/swarmtrack/plots/" + script + ", exit status " +
                             std::to_string(result.exitCode) + "; the data files are written): " + command);
  }
}

}  // namespace swarmtrack::experiments
