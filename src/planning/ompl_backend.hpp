#pragma once
// The OMPL side of the sampling planners: state space, validity checker,
// seeded sampler, termination, solution. Only the .cpp files of the sampling
// variants include this (OMPL is a private dependency of the library).
#ifdef SWARMTRACK_HAVE_OMPL

#include "sampling_planner.hpp"

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include <cstdint>
#include <functional>

namespace swarmtrack::planning {

/// Builds the OMPL planner for a search; `seed` must seed every RNG the planner owns.
using OmplPlannerFactory =
    std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&, std::uint32_t seed)>;

/// Solves one SamplingProblem with the planner `factory` builds.
SamplingResult solveWithOmpl(const SamplingProblem& problem, const OmplPlannerFactory& factory);

}  // namespace swarmtrack::planning

#endif
