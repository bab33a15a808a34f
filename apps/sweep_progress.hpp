#pragma once
// A sweep's progress on stderr: runs done and failed, runs per second, an ETA
// and, under MPI, the runs each rank has done; at the end the time the runs
// took against the wall time (what coordination and idle slots cost).

#include "swarmtrack/engine/sweep.hpp"

#include <chrono>
#include <cstdio>
#include <vector>

namespace swarmtrack::cli {

class SweepProgress {
 public:
  /// `total` runs on `workers` workers (ranks; 1 without MPI) with `slots`
  /// runs at a time in all; nothing printed but the last line when `quiet`.
  SweepProgress(std::size_t total, int workers, int slots, bool quiet);
  /// One run finished on `worker`. Callers serialise.
  void record(int worker, const RunReport& report);
  /// The closing line (unless quiet): counts, wall time, busy fraction, cost per run.
  void finish() const;
  [[nodiscard]] int failed() const { return failed_; }

 private:
  void print() const;
  [[nodiscard]] double elapsed() const;

  std::size_t total_;
  int slots_;
  bool quiet_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  mutable std::chrono::steady_clock::time_point lastPrint_{};
  std::vector<int> perWorker_;
  int done_ = 0;
  int ran_ = 0;
  int resumed_ = 0;
  int failed_ = 0;
  double runSeconds_ = 0.0;
};

}  // namespace swarmtrack::cli
