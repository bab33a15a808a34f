// One run a step at a time (simulation.hpp): the state, streams and records
// of a run, and the open slot.
#include "swarmtrack/engine/simulation.hpp"

#include "prediction_cache.hpp"
#include "run_state.hpp"
#include "slot_runner.hpp"

#include "swarmtrack/engine/memory.hpp"
#include "swarmtrack/engine/watchdog.hpp"

namespace swarmtrack {

using engine_detail::EngineSettings;
using engine_detail::RunContext;
using engine_detail::RunStreams;
using engine_detail::SlotRunner;

struct Simulation::Impl {
  Impl(const Engine& e, RunOptions o)
      : engine(e),
        options(std::move(o)),
        settings(EngineSettings::from(e.scenario())),
        streams(options.seed, options.run),
        cache(*e.planner_, settings.safety, settings.subslots, settings.predictionStride, options.reusePrediction),
        context{settings, e.scenario(), *e.clusterer_, *e.planner_, options,
                streams,  state,        cache,         result,      e.variants_.get()} {}

  const Engine& engine;
  std::chrono::steady_clock::time_point wallStart = std::chrono::steady_clock::now();
  RunOptions options;
  EngineSettings settings;
  RunStreams streams;
  engine_detail::RunState state;
  engine_detail::PredictionCache cache;
  RunResult result;
  RunContext context;
  std::optional<SlotRunner> slot;  ///< the open slot
  int slotIndex = 0;
};

Simulation::Simulation(const Engine& engine, RunOptions options) {
  checkRunMemory(engine.scenario().config);  // before the run allocates anything
  impl_ = std::make_unique<Impl>(engine, std::move(options));
  impl_->result.summary.scenario = engine.scenario().config.name;
  impl_->result.summary.seed = impl_->options.seed;
  impl_->result.safetyLayer = impl_->settings.safety.has_value();
  engine_detail::ScopedSeconds timer(impl_->result.phases.start);
  engine_detail::startRun(impl_->context);
}

Simulation::~Simulation() = default;

bool Simulation::done() const { return impl_->state.step >= impl_->settings.maxSteps || impl_->state.completed; }

bool Simulation::step(const StepOverride& override) {
  Impl& m = *impl_;
  if (done()) return false;
  if (!m.slot) {
    m.slot.emplace(m.context, m.slotIndex);
    m.slot->begin();
  }
  {
    // cleared on the way out, also when a user variant throws
    const std::unique_ptr<const StepOverride*, void (*)(const StepOverride**)> clear(
        &m.state.stepOverride, [](const StepOverride** p) { *p = nullptr; });
    m.state.stepOverride = &override;
    m.slot->next();
  }
  if (m.slot->over()) {
    m.slot->end();
    m.slot.reset();
    ++m.slotIndex;
  }
  return true;
}

int Simulation::runSlot() {
  int steps = 0;
  do {
    if (!step()) break;
    ++steps;
  } while (impl_->slot);
  return steps;
}

int Simulation::run(int maxSteps) {
  int steps = 0;
  while ((maxSteps < 0 || steps < maxSteps) && step()) ++steps;
  return steps;
}

RunSummary Simulation::summary() const {
  RunResult& result = impl_->result;
  engine_detail::summarize(impl_->state, impl_->settings.maxSteps, impl_->settings.uavs, result);
  result.summary.wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - impl_->wallStart).count();
  return result.summary;
}

const RunResult& Simulation::result() const { return impl_->result; }

RunResult Simulation::finish() {
  try {
    run();
  } catch (NumericalFault& fault) {  // the run up to the step before goes with the fault
    (void)summary();
    fault.partial = std::make_shared<RunResult>(std::move(impl_->result));
    throw;
  }
  (void)summary();
  return std::move(impl_->result);
}

const WorldState& Simulation::world() const { return impl_->state.world; }
std::span<const int> Simulation::association() const { return impl_->state.association.targetOfUav; }
std::span<const Index> Simulation::receivers() const { return impl_->state.links.receiver; }
std::span<const double> Simulation::powers() const { return impl_->state.power; }
std::span<const double> Simulation::sinr() const { return impl_->state.links.sinr; }
std::span<const double> Simulation::interferenceUav() const { return impl_->state.interferenceUav; }
std::span<const double> Simulation::jamming() const { return impl_->state.jamming; }
std::span<const double> Simulation::energies() const { return impl_->state.energy->energies(); }
PlannerGains Simulation::gains() const { return impl_->state.gains; }
int Simulation::stepIndex() const { return impl_->state.step; }
int Simulation::slotIndex() const { return impl_->slotIndex; }
const Engine& Simulation::engine() const { return impl_->engine; }

std::span<const SlotRecord> Simulation::slotReports() const {
  if (impl_->slot) return impl_->slot->records();
  const std::vector<SlotRecord>& slots = impl_->result.slots;
  const auto channels = std::min(slots.size(), static_cast<std::size_t>(impl_->settings.channels));
  return std::span<const SlotRecord>(slots).last(channels);
}

}  // namespace swarmtrack
