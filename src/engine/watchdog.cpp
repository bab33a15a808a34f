#include "watchdog.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <span>

namespace swarmtrack {

namespace {

std::string describe(int step, const std::string& quantity, int uav, double value) {
  std::string text = "numerical watchdog: step " + std::to_string(step) + ": " + quantity;
  if (uav >= 0) text += " of UAV " + std::to_string(uav);
  return text + " is " + (std::isnan(value) ? "NaN" : value > 0 ? "+inf" : "-inf") + "; the run stopped there";
}

}  // namespace

NumericalFault::NumericalFault(int step_, const std::string& quantity_, int uav_, double value)
    : std::runtime_error(describe(step_, quantity_, uav_, value)), step(step_), quantity(quantity_), uav(uav_) {}

namespace engine_detail {

namespace {

// The first non-finite entry of `values` (row-major rows of `width`), as the UAV (row) it belongs to.
void checkValues(std::span<const double> values, int width, int step, const char* quantity, bool perUav) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      const int row = static_cast<int>(i / static_cast<std::size_t>(width));
      throw NumericalFault(step, perUav ? quantity : std::string(quantity) + " (row " + std::to_string(row) + ")",
                           perUav ? row : -1, values[i]);
    }
  }
}

void checkPoints(const Points& points, int step, const char* quantity, bool perUav) {
  for (Eigen::Index r = 0; r < points.rows(); ++r) {
    for (Eigen::Index c = 0; c < points.cols(); ++c) {
      const double v = points(r, c);
      if (!std::isfinite(v)) {
        throw NumericalFault(step, perUav ? quantity : std::string(quantity) + " " + std::to_string(r),
                             perUav ? static_cast<int>(r) : -1, v);
      }
    }
  }
}

}  // namespace

void checkFinite(const RunState& s, const StepRecord& r) {
  const int step = r.step;
  checkPoints(s.world.uavs, step, "position", true);
  checkPoints(s.world.targets, step, "position of target", false);
  checkPoints(s.world.jammers, step, "position of jammer", false);
  checkValues(s.power, 1, step, "power", true);
  checkValues(s.interferenceUav, 1, step, "measured interference I^U", true);
  checkValues(s.jamming, 1, step, "measured jamming I^J", true);
  if (s.energy) checkValues(s.energy->energies(), 1, step, "energy", true);
  const std::pair<const char*, double> metrics[] = {
      {"mean interference", r.channel.meanInterference},
      {"mean linear SINR", r.channel.meanSinrLinear},
      {"mean power", r.meanPower},
      {"mean energy", r.meanEnergy},
      {"mean distance to the target", r.meanTargetDistance},
      {"k_rep", r.kRep},
      {"k_jam", r.kJam},
  };
  for (const auto& [name, value] : metrics) {
    if (!std::isfinite(value)) throw NumericalFault(step, name, -1, value);
  }
}

void injectFault(RunState& state) {
  static const int faultStep = [] {
    const char* text = std::getenv("SWARMTRACK_INJECT_NAN");
    return text != nullptr ? std::atoi(text) : -1;
  }();
  if (state.step == faultStep && !state.power.empty()) state.power[0] = std::numeric_limits<double>::quiet_NaN();
}

}  // namespace engine_detail
}  // namespace swarmtrack
