#pragma once
// Runs the swarmtrack CLI from a test and captures its exit code and output.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace swarmtrack::testing {

struct CliResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

/// A fresh, empty scratch directory under the system temp dir.
inline std::filesystem::path scratchDirectory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("swarmtrack-test-" + name + "-" +
                                                             std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Runs `swarmtrack <arguments>` (arguments are passed through the shell as written).
inline CliResult runCli(const std::string& arguments, const std::filesystem::path& scratch) {
  const auto outFile = scratch / "cli.stdout";
  const auto errFile = scratch / "cli.stderr";
  const std::string command = std::string("'") + SWARMTRACK_CLI + "' " + arguments + " >'" + outFile.string() +
                              "' 2>'" + errFile.string() + "'";
  const int status = std::system(command.c_str());
  CliResult result;
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = readText(outFile);
  result.err = readText(errFile);
  return result;
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

}  // namespace swarmtrack::testing
