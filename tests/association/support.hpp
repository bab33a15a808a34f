#pragma once
// Shared helpers for the association tests.

#include "swarmtrack/core/rng.hpp"
#include "swarmtrack/core/types.hpp"
#include "swarmtrack/engine/scenario.hpp"
#include "swarmtrack/engine/scenario_config.hpp"
#include "swarmtrack/world/world.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarmtrack::test {

/// `groups` Gaussian blobs of `size` points, spread `sigma`, centres `spacing` apart on a line.
inline Points blobs(int groups, int size, double sigma, double spacing, Rng& rng) {
  Points points(groups * size, 3);
  for (int g = 0; g < groups; ++g) {
    for (int k = 0; k < size; ++k) {
      const int row = g * size + k;
      points(row, 0) = g * spacing + sigma * rng.normal();
      points(row, 1) = 0.5 * g * spacing + sigma * rng.normal();
      points(row, 2) = sigma * rng.normal();
    }
  }
  return points;
}

inline Points uniformPoints(int n, double side, Rng& rng) {
  Points points(n, 3);
  for (Eigen::Index i = 0; i < points.size(); ++i) points.data()[i] = rng.uniform(0.0, side);
  return points;
}

/// The paper's default deployment (SPEC §1) for run `run`.
inline Points paperDeployment(std::uint64_t run, std::uint64_t seed = 1) {
  const Scenario scenario{config::ScenarioConfig{}};
  return makeInitialState(scenario, seed, run).uavs;
}

/// True when the two labelings are the same partition (a bijection between labels).
inline bool samePartition(const std::vector<int>& a, const std::vector<int>& b) {
  if (a.size() != b.size()) return false;
  std::map<int, int> ab;
  std::map<int, int> ba;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (ab.emplace(a[i], b[i]).first->second != b[i]) return false;
    if (ba.emplace(b[i], a[i]).first->second != a[i]) return false;
  }
  return true;
}

inline nlohmann::json pointsToJson(const Points& points) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < points.rows(); ++i) out.push_back({points(i, 0), points(i, 1), points(i, 2)});
  return out;
}

/// A fresh scratch directory under the system temp dir.
inline std::filesystem::path scratchDirectory(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("swarmtrack-assoc-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Runs tests/association/oracle.py MODE on `input` with the configured Python.
inline nlohmann::json runOracle(const std::string& mode, const nlohmann::json& input) {
  const auto dir = scratchDirectory("oracle-" + mode);
  const auto in = dir / "in.json";
  const auto out = dir / "out.json";
  std::ofstream(in) << input.dump();
  const std::string command = std::string("\"") + SWARMTRACK_PYTHON + "\" \"" + SWARMTRACK_TEST_DIR +
                              "/association/oracle.py\" " + mode + " \"" + in.string() + "\" \"" + out.string() + "\"";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("oracle failed: " + command);
  std::ifstream result(out);
  nlohmann::json parsed = nlohmann::json::parse(result);
  std::filesystem::remove_all(dir);
  return parsed;
}

}  // namespace swarmtrack::test
