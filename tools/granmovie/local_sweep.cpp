// A sweep on this machine: N runs at once, each in a process of its own (a
// fork making the same RunJob as `granmovie run`), writing its own run
// folder and log. A process per run keeps runs apart: HDF5 is not
// thread-safe, and a run that fails or crashes takes nothing else with it.

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <thread>

#include "commands.hpp"
#include "granmovie/files/output_files.hpp"
#include "granmovie/io/run_reader.hpp"
#include "sweep_runner.hpp"

namespace granmovie::tools {
namespace {

// Starts run r in a child process (a fork of this one: no program to load,
// about 1 ms), its output in FOLDER/log.txt.
pid_t start_run(const SweepPlan& plan, const PlannedRun& run) {
  const RunJob job = plan.job(run);
  std::error_code error;
  std::filesystem::create_directories(job.out_dir, error);
  if (error) throw UsageError("cannot create " + job.out_dir.string() + ": " + error.message());
  std::cout.flush();
  std::fflush(nullptr);
  const pid_t sweep = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw UsageError(std::string("cannot start a run: ") + std::strerror(errno));
  if (pid > 0) return pid;
  // The child. Its own process group: a Ctrl-C reaches the sweep only, which
  // passes it on once (a second one would end a run at once). Should the
  // sweep end abruptly, the run is stopped as by SIGTERM, never left behind.
  setpgid(0, 0);
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != sweep) _exit(143);  // the sweep ended before prctl
  const int log = open_log(job.out_dir / "log.txt");
  if (log >= 0) {
    dup2(log, STDOUT_FILENO);
    dup2(log, STDERR_FILENO);
    close(log);
  }
  int code = 2;
  try {
    code = run_scene(job, install_stop_handlers());
  } catch (const std::bad_alloc&) {
    report("run", "out of memory");
  } catch (const std::exception& e) {
    report("run", e.what());
  }
  std::cout.flush();
  std::fflush(nullptr);
  _exit(code);
}

}  // namespace

RunResult result_of(const PlannedRun& run, int code) {
  RunResult result;
  result.run = run.run.index;
  result.folder = run.folder;
  result.code = code;
  if (run.file.empty()) return result;
  for (const auto& path : {run.file, std::filesystem::path(run.file.string() + ".partial")}) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) continue;
    try {
      const auto stats = io::RunReader(path).stats();
      result.collisions = stats.collisions;
      result.wall_seconds = stats.wall_seconds;
    } catch (const std::exception&) {
    }
    break;
  }
  return result;
}

RunResult refuse_run(const PlannedRun& run) {
  std::error_code error;
  std::filesystem::create_directories(run.folder, error);
  if (FILE* log = std::fopen((run.folder / "log.txt").c_str(), "w")) {
    std::fprintf(log, "granmovie run: %s\n", run.error.c_str());
    std::fclose(log);
  }
  PlannedRun refused = run;
  refused.file.clear();  // what is at its path is not this run's: no collisions to count from it
  return result_of(refused, 2);
}

SweepProgress::SweepProgress(const SweepQueue& queue, bool show, double log_every)
    : queue_(queue), start_(std::chrono::steady_clock::now()), line_(show, log_every) {}

void SweepProgress::done(const RunResult& result) {
  ++finished_;
  collisions_ += result.collisions;
  show();
}

void SweepProgress::show() {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = wall > 0 ? static_cast<double>(collisions_) / wall : 0;
  const std::size_t done = finished_ + queue_.complete_before(), total = queue_.in_shard();
  const double left = finished_ > 0 ? wall * static_cast<double>(total - std::min(done, total)) / static_cast<double>(finished_) : 0;
  char text[160];
  std::snprintf(text, sizeof text, "runs %zu / %zu  %scollisions/s  %s left", done, total, human_count(rate).c_str(),
                finished_ > 0 ? human_seconds(left).c_str() : "?");
  line_.show(text);
}

SweepResults run_sweep_locally(const SweepPlan& plan, SweepQueue& queue, int jobs, bool progress,
                               double progress_every, const std::atomic<bool>& stop) {
  SweepResults results;
  results.workers = jobs;
  const auto start = std::chrono::steady_clock::now();
  SweepProgress line(queue, progress, progress_every);
  std::map<pid_t, PlannedRun> running;
  bool more = true, forwarded = false;
  while ((!stop && more) || !running.empty()) {
    while (!stop && more && running.size() < static_cast<std::size_t>(jobs)) {
      PlannedRun run;
      if (!(more = queue.next(run))) break;
      if (!run.error.empty()) {
        results.made.push_back(refuse_run(run));
        line.done(results.made.back());
        continue;
      }
      const pid_t pid = start_run(plan, run);
      running.emplace(pid, std::move(run));
    }
    if (stop && !forwarded) {
      // A signal for the sweep is one for its runs: each closes its files.
      for (const auto& entry : running) kill(entry.first, stop_signal());
      forwarded = true;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      results.made.push_back(result_of(running.at(pid), code));
      running.erase(pid);
      line.done(results.made.back());
      continue;
    }
    if (pid < 0 && errno != EINTR && errno != ECHILD) throw UsageError(std::string("waitpid: ") + std::strerror(errno));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    line.show();
  }
  line.clear();
  results.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return results;
}

}  // namespace granmovie::tools
