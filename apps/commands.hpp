#pragma once
// Subcommands of the swarmtrack CLI. Each lives in its own file and adds
// itself to the app; its callback runs the command and sets the exit code.

#include "swarmtrack/core/config/archive.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace swarmtrack {
struct UserVariants;  // engine/engine.hpp
}  // namespace swarmtrack

namespace swarmtrack::cli {

/// Exit codes: 0 success, 1 failure (an internal error: see guard.hpp), 2 bad
/// input (a config value, flag or output path: config::ConfigError), 3 a
/// sweep or merge that finished but some of whose runs failed (each is named,
/// with its error, in the aggregate; the other runs are complete).
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitRunsFailed = 3;

/// What a command's parse step leaves for main to run.
struct Invocation {
  std::function<int()> run;
  /// User variants the scenarios may name (the Python module's `cli()`; null in the binary).
  std::shared_ptr<const UserVariants> variants;
};

/// The config reader's extra names for `invocation.variants` (none when null).
config::ExtraChoices extraChoices(const Invocation& invocation);

void addConfigCommand(CLI::App& app, Invocation& invocation);
void addScenarioCommand(CLI::App& app, Invocation& invocation);
void addListCommand(CLI::App& app, Invocation& invocation);
void addRunCommand(CLI::App& app, Invocation& invocation);
void addSweepCommand(CLI::App& app, Invocation& invocation);
/// `swarmtrack merge DIR...`: the aggregate of a sweep run in shards.
void addMergeCommand(CLI::App& app, Invocation& invocation);

/// Every command that reads user input (all but `repro` and `view`), with the
/// app's help flags: main() and the CLI fuzz target build the same tree.
void addInputCommands(CLI::App& app, Invocation& invocation);
/// Parses `argc`/`argv` (argv[0] the program name) into the commands added to
/// `app`: nullopt when a command is ready in `invocation.run`, else the exit
/// code to stop with (0 after --help, kExitBadInput after a parse error, both
/// printed by CLI11).
std::optional<int> parseCommandLine(CLI::App& app, const Invocation& invocation, int argc, char** argv);

/// Adds the repeatable `--set key=value` option, read into `texts`.
void addSetOption(CLI::App* command, std::vector<std::string>& texts);
/// The `--set` texts as overrides, checked for form (their keys and values
/// are checked by the config reader, like the file's).
std::vector<config::Override> parseOverrides(const std::vector<std::string>& texts);
/// "A..B" (inclusive) or one seed; config::ConfigError naming the flag otherwise.
std::vector<std::uint64_t> parseSeedRange(const std::string& text);
/// `swarmtrack view RUN_DIR`: a self-contained HTML replay (docs/viewer.md).
void addViewCommand(CLI::App& app, Invocation& invocation);
/// `swarmtrack repro <target>`: every reproduction target of SPEC §7.
void addReproCommand(CLI::App& app, Invocation& invocation);

}  // namespace swarmtrack::cli

namespace swarmtrack::cli {

/// A seed given with `flag`: a decimal integer in [0, 2^64 - 1], nothing
/// else (no sign, no spaces); config::ConfigError naming the flag otherwise.
std::uint64_t parseSeed(const std::string& text, const std::string& flag);
std::optional<std::uint64_t> parseSeedOption(const std::optional<std::string>& text, const std::string& flag);
/// `out` (given with `flag`) can be an output folder: it is one, or it can be
/// made in a folder we may write in. Checked before a run starts, so a bad
/// --out costs nothing and writes nothing. config::ConfigError otherwise.
void checkOutputFolder(const std::string& out, const std::string& flag);
/// checkOutputFolder, then makes the folder.
void createOutputFolder(const std::string& out, const std::string& flag);

}  // namespace swarmtrack::cli
