// `swarmtrack list`: every algorithm variant by family, with the config line that selects it.
#include "commands.hpp"

#include "swarmtrack/association/clusterer.hpp"
#include "swarmtrack/planning/planner.hpp"
#include "swarmtrack/power/power_policy.hpp"
#include "swarmtrack/world/motion.hpp"

#include <cstdio>

namespace swarmtrack::cli {

namespace {

template <class Catalog>
void printFamily(const char* title, const char* field, const Catalog& catalog) {
  std::printf("%s (%s):\n", title, field);
  for (const auto& entry : catalog) {
    std::printf("  %-12.*s %.*s\n", static_cast<int>(entry.name.size()), entry.name.data(),
                static_cast<int>(entry.description.size()), entry.description.data());
  }
}

}  // namespace

void addListCommand(CLI::App& app, Invocation& invocation) {
  auto* command = app.add_subcommand("list", "List the algorithm variants of each family");
  command->callback([&invocation] {
    invocation.run = [] {
      printFamily("clusterers", "association.clusterer", clustererRegistry().entries());
      printFamily("planners", "planning.planner", plannerRegistry().entries());
      printFamily("power policies", "power.policy", powerPolicyRegistry().entries());
      printFamily("target motions", "world.target.motion", targetMotionRegistry().entries());
      printFamily("jammer motions", "world.jammer.motion", jammerMotionRegistry().entries());
      return kExitOk;
    };
  });
}

}  // namespace swarmtrack::cli
