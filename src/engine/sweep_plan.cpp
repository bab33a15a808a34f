// A sweep's run list: files x grid points x seeds, and the folder it goes to.
#include "swarmtrack/engine/sweep.hpp"

#include "swarmtrack/io/output.hpp"

#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

namespace swarmtrack {

namespace {

constexpr std::size_t kMaxFolderName = 200;

std::string readWhole(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A scenario name is a folder under --out: letters, digits and ._- only, and
// not hidden (the temporary folders are).
void checkFolderName(const std::string& name) {
  const bool safe = !name.empty() && name.front() != '.' && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '_' || c == '-';
  });
  if (!safe) {
    throw config::ConfigError("sweep: name = " + name +
                              ": a scenario name names its folder, so it must be letters, digits, '.', '_' or '-' "
                              "and not start with '.'");
  }
}

// Group folders must differ: scenario names within a grid point.
void checkUniqueFolders(const std::vector<SweepGroup>& groups) {
  std::set<std::filesystem::path> folders;
  for (const auto& group : groups) {
    checkFolderName(group.config.name);
    if (!folders.insert(group.folder).second) {
      throw config::ConfigError("sweep: two scenarios are both named '" + group.config.name +
                                "'; names must be unique (they name the output folders)");
    }
  }
}

// The cartesian product, first axis slowest.
std::vector<GridPoint> gridPoints(const std::vector<GridAxis>& grid) {
  std::vector<GridPoint> points{GridPoint{}};
  for (const auto& axis : grid) {
    std::vector<GridPoint> next;
    for (const auto& point : points) {
      for (const auto& value : axis.values) {
        GridPoint extended = point;
        extended.emplace_back(axis.key, value);
        next.push_back(std::move(extended));
      }
    }
    points = std::move(next);
  }
  return points;
}

void checkSeeds(const std::vector<std::uint64_t>& seeds) {
  if (seeds.empty()) throw config::ConfigError("sweep: no seeds");
  if (std::set<std::uint64_t>(seeds.begin(), seeds.end()).size() != seeds.size()) {
    throw config::ConfigError("sweep: a seed is listed twice (each seed names a run folder)");
  }
}

}  // namespace

GridAxis parseGridAxis(const std::string& text) {
  const std::string flag = "--grid " + text;
  const config::Override head = config::parseOverride(text, "--grid");
  if (head.key == "seed") throw config::ConfigError(flag + ": seed: the seeds of a sweep are --seeds");
  GridAxis axis{head.key, {}};
  std::string value;
  int depth = 0;
  for (const char c : head.value + ",") {
    if (c == ',' && depth == 0) {
      if (value.empty()) throw config::ConfigError(flag + ": an empty value (expected key=v1,v2,...)");
      axis.values.push_back(value);
      value.clear();
      continue;
    }
    depth += (c == '[' || c == '{') ? 1 : (c == ']' || c == '}') ? -1 : 0;
    value += c;
  }
  if (std::set<std::string>(axis.values.begin(), axis.values.end()).size() != axis.values.size()) {
    throw config::ConfigError(flag + ": a value is listed twice");
  }
  return axis;
}

std::string gridFolderName(const GridPoint& point) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string name;
  for (const auto& [key, value] : point) {
    if (!name.empty()) name += ',';
    for (const char c : key + "=" + value) {
      const auto byte = static_cast<unsigned char>(c);
      if (std::isalnum(byte) != 0 || c == '.' || c == '_' || c == '-' || c == '=') {
        name += c;
      } else {
        name.append({'%', kHex[byte >> 4U], kHex[byte & 15U]});
      }
    }
  }
  if (name.size() > kMaxFolderName) {
    throw config::ConfigError("--grid: the folder name of grid point " + name + " would be " +
                              std::to_string(name.size()) + " bytes (at most 200); use shorter values");
  }
  return name;
}

std::filesystem::path SweepPlan::runFolder(std::size_t run) const {
  return groupOf(run).folder / ("seed-" + std::to_string(seedOf(run)));
}

SweepPlan planSweep(const std::vector<std::string>& files, const std::vector<config::Override>& sets,
                    const std::vector<GridAxis>& grid, const std::vector<std::uint64_t>& seeds,
                    const config::ExtraChoices& extra) {
  checkSeeds(seeds);
  SweepPlan plan;
  for (const auto& axis : grid) {
    for (const auto& set : sets) {
      if (set.key == axis.key) throw config::ConfigError(set.flag + ": " + set.key + " is also a --grid key");
    }
    if (std::find(plan.gridKeys.begin(), plan.gridKeys.end(), axis.key) != plan.gridKeys.end()) {
      throw config::ConfigError("--grid " + axis.key + ": the key is given twice");
    }
    plan.gridKeys.push_back(axis.key);
  }
  const std::vector<GridPoint> points = gridPoints(grid);
  for (const auto& file : files) {
    for (const auto& point : points) {
      std::vector<config::Override> overrides = sets;
      for (const auto& [key, value] : point) overrides.push_back({key, value, "--grid " + key + "=" + value});
      SweepGroup group{config::loadScenario(file, overrides, extra), point, {}};
      group.folder = point.empty() ? std::filesystem::path(group.config.name)
                                   : std::filesystem::path(gridFolderName(point)) / group.config.name;
      plan.groups.push_back(std::move(group));
    }
  }
  checkUniqueFolders(plan.groups);
  plan.seeds = seeds;
  return plan;
}

