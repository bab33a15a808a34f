#pragma once
// Subcommands of the swarmtrack CLI. Each lives in its own file and adds
// itself to the app; its callback runs the command and sets the exit code.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace swarmtrack::cli {

/// Exit codes: 0 success, 1 failure (an internal error: see guard.hpp), 2 bad
/// input (a config value, flag or output path: config::ConfigError).
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

/// What a command's parse step leaves for main to run.
struct Invocation {
  std::function<int()> run;
};

void addConfigCommand(CLI::App& app, Invocation& invocation);
void addScenarioCommand(CLI::App& app, Invocation& invocation);
void addListCommand(CLI::App& app, Invocation& invocation);
void addRunCommand(CLI::App& app, Invocation& invocation);
void addSweepCommand(CLI::App& app, Invocation& invocation);
/// "A..B" (inclusive) or one seed; config::ConfigError naming the flag otherwise.
std::vector<std::uint64_t> parseSeedRange(const std::string& text);
/// `swarmtrack repro <target>`: every reproduction target of SPEC §7.
void addReproCommand(CLI::App& app, Invocation& invocation);

}  // namespace swarmtrack::cli
