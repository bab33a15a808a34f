// `swarmtrack run FILE --seed S --out DIR`: one run of the engine.
#include "commands.hpp"

#include "swarmtrack/engine/engine.hpp"
#include "swarmtrack/engine/frames.hpp"
#include "swarmtrack/engine/memory.hpp"
#include "swarmtrack/engine/run_output.hpp"
#include "swarmtrack/engine/watchdog.hpp"
#include "swarmtrack/io/snapshot.hpp"

#include <cstdio>
#include <iostream>

namespace swarmtrack::cli {

namespace {

int runOnce(const std::string& file, const std::vector<std::string>& sets, std::optional<std::uint64_t> seedOption,
            const std::string& out, bool quiet, bool noTrajectories, int frameEvery,
            const std::shared_ptr<const UserVariants>& variants) {
  Scenario scenario(
      config::loadScenario(file, parseOverrides(sets), variants ? variants->choices() : config::ExtraChoices{}));
  const std::uint64_t seed = seedOption.value_or(scenario.config.seed);
  checkOutputFolder(out, "--out");
  const Engine engine(std::move(scenario), variants);
  RunOptions options;
  options.seed = seed;
  options.recordTrajectories = !noTrajectories;
  if (!quiet) {
    options.progress = [](int step, int maxSteps) {
      std::fprintf(stderr, "\rrun: step %d (max %d)", step, maxSteps);
      std::fflush(stderr);
    };
  }
  // `--frames`: replay frames for `swarmtrack view` (docs/viewer.md); off, the outputs are unchanged.
  std::optional<FrameRecorder> frames;
  if (frameEvery > 0) {
    frames.emplace(frameEvery);
    options.onStep = [&frames](const StepView& view) { frames->record(view); };
  }
  const std::filesystem::path directory(out);
  // The per-step files are written as the run goes (flat memory however many steps), published at the end.
  StreamedRun records(directory, engine.scenario().config.planning.safety == config::Safety::kProject);
  options.records = &records;
  RunResult result;
  try {
    result = engine.run(options);
  } catch (const NumericalFault& fault) {  // the steps before it are written, marked failed
    if (!quiet) std::fprintf(stderr, "\n");
    records.publish(*fault.partial, fault.what());
    io::writeFileAtomically(directory / "config.yaml", config::toYaml(engine.scenario().config));
    std::cerr << "error: " << fault.what() << "; the steps before it are in " << directory.string()
              << " (summary.json: \"status\": \"failed\")\n";
    return kExitFailure;
  }
  if (!quiet) std::fprintf(stderr, "\n");
  records.publish(result);
  if (frames) frames->write(directory, engine.scenario(), result.summary);
  io::writeFileAtomically(directory / "config.yaml", config::toYaml(engine.scenario().config));
  io::writeJson(directory / "shapes.json", io::shapesToJson(engine.scenario().obstacles));  // for the plots and viewer

  const auto& s = result.summary;
  const auto& cfg = engine.scenario().config;
  std::cout << "swarmtrack run: scenario '" << s.scenario << "', seed " << s.seed << "\n"
            << "  algorithms      " << cfg.association.clusterer << " + " << cfg.planning.planner << " + "
            << cfg.power.policy << (cfg.engine.adapt_gains ? " + gain adaptation" : "") << ", channel "
            << config::nameOf(cfg.channel.plan, config::kChannelPlanNames) << "\n"
            << "  completed       " << (s.completed ? "yes" : "no") << " at step " << s.completionStep << " ("
            << s.completionStep * cfg.time.stepDuration() << " s)\n"
            << "  switches/UAV    " << s.averageSwitches << " (" << s.reassociations << " re-associations)\n"
            << "  interference    " << s.meanInterferenceDbm << " dBm mean (" << s.meanInterference << " W)\n"
            << "  SINR            " << s.meanSinrDb << " dB mean; outage " << s.meanOutage * 100.0 << " %\n"
            << "  collisions      " << s.collisionsUavUav << " UAV-UAV, " << s.collisionsUavObstacle
            << " UAV-obstacle, " << s.collisionsUavJammer << " UAV-jammer (step-pairs)\n"
            << "  gains           k_rep " << s.finalKRep << ", k_jam " << s.finalKJam << " at the end\n"
            << "  wall time       " << s.wallSeconds << " s\n"
            << "  wrote           " << directory.string()
            << "/{summary.json, steps.csv, slots.csv, associations.csv, trajectories.csv, targets.csv, shapes.json"
            << (frames ? ", frames.bin, frames.json" : "") << "}\n";
  return kExitOk;
}

}  // namespace

void addRunCommand(CLI::App& app, Invocation& invocation) {
  auto* command = app.add_subcommand("run", "Run one scenario with the dynamic collaboration engine");
  auto file = std::make_shared<std::string>();
  auto seed = std::make_shared<std::optional<std::string>>();
  auto out = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  auto noTrajectories = std::make_shared<bool>(false);
  auto sets = std::make_shared<std::vector<std::string>>();
  auto recordFrames = std::make_shared<bool>(false);
  auto frameEvery = std::make_shared<int>(1);
  auto maxMemory = std::make_shared<std::string>();
  command->add_option("file", *file, "scenario YAML file")->required();
  addSetOption(command, *sets);
  command->add_option("--seed", *seed, "seed (default: the file's seed)");
  command->add_option("--out", *out, "output directory")->required();
  command->add_flag("--quiet", *quiet, "no progress line");
  command->add_flag("--no-trajectories", *noTrajectories, "do not record UAV trajectories");
  command->add_flag("--frames", *recordFrames,
                    "also write replay frames (frames.bin, frames.json) for `swarmtrack view`");
  command->add_option("--frame-every", *frameEvery, "with --frames: keep every N-th step (and the first and last)")
      ->check(CLI::PositiveNumber);
  command->add_option("--max-memory", *maxMemory,
                      "memory limit of the run's estimate (e.g. 8G; default: physical memory, RLIMIT_AS)");
  command->callback([&invocation, file, sets, seed, out, quiet, noTrajectories, recordFrames, frameEvery, maxMemory] {
    invocation.run = [=, variants = invocation.variants] {
      if (!maxMemory->empty()) setMemoryLimit(parseMemorySize(*maxMemory, "--max-memory"));
      return runOnce(*file, *sets, parseSeedOption(*seed, "--seed"), *out, *quiet, *noTrajectories,
                     *recordFrames ? *frameEvery : 0, variants);
    };
  });
}

}  // namespace swarmtrack::cli