SweepPlan planSweep(const std::vector<config::ScenarioConfig>& scenarios, const std::vector<std::uint64_t>& seeds) {
  checkSeeds(seeds);
  SweepPlan plan;
  for (const auto& scenario : scenarios) plan.groups.push_back({scenario, {}, scenario.name});
  checkUniqueFolders(plan.groups);
  plan.seeds = seeds;
  return plan;
}

std::vector<std::size_t> shardRuns(const SweepPlan& plan, int index, int count) {
  SWARMTRACK_CHECK(count >= 1 && index >= 1 && index <= count, "shardRuns: need 1 <= index <= count");
  std::vector<std::size_t> runs;
  const auto step = static_cast<std::size_t>(count);
  for (std::size_t run = static_cast<std::size_t>(index - 1); run < plan.runCount(); run += step) runs.push_back(run);
  return runs;
}

namespace {

// The group's config as its runs use it: the top-level seed blanked, since a
// sweep sets the seeds.
std::string stampText(const SweepGroup& group) {
  config::ScenarioConfig unseeded = group.config;
  unseeded.seed = 0;
  return config::toYaml(unseeded);
}

// Finished runs are resumed only for the configuration that made them: a
// folder holding runs of another configuration, or runs without a stamp,
// is refused rather than mixed in.
void checkStamp(const SweepGroup& group, const std::string& stamp, const std::filesystem::path& out) {
  const auto folder = out / group.folder;
  const auto file = folder / "sweep-config.yaml";
  if (std::filesystem::exists(file)) {
    if (readWhole(file) != stamp) {
      throw config::ConfigError("sweep: " + folder.string() + " holds runs of a different configuration of '" +
                                group.config.name + "'; choose another --out or delete that folder");
    }
  } else if (std::filesystem::exists(folder) && !std::filesystem::is_empty(folder)) {
    throw config::ConfigError("sweep: " + folder.string() +
                              " holds runs without a sweep-config.yaml (their configuration is unknown); "
                              "choose another --out or delete that folder");
  }
}

// FNV-1a, 64 bits: a digest of a group's config that is the same on every
// build and machine, so that `merge` can tell two sweeps apart.
std::string digest(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (const char c : text) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  std::ostringstream hex;
  hex << std::hex << hash;
  return hex.str();
}

nlohmann::json planJson(const SweepPlan& plan, const std::vector<std::string>& stamps) {
  nlohmann::json groups = nlohmann::json::array();
  for (std::size_t g = 0; g < plan.groups.size(); ++g) {
    nlohmann::json grid = nlohmann::json::object();
    for (const auto& [key, value] : plan.groups[g].grid) grid[key] = value;
    groups.push_back({{"folder", plan.groups[g].folder.generic_string()},
                      {"scenario", plan.groups[g].config.name},
                      {"grid", grid},
                      {"config_digest", digest(stamps[g])}});
  }
  return {{"grid_keys", plan.gridKeys}, {"seeds", plan.seeds}, {"runs", plan.runCount()}, {"groups", groups}};
}

}  // namespace

void prepareSweepFolder(const SweepPlan& plan, const std::filesystem::path& out) {
  std::vector<std::string> stamps;
  for (const auto& group : plan.groups) {
    stamps.push_back(stampText(group));
    checkStamp(group, stamps.back(), out);
  }
  for (std::size_t g = 0; g < plan.groups.size(); ++g) {
    const auto file = out / plan.groups[g].folder / "sweep-config.yaml";
    if (!std::filesystem::exists(file)) io::writeFileAtomically(file, stamps[g]);  // creates the folder
  }
  io::writeJson(out / "sweep.json", planJson(plan, stamps));
}

std::pair<SweepPlan, std::string> readSweepPlan(const std::filesystem::path& out) {
  const auto file = out / "sweep.json";
  if (!std::filesystem::is_regular_file(file)) {
    throw config::ConfigError("merge: " + out.string() + " holds no sweep.json (not a sweep's --out)");
  }
  const std::string text = readWhole(file);
  const nlohmann::json json = nlohmann::json::parse(text);
  SweepPlan plan;
  plan.gridKeys = json.at("grid_keys").get<std::vector<std::string>>();
  plan.seeds = json.at("seeds").get<std::vector<std::uint64_t>>();
  for (const auto& entry : json.at("groups")) {
    // The group's config is its folder's sweep-config.yaml.
    const std::filesystem::path folder(entry.at("folder").get<std::string>());
    SweepGroup group{
        config::loadFile<config::ScenarioConfig>((out / folder / "sweep-config.yaml").string()), {}, folder};
    for (const auto& key : plan.gridKeys) group.grid.emplace_back(key, entry.at("grid").at(key).get<std::string>());
    plan.groups.push_back(std::move(group));
  }
  return {std::move(plan), text};
}

}  // namespace swarmtrack
