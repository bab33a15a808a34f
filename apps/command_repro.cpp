// `swarmtrack repro <target>`: regenerate one reproduction target (SPEC §7).
// The targets, their options and what they run come from experiments/.
#include "commands.hpp"
#include "target.hpp"

#include <memory>

namespace swarmtrack::cli {

namespace {

// A target's `--seed` is read as `run --seed` is (parseSeed: decimal, 0 to
// 2^64 - 1): CLI11's own conversion takes -1, 0x10 or an empty text. The
// error is kept and reported when the command runs, before it writes
// anything, as `--seed = TEXT: reason` (exit 2).
void readSeedStrictly(CLI::App& command, const std::shared_ptr<std::string>& error) {
  CLI::Option* seed = command.get_option_no_throw("--seed");
  if (seed == nullptr) return;
  seed->transform(CLI::Validator(
      [error](std::string& text) {
        try {
          text = std::to_string(parseSeed(text, "--seed"));
        } catch (const config::ConfigError& e) {
          *error = e.what();
          text = "0";
        }
        return std::string();
      },
      "SEED"));
}

}  // namespace

void addReproCommand(CLI::App& app, Invocation& invocation) {
  auto* repro = app.add_subcommand("repro", "Reproduce a table or figure of the paper (SPEC §7)");
  repro->require_subcommand(1);
  for (const experiments::Target& target : experiments::targets()) {
    auto* command = repro->add_subcommand(target.name, target.help);
    experiments::Run run = target.addOptions(*command);
    auto seedError = std::make_shared<std::string>();
    readSeedStrictly(*command, seedError);
    command->callback([&invocation, run, seedError] {
      invocation.run = [run, seedError] {
        if (!seedError->empty()) throw config::ConfigError(*seedError);
        run();
        return kExitOk;
      };
    });
  }
}

}  // namespace swarmtrack::cli
