// `repro study`: the design (factors and cells), running it with the sweep
// machinery, and the rule that picks the two-factor grid.
#include "study.hpp"

#include "process.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

namespace swarmtrack::experiments::study {

namespace {

const char* const kApproaches[] = {"dynamic", "coop06", "fpc", "uniform"};
constexpr std::size_t kApproachCount = std::size(kApproaches);

Level level(std::string name, std::function<void(config::ScenarioConfig&)> apply) {
  return {std::move(name), std::move(apply)};
}

Factor density() {
  Factor f{"density", {}, 1};
  for (double x : {0.5, 1.0, 2.0, 4.0}) {
    f.levels.push_back(
        level("sigma_x" + formatSignificant(x, 2), [x](config::ScenarioConfig& c) { c.world.deployment.sigma *= x; }));
  }
  return f;
}

Factor channelPlan() {
  Factor f{"channel", {}, 0};
  f.levels.push_back(level("shared", [](config::ScenarioConfig& c) { c.channel.plan = config::ChannelPlan::kShared; }));
  f.levels.push_back(
      level("per_subswarm", [](config::ScenarioConfig& c) { c.channel.plan = config::ChannelPlan::kPerSubswarm; }));
  for (int k : {2, 5, 10}) {
    f.levels.push_back(level("k" + std::to_string(k), [k](config::ScenarioConfig& c) {
      c.channel.plan = config::ChannelPlan::kKChannels;
      c.channel.channels = k;
    }));
  }
  return f;
}

Factor jammerPower() {
  Factor f{"jammer_power", {}, 0};
  for (double x : {1.0, 10.0, 100.0, 1000.0}) {
    f.levels.push_back(
        level("x" + formatNumber(x, 0), [x](config::ScenarioConfig& c) { c.channel.jammer_power *= x; }));
  }
  return f;
}

// The default direction (left 6, up 3) scaled to each distance, as fig10-11.
Factor jammerOffset() {
  Factor f{"jammer_offset", {}, 1};
  const double defaultLength = std::hypot(6.0, 3.0);
  for (double offset : {3.0, 6.0, 12.0}) {
    const double scale = offset == 6.0 ? 1.0 : offset / defaultLength;  // "6": the paper's (6, 3)
    f.levels.push_back(level(formatNumber(offset, 0) + "m", [scale](config::ScenarioConfig& c) {
      c.world.jammer.offset_left *= scale;
      c.world.jammer.offset_up *= scale;
    }));
  }
  return f;
}

Factor targetMotion() {
  Factor f{"target_motion", {}, 0};
  // from_file needs a file of waypoints: not a cell of the design.
  for (const char* name : {"radial", "crossing", "random_waypoint", "evasive", "circle"}) {
    f.levels.push_back(
        level(name, [motion = std::string(name)](config::ScenarioConfig& c) { c.world.target.motion = motion; }));
  }
  return f;
}

Factor jammerMotion() {
  Factor f{"jammer_motion", {}, 0};
  for (std::string_view name : jammerMotionNames()) {
    f.levels.push_back(level(std::string(name), [motion = std::string(name)](config::ScenarioConfig& c) {
      c.world.jammer.motion = motion;
    }));
  }
  return f;
}

Factor information() {
  Factor f{"info", {}, 0};
  for (const auto& info : config::kTargetInfoNames) {
    f.levels.push_back(
        level(std::string(info.name), [value = info.value](config::ScenarioConfig& c) { c.engine.info = value; }));
  }
  return f;
}

Factor swarmSize() {
  Factor f{"uavs", {}, 0};
  for (int n : {100, 400}) {
    f.levels.push_back(level("n" + std::to_string(n), [n](config::ScenarioConfig& c) { c.world.uavs = n; }));
  }
  return f;
}

Factor representativeGain() {
  Factor f{"representative_gain", {}, 0};
  for (const auto& gain : config::kRepresentativeGainNames) {
    f.levels.push_back(level(std::string(gain.name),
                             [value = gain.value](config::ScenarioConfig& c) { c.power.representative_gain = value; }));
  }
  return f;
}

}  // namespace

std::vector<Factor> factors() {
  return {density(),      channelPlan(), jammerPower(), jammerOffset(),      targetMotion(),
          jammerMotion(), information(), swarmSize(),   representativeGain()};
}

namespace {

// "paper", or the changed (factor=level) pairs joined by ','.
std::string cellName(const std::vector<Factor>& design, std::vector<std::pair<std::size_t, std::size_t>> set) {
  std::sort(set.begin(), set.end());  // design order, whatever order the grid names them in
  std::string name;
  for (const auto& [f, l] : set) {
    if (l == design[f].paper) continue;
    name += (name.empty() ? "" : ",") + design[f].name + "=" + design[f].levels[l].name;
  }
  return name.empty() ? "paper" : name;
}

std::vector<Cell> oneFactorCells(const std::vector<Factor>& design, const std::string& only) {
  std::set<std::string> wanted;
  std::stringstream list(only);
  for (std::string item; std::getline(list, item, ',');) {
    if (!item.empty()) wanted.insert(item);
  }
  const bool all = wanted.empty();
  std::set<std::string> missing = wanted;
  missing.erase("paper");  // always run
  std::vector<Cell> cells{{"paper", {}}};
  for (std::size_t f = 0; f < design.size(); ++f) {
    for (std::size_t l = 0; l < design[f].levels.size(); ++l) {
      if (l == design[f].paper) continue;
      Cell cell{cellName(design, {{f, l}}), {{f, l}}};
      if (all || wanted.count(cell.name) > 0) cells.push_back(cell);
      missing.erase(cell.name);
    }
  }
  if (!missing.empty()) throw config::ConfigError("--cells = " + *missing.begin() + ": no such cell of the study");
  return cells;
}

Metric metricOf(const SweepResult& runs, std::size_t firstGroup, double (*value)(const RunSummary&)) {
  Metric m;
  m.n = static_cast<int>(runs.summaries[firstGroup].size());
  for (std::size_t a = 0; a < kApproachCount; ++a) {
    const auto& group = runs.summaries[firstGroup + a];
    double sum = 0.0, squares = 0.0;
    for (const RunSummary& s : group) sum += value(s);
    const double mean = sum / static_cast<double>(group.size());
    for (const RunSummary& s : group) squares += (value(s) - mean) * (value(s) - mean);
    m.mean.push_back(mean);
    m.sd.push_back(group.size() > 1 ? std::sqrt(squares / static_cast<double>(group.size() - 1)) : 0.0);
  }
  return m;
}

std::vector<CellResult> runCells(const std::string& label, const std::vector<Factor>& design,
                                 const std::vector<Cell>& cells, const Options& options, int seeds,
                                 const std::filesystem::path& out) {
  std::vector<config::ScenarioConfig> approaches;
  for (const char* approach : kApproaches) approaches.push_back(loadRepositoryScenario(approach));
  std::vector<config::ScenarioConfig> scenarios;
  for (const Cell& cell : cells) {
    for (std::size_t a = 0; a < kApproachCount; ++a) {
      config::ScenarioConfig scenario = approaches[a];
      for (const auto& [f, l] : cell.set) design[f].levels[l].apply(scenario);
      scenario.name = cell.name + "." + kApproaches[a];
      std::replace(scenario.name.begin(), scenario.name.end(), ',', '.');  // a folder name: [A-Za-z0-9._-]
      std::replace(scenario.name.begin(), scenario.name.end(), '=', '-');
      if (options.common.quick) scenario.time.max_steps = 400;
      scenarios.push_back(scenario);
    }
  }
  const SweepResult runs = runSweepWithProgress("study " + label, scenarios, seedRange(options.common.seed, seeds), out,
                                                options.common.threads);
  std::vector<CellResult> results;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const std::size_t g = c * kApproachCount;
    results.push_back({cells[c], metricOf(runs, g, [](const RunSummary& s) { return double(s.completionStep); }),
                       metricOf(runs, g, [](const RunSummary& s) { return s.averageSwitches; }),
                       metricOf(runs, g, [](const RunSummary& s) { return s.meanInterference; }),
                       metricOf(runs, g, [](const RunSummary& s) { return s.meanSinrDb; })});
  }
  return results;
}

// Rule: a factor's score is the number of (claim, non-paper level) pairs
// whose verdict differs from the paper's point; the two highest scores win,
// ties in design order; a factor with one level run cannot be chosen.
std::pair<std::vector<std::size_t>, std::string> chooseGridFactors(const std::vector<Factor>& design,
                                                                   const std::vector<CellResult>& ofat) {
  const auto verdicts = judgeCells(ofat);
  std::vector<int> score(design.size(), 0);
  std::vector<int> levels(design.size(), 1);
  for (std::size_t c = 1; c < ofat.size(); ++c) {
    const std::size_t f = ofat[c].cell.set.front().first;
    ++levels[f];
    for (std::size_t k = 0; k < verdicts.size(); ++k) score[f] += verdicts[k][c].verdict != verdicts[k][0].verdict;
  }
  std::vector<std::size_t> order;
  for (std::size_t f = 0; f < design.size(); ++f) {
    if (levels[f] > 1) order.push_back(f);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return score[a] > score[b]; });
  std::string rule =
      "the two factors whose non-paper levels changed the most claim verdicts from the paper's point (ties in "
      "design order); scores:";
  for (std::size_t f : order) rule += " " + design[f].name + " " + std::to_string(score[f]) + ",";
  if (!order.empty()) rule.pop_back();
  if (order.size() > 2) order.resize(2);
  return {order, rule};
}

}  // namespace

