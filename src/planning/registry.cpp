// makePlanner: the variants by config name. A new variant is one file plus
// one line here; no existing variant changes.
#include "swarmtrack/planning/planner.hpp"
#include "variants.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarmtrack {

namespace {

struct Entry {
  PlannerInfo info;
  std::unique_ptr<Planner> (*make)(const config::PlanningConfig&);
};

constexpr std::array kEntries{
    Entry{{"traditional", "Khatib APF: no goal factor, no escape, no jitter rule (Fig. 13 baseline)"},
          &planning::makeTraditionalPlanner},
    Entry{{"sct", "singular-case-tolerant APF without jammer terms (the paper's baselines)"},
          &planning::makeSctPlanner},
    Entry{{"jssct", "JSSCT-APF (eqs. 7-16): jammer terms, jitter rule, balance-point escape"},
          &planning::makeJssctPlanner},
    Entry{{"rrt", "OMPL RRT, planned once per UAV in a static scene, flown at step L"}, &planning::makeRrtPlanner},
    Entry{{"rrt_connect", "OMPL RRTConnect, planned once per UAV in a static scene, flown at step L"},
          &planning::makeRrtConnectPlanner},
};

constexpr std::array<PlannerInfo, kEntries.size()> catalog() {
  std::array<PlannerInfo, kEntries.size()> infos{};
  for (std::size_t k = 0; k < kEntries.size(); ++k) infos[k] = kEntries[k].info;
  return infos;
}
constexpr auto kCatalog = catalog();

}  // namespace

std::unique_ptr<Planner> makePlanner(const config::PlanningConfig& config) {
  for (const Entry& entry : kEntries) {
    if (entry.info.name == config.planner) return entry.make(config);
  }
  throw std::invalid_argument("planning.planner: unknown planner '" + config.planner + "'");
}

std::span<const PlannerInfo> plannerCatalog() { return kCatalog; }

std::span<const std::string_view> plannerNames() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> out;
    for (const PlannerInfo& info : kCatalog) out.push_back(info.name);
    return out;
  }();
  return names;
}

}  // namespace swarmtrack
