// A sweep across the ranks of an MPI job (mpirun, or srun under Slurm). MPI
// is the transport and the launcher; nothing else talks between machines.
//
// Rank 0 is the manager: it hands out the runs, longest first, one at a
// time to whichever rank asks (so ranks that draw short runs take more of
// them), and collects each run's exit code. Every other rank asks for a run,
// makes it in its own process (the same RunJob as `granmovie run`, its
// output in the run's log.txt), reports, and asks again, until told to stop.
// Run files are written by the rank that makes them, straight into the
// shared DIR/runs/; rank 0 merges them into sweep.h5 at the end.
//
// Messages: a request (tag 1) carries the last result {run, exit code,
// collisions, wall microseconds}, or {-1, ...} for the first; the answer
// (tag 2) is a run index, or -1 to stop. The manager plans the runs (a batch
// at a time, sweep_plan.hpp) as it hands them out.
// The manager polls with MPI_Iprobe, so it still sees a stop signal while
// every rank is busy; launchers pass SIGINT and SIGTERM to every rank, whose
// runs then stop by themselves.

#include "sweep_runner.hpp"

#include <cstdlib>

#include "commands.hpp"
#include "granmovie/files/output_files.hpp"

#ifdef GRANMOVIE_HAVE_MPI
#include <fcntl.h>
// The C API only (mpi.h would otherwise pull in the deprecated C++ bindings).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <thread>
#endif

namespace granmovie::tools {

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"})
    if (std::getenv(name)) return true;
  return false;
}

#ifndef GRANMOVIE_HAVE_MPI

bool built_with_mpi() { return false; }
MpiSession::MpiSession() {
  throw UsageError("this granmovie was built without MPI (install libopenmpi-dev and rebuild), so it cannot sweep "
                   "under mpirun or srun; run the sweep without them, with -j N");
}
MpiSession::~MpiSession() = default;
void MpiSession::abort(int code) { std::exit(code); }
SweepResults run_sweep_over_mpi(const MpiSession&, const SweepPlan&, SweepQueue&, bool, double, const std::atomic<bool>&) {
  return {};
}

#else

namespace {

constexpr int request_tag = 1, answer_tag = 2;

// Runs r in this process, its messages into its log.txt; returns its exit code.
int make_run(const SweepPlan& plan, const PlannedRun& run, const std::atomic<bool>& stop) {
  const RunJob job = plan.job(run);
  std::error_code error;
  std::filesystem::create_directories(job.out_dir, error);
  const int log = open_log(job.out_dir / "log.txt");
  const int saved = dup(STDERR_FILENO);
  std::fflush(stderr);
  if (log >= 0) dup2(log, STDERR_FILENO);
  int code = 2;
  try {
    code = run_scene(job, stop);
  } catch (const std::exception& e) {
    report("run", e.what());
  }
  std::fflush(stderr);
  if (saved >= 0) {
    dup2(saved, STDERR_FILENO);
    close(saved);
  }
  if (log >= 0) close(log);
  return code;
}

}  // namespace

bool built_with_mpi() { return true; }

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SINGLE, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void MpiSession::abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

SweepResults run_sweep_over_mpi(const MpiSession& mpi, const SweepPlan& plan, SweepQueue& queue, bool progress,
                                double progress_every, const std::atomic<bool>& stop) {
  SweepResults results;
  if (mpi.rank() != 0) {
    long long last[4] = {-1, 0, 0, 0};
    while (true) {
      MPI_Send(last, 4, MPI_LONG_LONG, 0, request_tag, MPI_COMM_WORLD);
      long long run = -1;
      MPI_Recv(&run, 1, MPI_LONG_LONG, 0, answer_tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (run < 0) return results;
      // The manager planned the run already; this rank plans it again (its
      // scene and file), which costs a parse of the scene file.
      const PlannedRun planned = plan.plan(static_cast<std::size_t>(run));
      const RunResult result = planned.error.empty() ? result_of(planned, make_run(plan, planned, stop)) : refuse_run(planned);
      last[0] = run;
      last[1] = result.code;
      last[2] = result.collisions;
      last[3] = std::llround(result.wall_seconds * 1e6);
    }
  }
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  results.workers = mpi.size() - 1;
  SweepProgress line(queue, progress, progress_every);
  std::map<std::size_t, std::filesystem::path> dispatched;  // run -> folder, until its result comes
  bool more = true;
  int working = mpi.size() - 1;  // ranks not yet told to stop
  while (working > 0) {
    int waiting = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, request_tag, MPI_COMM_WORLD, &waiting, &status);
    if (!waiting) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      line.show();
      continue;
    }
    const auto received = clock::now();
    long long last[4] = {-1, 0, 0, 0};
    MPI_Recv(last, 4, MPI_LONG_LONG, status.MPI_SOURCE, request_tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (last[0] >= 0) {
      const auto r = static_cast<std::size_t>(last[0]);
      results.made.push_back({r, dispatched[r], static_cast<int>(last[1]), last[2], static_cast<double>(last[3]) * 1e-6});
      dispatched.erase(r);
      line.done(results.made.back());
    }
    long long answer = -1;
    PlannedRun run;
    while (answer < 0 && !stop && more && (more = queue.next(run))) {
      if (!run.error.empty()) {  // cannot be made: its failure, here
        results.made.push_back(refuse_run(run));
        line.done(results.made.back());
        continue;
      }
      answer = static_cast<long long>(run.run.index);
      dispatched[run.run.index] = run.folder;
    }
    MPI_Send(&answer, 1, MPI_LONG_LONG, status.MPI_SOURCE, answer_tag, MPI_COMM_WORLD);
    if (answer < 0) --working;
    else ++results.dispatched;
    results.dispatch_seconds += std::chrono::duration<double>(clock::now() - received).count();
  }
  line.clear();
  results.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
  return results;
}

#endif

}  // namespace granmovie::tools
