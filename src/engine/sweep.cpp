// Executing a sweep's runs: each into its own folder, atomically.
#include "swarmtrack/engine/sweep.hpp"

#include "swarmtrack/engine/run_output.hpp"
#include "swarmtrack/io/output.hpp"

#include <omp.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <exception>
#include <fstream>
#include <stdexcept>

namespace swarmtrack {

namespace {

constexpr const char* kSummary = "summary.json";
constexpr const char* kFailure = "failure.json";

std::string hostName() {
  std::array<char, 256> name{};
  if (::gethostname(name.data(), name.size() - 1) != 0) return "host";
  return name.data();
}

// Where run `folder` is written before it is complete: hidden, beside it,
// and unique to this process (host and pid: ranks on several machines may
// share --out).
std::filesystem::path temporaryFolder(const std::filesystem::path& folder) {
  static const std::string suffix = ".tmp-" + hostName() + "-" + std::to_string(::getpid());
  return folder.parent_path() / ("." + folder.filename().string() + suffix);
}

// What a killed writer of this run left: its hidden temporary folders. Only
// the process that runs a run touches them, so this is safe while others run.
void removeRunTemporaries(const std::filesystem::path& folder) {
  const std::string prefix = "." + folder.filename().string() + ".tmp-";
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder.parent_path(), error)) {
    if (entry.path().filename().string().starts_with(prefix)) std::filesystem::remove_all(entry.path());
  }
}

// A NaN or infinity in the summary means the run went wrong (SPEC quantities are finite).
void checkFinite(const RunSummary& summary) {
  const nlohmann::json json = summaryToJson(summary);
  for (const auto& [key, value] : json.items()) {
    if (value.is_number_float() && !std::isfinite(value.get<double>())) {
      throw std::runtime_error("the run's " + key + " is not finite (" + config::formatNumber(value.get<double>()) +
                               ")");
    }
  }
}

std::string errorText(const std::exception_ptr& failure) {
  try {
    std::rethrow_exception(failure);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "an exception that is not a std::exception";
  }
}

// Puts the complete `temporary` folder in place of `folder` (a failed run's
// folder, or nothing). Killed between the two steps, the run simply has no
// folder and runs again.
void publish(const std::filesystem::path& temporary, const std::filesystem::path& folder) {
  std::filesystem::remove_all(folder);
  std::filesystem::rename(temporary, folder);
}

}  // namespace

SweepExecutor::SweepExecutor(const SweepPlan& plan, std::filesystem::path out, bool recordTrajectories,
                             std::shared_ptr<const UserVariants> variants)
    : plan_(plan), out_(std::move(out)), recordTrajectories_(recordTrajectories) {
  engines_.reserve(plan_.groups.size());
  for (const auto& group : plan_.groups) engines_.emplace_back(Scenario(group.config), variants);
}

