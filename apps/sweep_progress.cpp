#include "sweep_progress.hpp"

#include <unistd.h>

#include <string>

namespace swarmtrack::cli {

namespace {

std::string duration(double seconds) {
  const auto whole = static_cast<long long>(seconds + 0.5);
  if (whole < 60) return std::to_string(whole) + "s";
  if (whole < 3600) return std::to_string(whole / 60) + "m" + std::to_string(whole % 60) + "s";
  return std::to_string(whole / 3600) + "h" + std::to_string(whole / 60 % 60) + "m";
}

}  // namespace

SweepProgress::SweepProgress(std::size_t total, int workers, int slots, bool quiet)
    : total_(total),
      slots_(slots),
      quiet_(quiet),
      terminal_(::isatty(2) != 0),
      perWorker_(static_cast<std::size_t>(workers), 0) {}

double SweepProgress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void SweepProgress::record(int worker, const RunReport& report) {
  ++done_;
  ++perWorker_[static_cast<std::size_t>(worker)];
  if (report.status == RunStatus::kResumed) ++resumed_;
  if (report.status != RunStatus::kResumed) ++ran_;
  if (report.status == RunStatus::kFailed) ++failed_;
  runSeconds_ += report.seconds;
  if (quiet_) return;
  // On a terminal the line is redrawn; in a log, one line a second at most.
  const auto now = std::chrono::steady_clock::now();
  if (!terminal_ && now - lastPrint_ < std::chrono::seconds(1) && static_cast<std::size_t>(done_) != total_) return;
  lastPrint_ = now;
  print();
}

void SweepProgress::print() const {
  const double seconds = elapsed();
  const double rate = seconds > 0.0 ? ran_ / seconds : 0.0;
  const double remaining = static_cast<double>(total_ - static_cast<std::size_t>(done_));
  std::string line = "sweep: " + std::to_string(done_) + "/" + std::to_string(total_) + " runs (" +
                     std::to_string(resumed_) + " resumed, " + std::to_string(failed_) + " failed)";
  char numbers[96];
  std::snprintf(numbers, sizeof numbers, ", %.2f runs/s, ETA %s", rate,
                rate > 0.0 ? duration(remaining / rate).c_str() : "?");
  line += numbers;
  if (perWorker_.size() > 1) {
    line += " | ranks";
    for (std::size_t w = 0; w < perWorker_.size(); ++w)
      line += " " + std::to_string(w) + ":" + std::to_string(perWorker_[w]);
  }
  std::fprintf(stderr, terminal_ ? "\r%s\033[K" : "%s\n", line.c_str());
  std::fflush(stderr);
}

void SweepProgress::finish() const {
  if (quiet_) return;
  const double seconds = elapsed();
  if (terminal_) std::fprintf(stderr, "\n");
  // Slot time not spent inside a run: coordination, waiting, the tail, reading back.
  const double outside = seconds * slots_ - runSeconds_;
  std::fprintf(stderr,
               "sweep: %d runs (%d ran, %d resumed, %d failed) in %.2f s wall on %d slot(s); runs took %.2f s "
               "(busy %.1f %%), %.2f ms per run outside the runs\n",
               done_, ran_, resumed_, failed_, seconds, slots_, runSeconds_,
               seconds > 0.0 ? 100.0 * runSeconds_ / (seconds * slots_) : 0.0,
               ran_ > 0 ? 1000.0 * outside / ran_ : 0.0);
}

}  // namespace swarmtrack::cli
