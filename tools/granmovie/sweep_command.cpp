// granmovie sweep SWEEP.toml -o DIR [-j N] [--shard K/N] [--merge] [--quiet]
// The runs of a sweep file (docs/sweeps.md) into DIR/runs/, and their merge
// into DIR/sweep.h5. On one machine N runs at once; under mpirun or srun,
// across the ranks (sweep_runner.hpp). Started again with the same command,
// it keeps the complete runs and makes the others.

#include <algorithm>
#include <charconv>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "granmovie/files/output_files.hpp"
#include "granmovie/scene/sweep_warnings.hpp"
#include "granmovie/io/error.hpp"
#include "granmovie/io/sweep_merge.hpp"
#include "granmovie/scene/text_file.hpp"
#include "sweep_runner.hpp"
#include "terminal.hpp"

namespace granmovie::tools {
namespace {

struct SweepOptions {
  std::string sweep, out_dir;
  int jobs = 0;  // 0: the number of cores
  std::string shard;
  bool merge_only = false, quiet = false;
  double progress_every = default_progress_every;  // s; 0: never
};

// "K/N" with 0 <= K < N.
std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  std::size_t k = 0, n = 0;
  const char* end = text.data() + text.size();
  if (slash == std::string::npos || std::from_chars(text.data(), text.data() + slash, k).ptr != text.data() + slash ||
      std::from_chars(text.data() + slash + 1, end, n).ptr != end || n == 0 || k >= n)
    throw UsageError("--shard " + text + ": expected K/N with 0 <= K < N (run every N-th run, from the K-th)");
  return {k, n};
}

// What a full device explains, said where it does: its free space when below
// a megabyte. (The runs' logs on it are then empty, and their reasons lost.)
std::string full_device_note(const std::filesystem::path& dir) {
  std::error_code error;
  const std::filesystem::space_info space = std::filesystem::space(dir, error);
  if (error || space.available >= (std::uintmax_t{1} << 20)) return "";
  return " (the device of " + dir.string() + " has " + std::to_string(space.available) + " bytes free: is it full?)";
}

int exit_code_of(const SweepResults& results, const std::filesystem::path& dir) {
  // A run that ends by a signal (128 + its number) was stopped when the
  // sweep passed one on; otherwise it was killed from outside (the OOM
  // killer's SIGKILL) or crashed, and that is a failure, said as such.
  std::vector<const RunResult*> failed, collapsed, stopped, killed;
  for (const RunResult& run : results.made) {
    if (run.code == 0 || run.code < 0) continue;
    (run.code == 3 ? collapsed : run.code < 128 ? failed : stop_signal() ? stopped : killed).push_back(&run);
  }
  auto list = [&](const std::vector<const RunResult*>& runs) {
    std::string text;
    for (std::size_t k = 0; k < runs.size() && k < 5; ++k) text += (k ? ", " : "") + (runs[k]->folder / "log.txt").string();
    if (runs.size() > 5) text += ", ...";
    return text;
  };
  const auto runs = [](std::size_t n) { return std::to_string(n) + (n == 1 ? " run" : " runs"); };
  if (!failed.empty()) report("sweep", runs(failed.size()) + " failed; see " + list(failed) + full_device_note(dir));
  for (const RunResult* r : killed) {
    const int signal = r->code - 128;
    const char* name = signal > 0 && signal < NSIG ? strsignal(signal) : nullptr;
    report("sweep", (r->folder / "log.txt").string() + ": the run was ended by signal " + std::to_string(signal) +
                        (name ? std::string(" (") + name + ")" : std::string()) +
                        ", not by the sweep (out of memory? a crash?); run the same command again to make it anew");
  }
  if (!collapsed.empty())
    report("sweep", runs(collapsed.size()) + " collapsed inelastically (set [collisions] tc); see " + list(collapsed));
  if (!stopped.empty() || stop_signal()) {
    report("sweep", "stopped; run the same command again to make the " + std::to_string(stopped.size()) +
                        " unfinished runs and those not started (the complete ones are kept)");
    return 128 + (stop_signal() ? stop_signal() : SIGTERM);
  }
  if (!failed.empty() || !killed.empty()) return 2;
  if (!collapsed.empty()) return 3;
  return 0;
}

std::string summary(const SweepPlan& plan, const SweepQueue& queue, const SweepResults& results, bool merge_only,
                    const io::SweepMerge* merge) {
  std::int64_t collisions = 0;
  std::size_t made = 0;  // of the runs made, those that ended (complete, or collapsed)
  for (const RunResult& run : results.made) {
    collisions += run.collisions;
    if (run.code == 0 || run.code == 3) ++made;
  }
  // Of the runs planned (looked at), those not complete before; a stopped
  // sweep may not have looked at all of its shard's runs.
  const std::size_t to_make = queue.planned() - queue.complete_before(), unplanned = queue.in_shard() - queue.planned();
  std::ostringstream out;
  out << "sweep: " << plan.runs() << " runs";
  if (!merge_only) {
    if (queue.in_shard() != plan.runs()) out << ", " << queue.in_shard() << " in this shard";
    out << " (" << queue.complete_before() << " complete before), ";
    if (to_make == 0 && unplanned == 0) {
      // Resumed with every run complete: no worker was started.
      out << "nothing left to make";
    } else {
      out << "made " << made << (made == to_make ? "" : " of " + std::to_string(to_make))
          << (unplanned > 0 ? " (" + std::to_string(unplanned) + " runs not reached)" : std::string()) << " on "
          << results.workers << (results.workers == 1 ? " worker" : " workers") << " in "
          << human_seconds(results.wall_seconds) << ", "
          << human_count(results.wall_seconds > 0 ? static_cast<double>(collisions) / results.wall_seconds : 0)
          << "collisions/s";
    }
    if (results.dispatched > 0)
      out << ", " << 1e3 * results.dispatch_seconds / static_cast<double>(results.dispatched) << " ms per run dispatched";
  }
  if (merge)
    out << (merge_only ? "" : "\n ") << (merge_only ? ": " : " ") << "wrote " << merge->written.string() << " ("
        << merge->complete << " of " << merge->runs << " runs" << (merge->complete == merge->runs ? "" : ", complete = 0")
        << ")";
  return out.str();
}

int sweep(const SweepOptions& o) {
  const bool mpi = launched_by_mpi();
  std::unique_ptr<MpiSession> session;
  if (mpi) {
    session = std::make_unique<MpiSession>();
    if (session->size() < 2)
      throw UsageError("under mpirun with a single process: rank 0 hands out the runs and the other ranks make them, "
                       "so give at least 2 processes (mpirun -np 3 ...), or run the sweep without mpirun, with -j N");
  }
  // Before the sweep file is read: a FIFO that never delivers still stops.
  const auto& stop = install_stop_handlers();
  const bool manager = !session || session->rank() == 0;
  const auto [shard, shards] = o.shard.empty() ? std::pair<std::size_t, std::size_t>{0, 1} : parse_shard(o.shard);
  const std::filesystem::path dir = o.out_dir;
  SweepPlan plan;
  std::unique_ptr<SweepQueue> queue;
  try {
    // The plan and the first batch of runs first: a sweep file with an error
    // leaves no folder behind.
    plan = make_sweep_plan(o.sweep, dir);
    if (manager)
      for (const auto& warning : scene::sweep_warnings(plan.sweep)) report("sweep", "warning: " + warning);
    files::CommandFiles checked;  // each run checks its own files
    checked.input("the sweep file", o.sweep);
    checked.output("the merge", dir / "sweep.h5");
    checked.check();
    // --merge makes no run: its queue is empty (it starts past the last run).
    queue = o.merge_only ? std::make_unique<SweepQueue>(plan, plan.runs(), 1) : std::make_unique<SweepQueue>(plan, shard, shards);
    if (manager && !o.merge_only) queue->plan_batch();
    if (manager) {
      std::error_code error;
      std::filesystem::create_directories(dir / "runs", error);
      if (error) throw UsageError("cannot create the output folder " + (dir / "runs").string() + ": " + error.message());
    }
  } catch (const scene::ReadStopped&) {
    if (session) session->abort(128 + stop_signal());
    return 128 + stop_signal();
  } catch (const std::exception& e) {
    if (!session) throw;
    if (manager) report("sweep", e.what());
    session->abort(2);  // every rank sees the same error; end them all
  }

  const bool progress = manager && !o.quiet;
  int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // No more workers than runs to make (all of them known when the first batch was the whole shard).
  const std::size_t to_make = queue->planned() == queue->in_shard() ? queue->planned() - queue->complete_before() : queue->in_shard();
  jobs = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(jobs), std::max<std::size_t>(to_make, 1)));
  SweepResults results;
  if (session) results = run_sweep_over_mpi(*session, plan, *queue, progress, o.progress_every, stop);
  else if (!o.merge_only) results = run_sweep_locally(plan, *queue, jobs, progress, o.progress_every, stop);
  if (!manager) return stop ? 128 + stop_signal() : 0;

  int code = exit_code_of(results, dir);
  // A shard makes only its runs; the merge (--merge, or a sweep without
  // shards) reads every run there is. A stopped sweep writes no merge.
  std::unique_ptr<io::SweepMerge> merge;
  if (code < 128 && (shards == 1 || o.merge_only)) try {
      merge = std::make_unique<io::SweepMerge>(
          io::merge_sweep(plan.sweep, plan.shape, plan.run_files(), dir / "sweep.h5", results.workers, results.wall_seconds));
    } catch (const io::IoError& e) {
      // Said, and the sweep fails: a damaged run, a run of another scene, no
      // complete run, or sweep.h5 that cannot be written.
      report("sweep", e.what() + full_device_note(dir));
      if (code == 0) code = 2;
    }
  if (!o.quiet) {
    std::cout << summary(plan, *queue, results, o.merge_only, merge.get()) << '\n';
    if (shards > 1 && !o.merge_only)
      std::cout << "  shard " << shard << "/" << shards << " done; merge with: granmovie sweep " << o.sweep << " -o "
                << o.out_dir << " --merge\n";
  }
  return code;
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run the points x seeds of a sweep file and merge their profiles (also under mpirun or srun)");
  cmd->add_option("sweep", o->sweep, "Sweep file (TOML)")->required();
  cmd->add_option("-o,--output", o->out_dir, "Output folder: runs/ and sweep.h5 (created if missing)")->required();
  cmd->add_option("-j,--jobs", o->jobs, "Runs at once on this machine (default: the number of cores; not under MPI)")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--shard", o->shard, "Only every N-th run, from the K-th (K/N, 0 <= K < N), for job arrays");
  cmd->add_flag("--merge", o->merge_only, "Make no runs: write sweep.h5 from the complete runs there are");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress and no summary");
  cmd->add_option("--progress-every", o->progress_every,
                  "Where stdout is not a terminal (a log), a progress line every SECONDS (default 60; 0: never)")
      ->check(non_negative_number());
  return [o] { return sweep(*o); };
}

}  // namespace granmovie::tools
