#pragma once
// Making the runs of a sweep: on this machine, N runs at once, each a
// `granmovie run` process of its own; or across the ranks of an MPI job,
// where rank 0 hands out runs (longest first) as ranks finish and the other
// ranks make them. Both report the same results, and the progress line.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "granmovie/files/output_files.hpp"
#include "sweep_plan.hpp"
#include "terminal.hpp"

namespace granmovie::tools {

struct RunResult {
  std::size_t run = 0;          // its index in the sweep
  std::filesystem::path folder; // DIR/runs/NAME
  int code = -1;                // the run's exit code
  std::int64_t collisions = 0;  // from its run file
  double wall_seconds = 0;
};

struct SweepResults {
  std::vector<RunResult> made;  // the runs made this time (or failed), in the order they ended
  int workers = 0;
  double wall_seconds = 0;
  double dispatch_seconds = 0;  // MPI: the manager's time handing out runs, in all
  std::size_t dispatched = 0;
};

// Collisions and wall time of a run from its run file (complete or partial).
RunResult result_of(const PlannedRun& run, int code);
// A run that cannot be made (PlannedRun::error): its log.txt says why; exit code 2.
RunResult refuse_run(const PlannedRun& run);

// "runs 12 / 40, 1.23 M collisions/s, 3 min left" for the runs of the shard
// (those found complete count as done).
class SweepProgress {
 public:
  // show: on a terminal, and every log_every seconds (0: never) where stdout is not one.
  SweepProgress(const SweepQueue& queue, bool show, double log_every);
  void done(const RunResult& result);
  void show();
  void clear() { line_.clear(); }

 private:
  const SweepQueue& queue_;
  std::size_t finished_ = 0;
  std::int64_t collisions_ = 0;
  std::chrono::steady_clock::time_point start_;
  ProgressLine line_;
};

SweepResults run_sweep_locally(const SweepPlan& plan, SweepQueue& queue, int jobs, bool progress,
                               double progress_every, const std::atomic<bool>& stop);

// True when this process was started by mpirun or srun (an MPI launcher's
// environment), whether or not this build has MPI.
bool launched_by_mpi();
// Whether this build has MPI.
bool built_with_mpi();

// The MPI session of a sweep (MPI_Init on construction, MPI_Finalize on
// destruction); throws UsageError when this build has no MPI.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Ends every rank at once (a failure on rank 0 while the others wait).
  [[noreturn]] void abort(int code);

 private:
  int rank_ = 0, size_ = 1;
};

// Rank 0: hands out the queue's runs and collects the results. Other ranks:
// make the runs they are given, then return (their results are empty).
SweepResults run_sweep_over_mpi(const MpiSession& mpi, const SweepPlan& plan, SweepQueue& queue, bool progress,
                                double progress_every, const std::atomic<bool>& stop);

// A run's log.txt, made new: a stale log or a link planted there is unlinked,
// never written through. -1 when it cannot be made (the run's messages then
// go to the sweep's own stderr).
inline int open_log(const std::filesystem::path& path) {
  try {
    return files::create_new_file(path).release();
  } catch (const files::FileError&) {
    return -1;
  }
}

}  // namespace granmovie::tools
