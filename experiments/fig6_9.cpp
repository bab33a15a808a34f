// `swarmtrack repro fig6-9`: the options, and the order of the steps.
#include "fig6_9.hpp"

#include "process.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

namespace swarmtrack::experiments::fig6_9 {

namespace {

template <std::size_t K>
std::vector<std::string> namesOf(const std::array<config::Named<bool>, K>& table) {
  std::vector<std::string> names;
  for (const auto& entry : table) names.emplace_back(entry.name);
  return names;
}

void run(const Options& options) {
  const Result result = compute(options);
  for (const SlotResult& r : result.slots)
    std::cout << "slot " << r.setup.id << ": " << statsLine(r.solution.stats) << "\n";
  const std::vector<SlotVerdicts> verdicts = judge(result);
  const std::filesystem::path out(options.out);
  write(result, verdicts, out);
  std::cout << "wrote CSV, summary.json, note.md to " << out.string() << std::endl;
  if (!options.noPlot) plot("plot_fig6_9.py", {out.string()});
}

void addOptions(CLI::App& command, Options& options) {
  command.add_option("--out", options.out, "output directory")->capture_default_str();
  command.add_option("--seed", options.seed, "seed (default: the scenario's)");
  command.add_option("--scenario", options.scenario, "scenario file")->capture_default_str();
  command
      .add_option("--paper-slot", options.paperSlot,
                  "the paper slot: engine (a slot the engine solved, time-varying geometry) or held (the initial "
                  "deployment held over the slot)")
      ->check(CLI::IsMember(namesOf(kPaperSlotIsEngine)))
      ->capture_default_str();
  command.add_option("--slot", options.slot, "with --paper-slot engine: the 0-based slot of the run to take")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command
      .add_option("--density", options.density,
                  "initial density: uniform (the paper's U(0, e0]) or budgets (the empirical density of the slot's "
                  "energies: the UAVs' budgets under energy: per_slot)")
      ->check(CLI::IsMember(namesOf(kDensityIsUniform)))
      ->capture_default_str();
  command.add_flag("--no-plot", options.noPlot, "write data only");
}

}  // namespace

Target target() {
  return {"fig6-9", "Figs. 6-9: JA-MFG equilibrium (mean field, policy) on two slots", [](CLI::App& command) {
            auto options = std::make_shared<Options>();
            addOptions(command, *options);
            return Run([options] { run(*options); });
          }};
}

}  // namespace swarmtrack::experiments::fig6_9
