// Checks of flags that are not config fields: seeds and output folders
// (docs/reliability.md). Each fails with config::ConfigError (exit 2) before
// anything is written.
#include "commands.hpp"

#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>

namespace swarmtrack::cli {

std::uint64_t parseSeed(const std::string& text, const std::string& flag) {
  std::uint64_t seed = 0;
  const char* end = text.data() + text.size();
  auto [last, ec] = std::from_chars(text.data(), end, seed);
  if (ec == std::errc::result_out_of_range) {
    throw config::ConfigError(flag + " = " + text + ": seed out of range (0 to 18446744073709551615)");
  }
  if (text.empty() || ec != std::errc() || last != end) {
    throw config::ConfigError(flag + " = " + text +
                              ": expected a non-negative integer seed (0 to 18446744073709551615)");
  }
  return seed;
}

std::optional<std::uint64_t> parseSeedOption(const std::optional<std::string>& text, const std::string& flag) {
  if (!text) return std::nullopt;
  return parseSeed(*text, flag);
}

void checkOutputFolder(const std::string& out, const std::string& flag) {
  namespace fs = std::filesystem;
  if (out.empty()) throw config::ConfigError(flag + " = : expected a folder name");
  std::error_code error;
  fs::path probe = fs::absolute(fs::path(out), error);
  if (fs::exists(probe, error) && !fs::is_directory(probe, error)) {
    throw config::ConfigError(flag + " = " + out + ": exists and is not a directory");
  }
  // The nearest folder that exists must be a folder we may write in.
  while (!fs::exists(probe, error) && probe.has_parent_path() && probe.parent_path() != probe) {
    probe = probe.parent_path();
  }
  if (!fs::is_directory(probe, error)) {
    throw config::ConfigError(flag + " = " + out + ": " + probe.string() + " is not a directory");
  }
  // access() lets root pass everywhere; making (and removing) a folder there is the real test.
  std::string trial = (probe / ".swarmtrack-probe-XXXXXX").string();
  if (::access(probe.c_str(), W_OK | X_OK) != 0 || ::mkdtemp(trial.data()) == nullptr) {
    throw config::ConfigError(flag + " = " + out + ": cannot write in " + probe.string() + ": " + std::strerror(errno));
  }
  ::rmdir(trial.c_str());
}

void createOutputFolder(const std::string& out, const std::string& flag) {
  checkOutputFolder(out, flag);
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error) throw config::ConfigError(flag + " = " + out + ": cannot create the folder: " + error.message());
}

}  // namespace swarmtrack::cli
