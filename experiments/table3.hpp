#pragma once
// T3 (SPEC §7), Table III: CETA (both tie rules), k-means (both inits) and
// FCM on the same deployments: iterations, SSE (eq. 35), silhouette (eq. 36),
// beside the paper's numbers.

#include "report.hpp"
#include "target.hpp"

#include "swarmtrack/association/comparison.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace swarmtrack::experiments::table3 {

struct Options {
  int runs = 1000;                    ///< deployments
  std::optional<std::uint64_t> seed;  ///< default: the scenario's
  std::string out = "results/table3";
  std::string scenario = SWARMTRACK_SOURCE_DIR "/scenarios/paper.yaml";
  int plotRun = 0;  ///< the deployment whose partitions the figure shows
  bool noPlot = false;
};

/// A metric over the deployments.
struct Summary {
  double mean = 0.0;
  double sd = 0.0;
  double ciLow = 0.0;  ///< 95 % confidence interval of the mean
  double ciHigh = 0.0;
  double p025 = 0.0;  ///< 2.5 and 97.5 % percentiles over deployments
  double p975 = 0.0;
};

/// One setting (a clusterer with its options) over every deployment.
struct Method {
  ClustererSetting setting;
  std::vector<PartitionScore> scores;  ///< per deployment
  Summary iterations, sse, silhouette;
  int missed = 0;        ///< deployments with a launch group without a centre
  int recovered = 0;     ///< deployments whose partition is the launch groups
  int tiedTop = 0;       ///< deployments with more than one UAV at the top density (CETA)
  double ties = 0.0;     ///< sum over deployments of the top-density ties (CETA)
  bool hasTies = false;  ///< the method reports top-density ties (CETA only)
};

struct Result {
  Options options;
  std::string scenarioName;
  std::uint64_t seed = 0;
  int uavs = 0;
  int groups = 0;        ///< M, the targets
  bool grouped = false;  ///< the deployment has launch groups
  std::vector<int> launch;
  std::vector<Method> methods;  ///< table3Settings' order
  ComparisonRun shown;          ///< deployment options.plotRun, for the figure
  double seconds = 0.0;         ///< wall time of the clustering and metrics
};

/// Clusters options.runs deployments with every setting. Throws
/// config::ConfigError on a bad --runs or --plot-run.
Result compute(const Options& options);
/// One check: CETA (index) significantly best on SSE and SC (absent without the three rows).
Checks judge(const Result& result);
/// table3.md.
std::string markdown(const Result& result, const Checks& checks);
/// runs.csv, summary.json, table3.md, partitions.json.
void write(const Result& result, const Checks& checks, const std::filesystem::path& out);

Target target();

}  // namespace swarmtrack::experiments::table3
