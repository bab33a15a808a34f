// `--set key=value`, shared by run, sweep, scenario and config.
#include "commands.hpp"

namespace swarmtrack::cli {

void addSetOption(CLI::App* command, std::vector<std::string>& texts) {
  command
      ->add_option("--set", texts,
                   "override a config field, checked like the file: --set planning.k_att=2 (repeatable, "
                   "applied in order after the file)")
      ->allow_extra_args(false);
}

std::vector<config::Override> parseOverrides(const std::vector<std::string>& texts) {
  std::vector<config::Override> overrides;
  overrides.reserve(texts.size());
  for (const auto& text : texts) overrides.push_back(config::parseOverride(text, "--set"));
  return overrides;
}

}  // namespace swarmtrack::cli
