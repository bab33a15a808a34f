#pragma once
// One run of the engine, a step at a time. `Engine::run` loops over a
// Simulation to the end; the Python module (python/bindings) steps one, looks
// at its state between steps and may impose one step's powers or moves. Both
// go through the same code, so a run stepped to the end gives the same
// RunResult as `Engine::run` with the same options.

#include "swarmtrack/engine/engine.hpp"

#include <chrono>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace swarmtrack {

/// Decisions a caller imposes on one step in place of the algorithms'.
struct StepOverride {
  /// p_i for the step, W, one per UAV (used as given: no clipping).
  std::optional<std::vector<double>> powers;
  /// The UAVs' positions after the step's move (N x 3), in place of the
  /// planner's and the safety layer's; the rest of the slot is planned live.
  std::optional<Points> moves;
};

class Simulation {
 public:
  /// Starts run `options.run` of `options.seed`: the initial association,
  /// energies and first jamming measurement (the state at step 0). `engine`
  /// must outlive the simulation.
  Simulation(const Engine& engine, RunOptions options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Every UAV reached its target or max_steps is reached.
  [[nodiscard]] bool done() const;
  /// Runs one step (beginning a slot first when none is open: predict and
  /// plan power). False, and nothing done, when the run is done.
  bool step(const StepOverride& override = {});
  /// Steps until the open slot ends (a whole slot when none is open); the steps run.
  int runSlot();
  /// Steps until done, or at most `maxSteps` steps when not negative; the steps run.
  int run(int maxSteps = -1);

  /// The summary of the steps so far (at the end: the run's, as summary.json).
  [[nodiscard]] RunSummary summary() const;
  /// The records so far; `summary` is filled by summary() and finish().
  [[nodiscard]] const RunResult& result() const;
  /// Runs to the end and hands over the result.
  [[nodiscard]] RunResult finish();

  // The state after the last step (step 0: the initial state). Each reference
  // stays valid and keeps its storage until the next step.
  [[nodiscard]] const WorldState& world() const;
  [[nodiscard]] std::span<const int> association() const;         ///< target per UAV
  [[nodiscard]] std::span<const Index> receivers() const;         ///< receiver per UAV (-1: none)
  [[nodiscard]] std::span<const double> powers() const;           ///< p_i of the last step, W
  [[nodiscard]] std::span<const double> sinr() const;             ///< linear SINR per link
  [[nodiscard]] std::span<const double> interferenceUav() const;  ///< I^U per link, W
  [[nodiscard]] std::span<const double> jamming() const;          ///< I^J per link, W
  [[nodiscard]] std::span<const double> energies() const;         ///< J
  [[nodiscard]] PlannerGains gains() const;                       ///< k_rep, k_jam in force
  [[nodiscard]] int stepIndex() const;                            ///< steps done
  [[nodiscard]] int slotIndex() const;                            ///< the open (or next) slot
  /// The open slot's power reports, one per channel (between slots: the last slot's).
  [[nodiscard]] std::span<const SlotRecord> slotReports() const;
  [[nodiscard]] const Engine& engine() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmtrack
