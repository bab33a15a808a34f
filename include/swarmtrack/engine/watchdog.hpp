#pragma once
// The numerical watchdog (docs/reliability.md): after every step of a run,
// each state (UAV, target and jammer positions, powers, energies, measured
// interference) and each metric of the step must be finite. The first NaN or
// infinity stops the run with a NumericalFault naming the step, the quantity
// and the UAV; the fault carries the run up to the step before, summarized,
// which the CLI writes (summary.json then says "status": "failed").

#include "swarmtrack/engine/engine.hpp"

#include <memory>
#include <stdexcept>
#include <string>

namespace swarmtrack {

class NumericalFault : public std::runtime_error {
 public:
  /// `uav` < 0: a swarm-wide metric (or a target's quantity: see the message).
  NumericalFault(int step, const std::string& quantity, int uav, double value);
  int step;
  std::string quantity;
  int uav;
  std::shared_ptr<const RunResult> partial;  ///< the steps before this one, summarized
};

}  // namespace swarmtrack
