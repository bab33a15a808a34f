#pragma once
// Factories of the planner variants, one per file, collected by registry.cpp.
// Internal to the library.

#include "swarmtrack/planning/planner.hpp"

#include <memory>

namespace swarmtrack::planning {

std::unique_ptr<Planner> makeTraditionalPlanner(const config::PlanningConfig& config);  // traditional.cpp
std::unique_ptr<Planner> makeSctPlanner(const config::PlanningConfig& config);          // sct.cpp
std::unique_ptr<Planner> makeJssctPlanner(const config::PlanningConfig& config);        // jssct.cpp
std::unique_ptr<Planner> makeRrtPlanner(const config::PlanningConfig& config);          // rrt.cpp
std::unique_ptr<Planner> makeRrtConnectPlanner(const config::PlanningConfig& config);   // rrt_connect.cpp

}  // namespace swarmtrack::planning
