// `swarmtrack scenario FILE --seed S --out DIR`: the generated initial world
// and one channel snapshot, as JSON and CSV.
#include "commands.hpp"

#include "swarmtrack/channel/channel.hpp"
#include "swarmtrack/channel/mean_field.hpp"
#include "swarmtrack/core/streams.hpp"
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/engine/scenario_config.hpp"
#include "swarmtrack/io/snapshot.hpp"
#include "swarmtrack/world/world.hpp"

#include <iostream>

namespace swarmtrack::cli {

namespace {

int runScenario(const std::string& file, const std::vector<std::string>& sets, std::optional<std::uint64_t> seedOption,
                const std::string& out) {
  const Scenario scenario(config::loadScenario(file, parseOverrides(sets)));
  const std::uint64_t seed = seedOption.value_or(scenario.config.seed);
  checkOutputFolder(out, "--out");
  const WorldState state = makeInitialState(scenario, seed, 0);

  // Snapshot at the uniform power min(p_max, e0/T), everyone on one label
  // (sub-swarm labels come from association, which the snapshot does not run).
  ChannelParams params = ChannelParams::fromConfig(scenario.config.channel);
  params.meanRepresentative = scenario.config.power.representative_gain == config::RepresentativeGain::kMean;
  const auto n = static_cast<std::size_t>(state.uavs.rows());
  const double power = std::min(params.pMax, scenario.config.power.energy_max / scenario.config.time.slot_duration);
  const std::vector<double> powers(n, power);
  const std::vector<int> channel(n, 0);
  ChannelModel model(params);
  LinkState links;
  Rng fadingRng = Rng::stream(seed, 0, streams::kFading);
  model.evaluate(state.uavs, state.jammers, powers, channel, fadingRng, links);
  const SwarmMetrics metrics = summarize(links, params.sinrThreshold);
  const MeanFieldGains exact = exactMeanGains(state.uavs, state.jammers, links.receiver, channel, -1, params);
  Rng probeRng = Rng::stream(seed, 0, streams::kProbes);
  const MeanGainEstimate estimate = estimateMeanGains(
      state.uavs, state.jammers, links.receiver, channel, -1, params, scenario.config.channel.probe_power_1,
      scenario.config.channel.probe_power_2, scenario.config.channel.probes, probeRng);

  const std::filesystem::path directory(out);
  nlohmann::json world = io::worldToJson(scenario.obstacles, state);
  world["scenario"] = scenario.config.name;
  world["seed"] = seed;
  world["run"] = 0;
  io::writeJson(directory / "world.json", world);
  io::writeWorldCsv(directory, scenario.obstacles, state);
  io::writeJson(directory / "shapes.json", io::shapesToJson(scenario.obstacles));
  io::linksTable(links).write(directory / "links.csv");
  nlohmann::json snapshot = {{"scenario", scenario.config.name},
                             {"seed", seed},
                             {"power_w", power},
                             {"fading", config::nameOf(scenario.config.channel.fading, config::kFadingNames)},
                             {"metrics", io::metricsToJson(metrics)},
                             {"mean_gains_exact", io::meanGainsToJson(exact)},
                             {"mean_gains_estimate", io::estimateToJson(estimate)}};
  io::writeJson(directory / "channel.json", snapshot);
  io::writeFileAtomically(directory / "config.yaml", config::toYaml(scenario.config));

  std::cout << "scenario '" << scenario.config.name << "' seed " << seed << ": " << n << " UAVs, "
            << state.targets.rows() << " targets, " << scenario.obstacles.size() << " obstacles\n"
            << "  mean interference " << metrics.meanInterferenceDbm << " dBm, mean SINR " << metrics.meanSinrDb
            << " dB, outage " << metrics.outageFraction << ", kappa " << exact.kappa << "\n"
            << "  wrote world.json, channel.json, config.yaml, uavs.csv, targets.csv, jammers.csv, obstacles.csv, "
               "shapes.json, links.csv to "
            << directory.string() << "\n";
  return kExitOk;
}

}  // namespace

void addScenarioCommand(CLI::App& app, Invocation& invocation) {
  auto* command = app.add_subcommand("scenario", "Write a scenario's initial world and one channel snapshot");
  auto file = std::make_shared<std::string>();
  auto seed = std::make_shared<std::optional<std::string>>();
  auto out = std::make_shared<std::string>();
  auto sets = std::make_shared<std::vector<std::string>>();
  command->add_option("file", *file, "scenario YAML file")->required();
  addSetOption(command, *sets);
  command->add_option("--seed", *seed, "seed (default: the file's seed)");
  command->add_option("--out", *out, "output directory")->required();
  command->callback([&invocation, file, sets, seed, out] {
    invocation.run = [file, sets, seed, out] {
      return runScenario(*file, *sets, parseSeedOption(*seed, "--seed"), *out);
    };
  });
}

}  // namespace swarmtrack::cli