RunReport SweepExecutor::execute(std::size_t run) const {
  const auto folder = out_ / plan_.runFolder(run);
  if (std::filesystem::exists(folder / kSummary)) return {RunStatus::kResumed, 0.0};
  const auto start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(folder.parent_path());
  removeRunTemporaries(folder);
  const auto temporary = temporaryFolder(folder);
  RunStatus status = RunStatus::kRan;
  std::exception_ptr failure;
  try {
    RunOptions options;
    options.seed = plan_.seedOf(run);
    options.recordTrajectories = recordTrajectories_;
    const Engine& engine = engines_[run / plan_.seeds.size()];
    // steps.csv and the other per-step files are written as the run goes (flat memory), published at its end
    StreamedRun records(temporary, engine.scenario().config.planning.safety == config::Safety::kProject);
    options.records = &records;
    const RunResult result = engine.run(options);
    checkFinite(result.summary);
    records.publish(result);
  } catch (...) {
    failure = std::current_exception();
  }
  if (failure) {
    std::filesystem::remove_all(temporary);
    io::writeJson(
        temporary / kFailure,
        {{"scenario", plan_.groupOf(run).config.name}, {"seed", plan_.seedOf(run)}, {"error", errorText(failure)}});
    status = RunStatus::kFailed;
  }
  publish(temporary, folder);
  return {status, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

void runLocally(const SweepExecutor& executor, const std::vector<std::size_t>& runs, int threads,
                const std::function<void(std::size_t, const RunReport&)>& done) {
  const auto count = static_cast<std::ptrdiff_t>(runs.size());
  std::exception_ptr failure;
  // Runs are independent and each writes only its own folder, so the outcome
  // does not depend on the thread count or the order.
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::ptrdiff_t k = 0; k < count; ++k) {
    try {
      const RunReport report = executor.execute(runs[static_cast<std::size_t>(k)]);
#pragma omp critical(sweep_done)
      done(runs[static_cast<std::size_t>(k)], report);
    } catch (...) {
#pragma omp critical(sweep_failure)
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
}

namespace {

nlohmann::json readJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace

SweepResult collectSweep(const SweepPlan& plan, const std::vector<std::filesystem::path>& folders) {
  SweepResult result;
  result.summaries.assign(plan.groups.size(), std::vector<RunSummary>(plan.seeds.size()));
  std::vector<std::string> missing;
  for (std::size_t run = 0; run < plan.runCount(); ++run) {
    const auto relative = plan.runFolder(run);
    const auto holder = std::find_if(folders.begin(), folders.end(), [&](const std::filesystem::path& out) {
      return std::filesystem::exists(out / relative / kSummary) || std::filesystem::exists(out / relative / kFailure);
    });
    if (holder == folders.end()) {
      missing.push_back(relative.generic_string());
      continue;
    }
    const auto group = run / plan.seeds.size();
    if (std::filesystem::exists(*holder / relative / kSummary)) {
      result.summaries[group][run % plan.seeds.size()] = summaryFromJson(readJson(*holder / relative / kSummary));
    } else {
      result.failed.push_back({group, plan.seedOf(run), readJson(*holder / relative / kFailure).at("error")});
    }
  }
  if (!missing.empty()) {
    throw config::ConfigError("sweep: " + std::to_string(missing.size()) + " of " + std::to_string(plan.runCount()) +
                              " runs are not done (first: " + missing.front() + "); run the missing shards first");
  }
  return result;
}

void removeTemporaries(const SweepPlan& plan, const std::filesystem::path& out) {
  std::vector<std::filesystem::path> folders{out};
  for (const auto& group : plan.groups) folders.push_back(out / group.folder);
  for (const auto& folder : folders) {
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
      if (entry.path().filename().string().find(".tmp-") != std::string::npos) {
        std::filesystem::remove_all(entry.path());
      }
    }
  }
}

SweepResult runSweep(const std::vector<config::ScenarioConfig>& scenarios, const std::vector<std::uint64_t>& seeds,
                     const std::filesystem::path& out, const SweepOptions& options) {
  const SweepPlan plan = planSweep(scenarios, seeds);
  prepareSweepFolder(plan, out);
  const SweepExecutor executor(plan, out, options.recordTrajectories);
  const int total = static_cast<int>(plan.runCount());
  int done = 0;
  int resumed = 0;
  runLocally(executor, shardRuns(plan, 1, 1), options.threads, [&](std::size_t, const RunReport& report) {
    ++done;
    if (report.status == RunStatus::kResumed) ++resumed;
    if (options.progress) options.progress(done, total, resumed);
  });
  removeTemporaries(plan, out);
  SweepResult result = collectSweep(plan, {out});
  result.resumed = resumed;
  if (!result.failed.empty()) {
    const FailedRun& first = result.failed.front();
    throw std::runtime_error("sweep: " + std::to_string(result.failed.size()) + " run(s) failed, first " +
                             plan.groups[first.group].config.name + " seed " + std::to_string(first.seed) + ": " +
                             first.error);
  }
  return result;
}

}  // namespace swarmtrack
