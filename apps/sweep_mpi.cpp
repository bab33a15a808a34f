// The sweep over MPI ranks. Runs last from 100 to 6 000 steps, so rank 0
// hands them out one at a time as threads ask (a static split would leave
// ranks idle). Rank 0 runs its own threads too, with a dispatcher on its
// main thread (the only one of rank 0 that calls MPI); a worker's threads
// take turns at MPI (MPI_THREAD_SERIALIZED). Every rank writes its runs into
// the shared --out; rank 0 writes the stamps first and the aggregate last.
#include "commands.hpp"
#include "guard.hpp"
#include "sweep_backends.hpp"
#include "sweep_progress.hpp"

#include <mpi.h>

#include <array>
#include <atomic>
#include <chrono>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

namespace swarmtrack::cli {

namespace {

constexpr int kTagRequest = 1;
constexpr int kTagAssign = 2;
constexpr long long kStop = -1;

struct MpiSession {
  int rank = 0;
  int size = 1;
  int provided = 0;
  MpiSession() {
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
  }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  ~MpiSession() { MPI_Finalize(); }
};

// A request: the run the thread finished (or -1), its status and seconds.
using Request = std::array<double, 3>;

// What rank 0 hands out and counts; its own threads and the dispatcher share it.
class Ledger {
 public:
  Ledger(std::size_t total, int ranks, int slots, bool quiet) : total_(total), progress_(total, ranks, slots, quiet) {}
  std::optional<std::size_t> take() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (next_ >= total_) return std::nullopt;
    return next_++;
  }
  void record(int rank, const RunReport& report) {
    const std::lock_guard<std::mutex> lock(mutex_);
    progress_.record(rank, report);
    if (report.status == RunStatus::kResumed) ++resumed_;
  }
  SweepProgress& progress() { return progress_; }
  [[nodiscard]] int resumed() const { return resumed_; }

 private:
  std::mutex mutex_;
  std::size_t total_;
  std::size_t next_ = 0;
  SweepProgress progress_;
  int resumed_ = 0;
};

[[noreturn]] void abortRun(int rank, const std::exception_ptr& failure) {
  std::ostringstream message;
  (void)runGuarded([&]() -> int { std::rethrow_exception(failure); }, message);
  std::cerr << "rank " << rank << ": " << message.str() << std::flush;
  MPI_Abort(MPI_COMM_WORLD, kExitFailure);
  std::abort();
}

// Rank 0's main thread: answers every request until each remote thread has
// been told to stop. Polls with a short sleep: a blocking receive would spin
// a core that rank 0's own threads need.
void dispatch(Ledger& ledger, int remoteThreads) {
  auto pause = std::chrono::microseconds(20);
  for (int stopped = 0; stopped < remoteThreads;) {
    int waiting = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &waiting, &status);
    if (waiting == 0) {
      std::this_thread::sleep_for(pause);
      pause = std::min(pause * 2, std::chrono::microseconds(1000));
      continue;
    }
    pause = std::chrono::microseconds(20);
    Request request{};
    MPI_Recv(request.data(), 3, MPI_DOUBLE, status.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (request[0] >= 0) ledger.record(status.MPI_SOURCE, {static_cast<RunStatus>(request[1]), request[2]});
    const std::optional<std::size_t> run = ledger.take();
    const long long assigned = run ? static_cast<long long>(*run) : kStop;
    MPI_Send(&assigned, 1, MPI_LONG_LONG, status.MPI_SOURCE, kTagAssign, MPI_COMM_WORLD);
    if (!run) ++stopped;
  }
}

void rootThread(const SweepExecutor& executor, Ledger& ledger) {
  try {
    while (const std::optional<std::size_t> run = ledger.take()) ledger.record(0, executor.execute(*run));
  } catch (...) {
    abortRun(0, std::current_exception());
  }
}

void workerThread(const SweepExecutor& executor, std::mutex& mpi, int rank) {
  try {
    Request request{-1.0, 0.0, 0.0};
    for (;;) {
      long long assigned = kStop;
      {
        const std::lock_guard<std::mutex> lock(mpi);
        MPI_Send(request.data(), 3, MPI_DOUBLE, 0, kTagRequest, MPI_COMM_WORLD);
        MPI_Recv(&assigned, 1, MPI_LONG_LONG, 0, kTagAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      }
      if (assigned == kStop) return;
      const RunReport report = executor.execute(static_cast<std::size_t>(assigned));
      request = {static_cast<double>(assigned), static_cast<double>(report.status), report.seconds};
    }
  } catch (...) {
    abortRun(rank, std::current_exception());
  }
}

// Runs `step` on every rank; if it fails anywhere, every rank returns the
// same code and only one rank (rank 0 if it failed, else the failed ones) says why.
int agree(const MpiSession& mpi, const std::function<int()>& step) {
  std::ostringstream message;
  int code = runGuarded(step, message);
  int rootCode = code;
  MPI_Bcast(&rootCode, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (code != kExitOk && (mpi.rank == 0 || rootCode == kExitOk)) {
    std::cerr << (mpi.rank == 0 ? "" : "rank " + std::to_string(mpi.rank) + ": ") << message.str() << std::flush;
  }
  int worst = code;
  MPI_Allreduce(&code, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return rootCode != kExitOk ? rootCode : worst;
}

}  // namespace

int runMpiSweep(const SweepArguments& arguments) {
  const MpiSession mpi;
  std::optional<SweepPlan> plan;
  std::optional<SweepExecutor> executor;
  const int setup = agree(mpi, [&] {
    if (mpi.provided < MPI_THREAD_SERIALIZED && arguments.threads > 1) {
      throw config::ConfigError("--threads = " + std::to_string(arguments.threads) +
                                ": this MPI library cannot serve several threads; use --threads 1 under mpirun");
    }
    plan = planFromArguments(arguments);
    if (mpi.rank == 0) prepareSweepFolder(*plan, arguments.out);
    executor.emplace(*plan, arguments.out, false);
    return kExitOk;
  });
  if (setup != kExitOk) return setup;
  if (mpi.rank != 0) {
    std::mutex lock;
    std::vector<std::thread> threads;
    for (int t = 0; t < arguments.threads; ++t)
      threads.emplace_back(workerThread, std::cref(*executor), std::ref(lock), mpi.rank);
    for (auto& thread : threads) thread.join();
    return kExitOk;  // rank 0 returns the sweep's code
  }
  Ledger ledger(plan->runCount(), mpi.size, mpi.size * arguments.threads, arguments.quiet);
  std::vector<std::thread> threads;
  for (int t = 0; t < arguments.threads; ++t) threads.emplace_back(rootThread, std::cref(*executor), std::ref(ledger));
  dispatch(ledger, (mpi.size - 1) * arguments.threads);
  for (auto& thread : threads) thread.join();
  ledger.progress().finish();
  return reportSweep(*plan, arguments.out, {arguments.out}, ledger.resumed());
}

}  // namespace swarmtrack::cli