Result compute(const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  Result result;
  result.options = options;
  result.seeds = options.common.runs > 0 ? options.common.runs : 30;
  const std::vector<Factor> design = factors();
  const std::filesystem::path out(options.common.out);
  result.ofat = runCells("one factor at a time", design, oneFactorCells(design, options.cells), options, result.seeds,
                         out / "one_factor");
  auto [chosen, rule] = chooseGridFactors(design, result.ofat);
  result.gridRule = rule;
  if (!options.noGrid && chosen.size() == 2) {
    // The levels each chosen factor was run at, the paper's first.
    std::vector<std::vector<std::size_t>> levels(2);
    for (std::size_t k = 0; k < 2; ++k) {
      levels[k].push_back(design[chosen[k]].paper);
      for (const CellResult& c : result.ofat) {
        if (!c.cell.set.empty() && c.cell.set.front().first == chosen[k])
          levels[k].push_back(c.cell.set.front().second);
      }
      result.gridFactors.push_back(design[chosen[k]].name);
    }
    std::vector<Cell> grid;
    for (std::size_t a : levels[0]) {
      for (std::size_t b : levels[1]) {
        const std::vector<std::pair<std::size_t, std::size_t>> set{{chosen[0], a}, {chosen[1], b}};
        grid.push_back({cellName(design, set), set});
      }
    }
    result.gridColumns = levels[1].size();
    result.grid = runCells("two-factor grid", design, grid, options, result.seeds, out / "grid");
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string commit =
      runCommand("git -C " + shellQuote(SWARMTRACK_SOURCE_DIR) + " rev-parse --short HEAD 2>/dev/null").output;
  while (!commit.empty() && (commit.back() == '\n' || commit.back() == ' ')) commit.pop_back();
  result.commit = commit.empty() ? "unknown" : commit;
  return result;
}

namespace {

void run(const Options& options) {
  const Result result = compute(options);
  write(result, options.common.out);
  plot("plot_study.py", {options.common.out});
  std::cout << markdown(result);
}

}  // namespace

Target target() {
  return {"study", "Where each claim holds: one factor at a time around the paper's point, then a two-factor grid",
          [](CLI::App& command) {
            auto options = std::make_shared<Options>();
            addCommonOptions(command, options->common, "results/study");
            command.add_option("--cells", options->cells,
                               "comma-separated one-factor cells to run, e.g. density=sigma_x2 (default: all)");
            command.add_flag("--no-grid", options->noGrid, "skip the two-factor grid");
            return Run([options] { run(*options); });
          }};
}

}  // namespace swarmtrack::experiments::study
