// libFuzzer target: CLI argv -> parsed command.
// The input is split at newlines into at most 24 arguments and parsed by the
// CLI's own command tree (every subcommand and flag as in apps/main.cpp,
// but `repro`, whose subcommands are the experiment drivers);
// each argument also goes through the flag parsers that read text (seeds,
// seed ranges, --set, --grid). The parsed command is not run (a run
// would write files); its bad input must be a CLI11 parse error or a
// config::ConfigError, nothing else.
#include "commands.hpp"

#include "swarmtrack/engine/sweep.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace {

std::vector<std::string> splitArguments(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> arguments{"swarmtrack"};
  std::string current;
  for (std::size_t i = 0; i < size && arguments.size() < 25; ++i) {
    if (data[i] == '\n') {
      arguments.push_back(current);
      current.clear();
    } else {
      current.push_back(static_cast<char>(data[i]));
    }
  }
  if (!current.empty() && arguments.size() < 25) arguments.push_back(current);
  return arguments;
}

template <class F>
void expectOnlyConfigErrors(F&& parse) {
  try {
    parse();
  } catch (const swarmtrack::config::ConfigError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmtrack;
  const std::vector<std::string> arguments = splitArguments(data, size);
  CLI::App app{"swarmtrack"};
  cli::Invocation invocation;
  cli::addInputCommands(app, invocation);
  std::vector<const char*> argv;
  for (const auto& argument : arguments) argv.push_back(argument.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError&) {
  }
  for (std::size_t i = 1; i < arguments.size(); ++i) {
    const std::string& text = arguments[i];
    expectOnlyConfigErrors([&] { (void)cli::parseSeed(text, "--seed"); });
    expectOnlyConfigErrors([&] { (void)cli::parseSeedRange(text); });
    expectOnlyConfigErrors([&] { (void)config::parseOverride(text, "--set"); });
    expectOnlyConfigErrors([&] { (void)parseGridAxis(text); });
  }
  return 0;
}
