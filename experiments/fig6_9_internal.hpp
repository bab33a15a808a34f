#pragma once
// F6-9: what its files share beyond fig6_9.hpp.

#include "fig6_9.hpp"

#include <string>
#include <vector>

namespace swarmtrack::experiments::fig6_9 {

/// The paper slot (engine or held, as `result` says) and the jammed slot;
/// `result` has everything but its slots (fig6_9_slots.cpp).
std::vector<SlotSetup> setUpSlots(const Result& result);

/// note.md (fig6_9_note.cpp).
std::string noteMarkdown(const Result& result, const std::vector<SlotVerdicts>& verdicts);

}  // namespace swarmtrack::experiments::fig6_9
