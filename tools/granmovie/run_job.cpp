// One run of a scene into its output folder: what `granmovie run` does, and
// what each worker of a sweep does.

#include "run_job.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "commands.hpp"
#include "figures.hpp"
#include "frame_pipeline.hpp"
#include "granmovie/files/output_files.hpp"
#include "granmovie/io/checkpoint_file.hpp"
#include "granmovie/io/run_reader.hpp"
#include "granmovie/io/run_writer.hpp"
#include "granmovie/io/run_file_status.hpp"
#include "granmovie/sim/error.hpp"
#include "granmovie/render/movie_encoder.hpp"
#include "granmovie/sim/initial_state.hpp"
#include "granmovie/scene/text_file.hpp"
#include "granmovie/sim/simulation.hpp"
#include "terminal.hpp"

namespace granmovie::tools {
namespace {


// The files a run of this scene writes in DIR, each with the key that names
// it. Another run's files there are never mixed with this one's: without
// --force an existing one is refused, with it every one is removed before
// the run starts.
struct RunOutput {
  std::string key;  // for messages: "output.snapshot"
  std::filesystem::path path;
  bool temporary = false;  // a partial file or checkpoint, made new (never written through)
};

std::vector<RunOutput> run_outputs(const scene::SceneFile& file, const std::filesystem::path& dir) {
  const auto& out = file.output;
  std::vector<RunOutput> paths{{"output.hdf5", dir / out.hdf5},
                               {"output.hdf5's partial file", dir / (out.hdf5 + ".partial"), true},
                               {"output.hdf5's checkpoint", dir / (out.hdf5 + ".checkpoint"), true},
                               {"output.hdf5's new checkpoint", dir / (out.hdf5 + ".checkpoint.new"), true}};
  if (!out.movie.empty()) {
    paths.push_back({"output.movie", dir / out.movie});
    paths.push_back({"output.movie's partial file", render::movie_partial_path(dir / out.movie), true});
  }
  if (!out.snapshot.empty()) {
    paths.push_back({"output.snapshot", dir / out.snapshot});
    for (std::size_t k = 0; k < out.snapshot_times.size(); ++k)
      paths.push_back({"output.snapshot_times[" + std::to_string(k) + "]'s snapshot", dir / numbered(out.snapshot, k)});
  }
  return paths;
}

// Before anything is written: no output is the scene file, no two outputs
// are one file (output.snapshot = "run.h5"), none is a folder, FIFO or device.
void check_run_files(const scene::SceneFile& file, const std::filesystem::path& scene, const std::filesystem::path& dir) {
  files::CommandFiles checked;
  checked.input("the scene", scene);
  for (const auto& o : run_outputs(file, dir)) {
    if (o.temporary)
      checked.temporary(o.key, o.path);
    else
      checked.output(o.key, o.path);
  }
  checked.check();
}

// One run at a time in a folder: an exclusive lock on DIR/.granmovie-lock for
// the run's lifetime (released by the kernel however the process ends). A
// second run into the folder is refused, or, for a sweep's retry of a run
// whose last attempt is still closing its files, waits for it.
class FolderLock {
 public:
  FolderLock(const std::filesystem::path& dir, bool wait) : path_(dir / ".granmovie-lock") {
    for (int tries = 0;; ++tries) {
      fd_ = files::UniqueFd(open(path_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644));
      if (!fd_) {
        if (errno == ELOOP)
          throw UsageError(path_.string() + ": a symbolic link where granmovie keeps its lock; remove it");
        throw UsageError("cannot create " + path_.string() + ": " + std::strerror(errno));
      }
      struct stat held {};
      if (fstat(fd_.get(), &held) != 0 || !S_ISREG(held.st_mode))
        throw UsageError(path_.string() + ": not a regular file (" + files::special_kind(path_) +
                         "), where granmovie keeps its lock; remove it");
      if (flock(fd_.get(), LOCK_EX | LOCK_NB) == 0) {
        // The run before may have removed the file after this one opened
        // it: a lock is only the lock while the name still is this file.
        struct stat named {};
        if (stat(path_.c_str(), &named) == 0 && named.st_dev == held.st_dev && named.st_ino == held.st_ino) return;
        continue;
      }
      if (errno != EWOULDBLOCK) throw UsageError("cannot lock " + path_.string() + ": " + std::strerror(errno));
      if (!wait || tries >= 600)
        throw UsageError(dir.string() + " is being written by another granmovie run: wait for it, or use another -o folder");
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  // Removed while still held, so that no run's lock is left in the folder
  // (a run that opened it meanwhile sees the name gone and makes a new one).
  ~FolderLock() { unlink(path_.c_str()); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  std::filesystem::path path_;
  files::UniqueFd fd_;
};

void claim_output_folder(const scene::SceneFile& file, const std::filesystem::path& dir, bool force) {
  for (const auto& [key, path, temporary] : run_outputs(file, dir)) {
    std::error_code error;
    const auto status = std::filesystem::symlink_status(path, error);
    if (!std::filesystem::exists(status)) continue;
    // --force replaces files and links (never what they point to), nothing else.
    if (!std::filesystem::is_regular_file(status) && !std::filesystem::is_symlink(status))
      throw UsageError(key + " " + path.string() + ": not a regular file (" + files::special_kind(path) +
                       "); granmovie replaces regular files only");
    if (!force)
      throw UsageError(dir.string() + " already holds " + path.filename().string() +
                       " from an earlier run: choose another -o folder, or give --force to replace that run's files");
    std::filesystem::remove(path, error);
    if (error) throw UsageError("cannot remove " + path.string() + ": " + error.message());
  }
}

std::string progress_text(const sim::Progress& p) {
  const double rate = p.stats.wall_seconds > 0 ? static_cast<double>(p.stats.collisions) / p.stats.wall_seconds : 0;
  const double speed = p.stats.wall_seconds > 0 ? p.time / p.stats.wall_seconds : 0;  // simulated s per wall s
  const double left = speed > 0 ? (p.end_time - p.time) / speed : 0;
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "t = %.4g / %.4g s  %scollisions/s  %s left", p.time, p.end_time,
                human_count(rate).c_str(), human_seconds(left).c_str());
  return buffer;
}

// With a radius spread: the radii drawn, and the area fraction they cover
// beside the scene's (from the laws' mean squared radii).
void print_drawn_sizes(const sim::Simulation& simulation, const sim::Scene& scene, std::ostream& out) {
  if (!scene.has_size_spread()) return;
  const Frame f = simulation.frame();
  double area = 0;
  for (const double a : f.disk_radius) area += std::numbers::pi * a * a;
  out << "  radii drawn per disk: " << f.smallest_radius() << " to " << f.largest_radius() << " m, area fraction "
      << area / (scene.width * scene.height) << " (the scene's mean " << scene.area_fraction() << ")\n";
}

void print_summary(const sim::Simulation& simulation, const sim::Scene& scene, const sim::RunStats& s,
                   const std::filesystem::path& file) {
  const double wall = s.wall_seconds > 0 ? s.wall_seconds : 1e-9;
  std::ostringstream out;
  out << "simulated " << simulation.time() << " s of " << simulation.size() << " disks in " << s.wall_seconds
      << " s\n"
      << "  collisions " << s.collisions << " (" << human_count(static_cast<double>(s.collisions) / wall) << "/s), events " << s.events
      << " (" << human_count(static_cast<double>(s.events) / wall) << "/s)\n"
      << "  cell crossings " << s.cell_crossings << ", reservoir crossings " << s.reservoir_crossings
      << ", kicks near lines " << s.band_kicks << ", stale predictions " << s.stale_events << "\n"
      << "  kinetic energy " << simulation.kinetic_energy() << ", overlaps corrected " << s.overlaps;
  if (s.tc_elastic > 0) out << ", TC-elastic collisions " << s.tc_elastic;
  out << '\n';
  print_drawn_sizes(simulation, scene, out);
  out << "  wrote " << file.string() << '\n';
  std::cout << out.str();
}

std::filesystem::path checkpoint_path(const std::filesystem::path& run_file) {
  return run_file.string() + ".checkpoint";
}

// How to start a run over, in the words of the command that made it: `run`
// has --force; a sweep's run starts over when its folder is removed.
std::string start_over(const RunJob& job) {
  return job.in_sweep ? "remove " + job.out_dir.string() + " to start the run over" : "start the run over with --force";
}

// The checkpoint of this run, or a refusal naming why it is not.
io::Checkpoint checked_checkpoint(const std::filesystem::path& path, const scene::SceneFile& file, const RunJob& job) {
  io::Checkpoint c;
  try {
    c = io::read_checkpoint(path);
  } catch (const io::IoError& e) {
    throw UsageError(std::string(e.what()) + "; " + start_over(job));
  }
  if (c.program_version != io::program_version())
    throw UsageError(path.string() + " was written by granmovie " + c.program_version + ", this is " +
                     io::program_version() + ": a run goes on only with the program that began it; " + start_over(job));
  if (c.scene != file.text)
    throw UsageError(path.string() + " is of another scene (the scene or its --set changed since it was written, or "
                     "it comes from another run's folder); resume with the run's own command, or " + start_over(job));
  return c;
}

// Why --resume leaves the file at the run file's path alone (it is not this
// run's own, unfinished file), or "" when it may go on.
std::string resume_refusal(const std::filesystem::path& run_file, const io::RunFileStatus& found, const RunJob& job) {
  const std::string file = run_file.string(),
                    give = job.in_sweep ? "remove " + job.out_dir.string() + " to make the run anew"
                                        : "give --force to replace it, or choose another -o folder";
  switch (found.kind) {
    case io::RunFileKind::Missing: return "";
    case io::RunFileKind::NotRunFile:
      return file + " is not a granmovie run file (" + found.reason + "): --resume does not replace it; " + give;
    case io::RunFileKind::Damaged:
      return file + " is a damaged run file (" + found.reason + "): --resume does not replace it; " + give;
    case io::RunFileKind::Incomplete:
      return file + " is the file of a run that did not finish (complete = 0) under a complete run's name: --resume "
                    "does not replace it; " + give;
    case io::RunFileKind::Complete:
      return file + " is a complete run of another scene (the scene or its --set differ from this command's): "
                    "--resume does not replace it; " + give;
  }
  return "";
}

// A picture (movie frame, snapshot) that failed while the simulation went on,
// rethrown by the pipeline at the next frame: the frame event is over, so the
// state between two events can still be saved.
struct PicturesFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CheckpointCost {
  int count = 0;
  double seconds = 0;
  std::size_t bytes = 0;
};

}  // namespace

int run_scene(const RunJob& options, const std::atomic<bool>& stop) {
  scene::SceneFile file;
  try {
    file = scene::load_scene_file(options.scene, options.overrides, options.quality);
  } catch (const scene::ReadStopped& e) {  // a FIFO or terminal that never gave the scene
    report("run", e.what());
    return 128 + stop_signal();
  }
  const sim::Scene& scene = file.physics;
  const auto& output = file.output;
  const std::filesystem::path dir = options.out_dir;
  check_run_files(file, options.scene, dir);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw UsageError("cannot create the output folder " + dir.string() + ": " + error.message());

  const FolderLock lock(dir, options.wait_for_folder);
  const std::filesystem::path run_file = dir / output.hdf5, checkpoint_file = checkpoint_path(run_file);
  std::optional<io::Checkpoint> checkpoint;
  if (options.resume) {
    // A requeued job finds its work done; a file that is not this run's own
    // is never replaced but with --force.
    const io::RunFileStatus found = io::run_file_status(run_file);
    if (found.complete_run_of(file.text)) {
      if (!options.quiet) std::cout << "granmovie run: " << run_file.string() << " is complete already; nothing to do\n";
      return 0;
    }
    if (const std::string refusal = resume_refusal(run_file, found, options); !refusal.empty() && !options.force)
      throw UsageError(refusal);
    if (std::filesystem::exists(checkpoint_file, error)) try {
        checkpoint = checked_checkpoint(checkpoint_file, file, options);
      } catch (const UsageError&) {
        if (!options.force) throw;  // --force: start over instead
      }
  }
  // Starting afresh (no checkpoint to go on from): an earlier run's files
  // are refused, or with --force (and --resume) replaced.
  if (!checkpoint) claim_output_folder(file, dir, options.force || options.resume);

  std::unique_ptr<sim::Simulation> simulation;
  try {
    simulation = checkpoint ? sim::Simulation::restore(scene, checkpoint->state) : std::make_unique<sim::Simulation>(scene);
  } catch (const sim::SimulationError& e) {
    throw UsageError((checkpoint ? checkpoint_file.string() + ": " : options.scene.string() + ": initial state: ") + e.what());
  }

  // Pictures: snapshots (the last frame, and the frames nearest to the
  // requested times) and the movie, drawn on a second thread while the
  // simulation goes on. The movie file is opened now, so a bad path fails early.
  const bool snapshots = scene.frame_interval && !output.snapshot.empty();
  std::unique_ptr<MovieSink> movie;
  if (scene.frame_interval && !output.movie.empty())
    movie = std::make_unique<MovieSink>(dir / output.movie, file, output.movie_options);
  std::unique_ptr<render::Renderer> renderer;  // made on the worker thread, which owns its GL context
  // The snapshots are frames of the run's sequence: with a movie, of the
  // movie's own (the same colour range, labels and running means).
  render::FrameHistory snapshot_history;
  render::FrameHistory& history = movie ? movie->history() : snapshot_history;
  Frame last;
  auto draw = [&](const Frame& f) {
    if (!renderer) renderer = std::make_unique<render::Renderer>();
    if (snapshots) {
      for (std::size_t k = 0; k < output.snapshot_times.size(); ++k)
        if (std::abs(f.time - output.snapshot_times[k]) <= 0.5 * *scene.frame_interval * (1 + 1e-9))
          write_snapshot(*renderer, f, file.style, file.title, dir / numbered(output.snapshot, k), &history);
      last = f;
    }
    if (movie) movie->add(*renderer, f);
    // Without a movie the snapshots' history still sees every frame.
    else if (render::history_need(file.style) != render::HistoryNeed::None) history.observe(f, file.style);
  };
  std::unique_ptr<FramePipeline> pictures;
  if (snapshots || movie) pictures = std::make_unique<FramePipeline>(draw);
  // Going on from a checkpoint: the movie is made again from the frames
  // stored before it (the checkpoint's frames; any after it are made again).
  if (checkpoint && pictures) {
    const io::RunReader stored(std::filesystem::path(run_file.string() + ".partial"));
    for (std::uint64_t k = 0; k < checkpoint->frames; ++k) pictures->push(stored.frame(k));
  }
  std::unique_ptr<io::RunWriter> writer =
      checkpoint ? std::make_unique<io::RunWriter>(run_file, file, io::RunWriter::Resume{checkpoint->frames, checkpoint->resumes + 1})
                 : [&] {
                     const Frame first = simulation->frame();
                     return std::make_unique<io::RunWriter>(run_file, file, first.species, first.disk_radius, first.disk_mass);
                   }();

  // Checkpoints: every checkpoint_interval seconds of wall time, and when stopped.
  CheckpointCost cost;
  const auto save_checkpoint = [&](bool finished) {
    const auto start = std::chrono::steady_clock::now();
    writer->sync();
    io::Checkpoint c;
    c.finished = finished;
    c.scene = file.text;
    c.frames = writer->frames();
    c.resumes = checkpoint ? checkpoint->resumes + 1 : 0;
    c.wall_seconds = simulation->stats().wall_seconds;
    c.state = simulation->save_state();
    cost.bytes = c.state.size();
    io::write_checkpoint(checkpoint_file, c);
    cost.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++cost.count;
  };
  const auto save = [&] { save_checkpoint(false); };
  const auto save_finished = [&] { save_checkpoint(true); };

  ProgressLine line(!options.quiet, options.progress_every);
  sim::RunCallbacks callbacks;
  if (scene.frame_interval) callbacks.frame = [&](const Frame& f) {
    writer->write_frame(f);
    if (pictures) try {
        pictures->push(f);
      } catch (const std::exception& e) {
        throw PicturesFailed(e.what());
      }
  };
  callbacks.progress = [&](const sim::Progress& p) { line.show(progress_text(p)); };
  callbacks.stop = &stop;
  callbacks.checkpoint = save;
  callbacks.checkpoint_interval = output.checkpoint_interval;

  // A checkpoint of a finished simulation (its pictures had failed) has only
  // the pictures left to make: the stored frames above.
  sim::RunStatus status = sim::RunStatus::Completed;
  try {
    if (!checkpoint || !checkpoint->finished) status = simulation->run(callbacks);
  } catch (const PicturesFailed& e) {
    // Kept as a stopped run is: --resume goes on from here, pictures and all.
    line.clear();
    std::string kept;
    try {
      save();
      const auto partial = writer->finish(simulation->profiles(), simulation->series(), simulation->stats(), false);
      kept = "; the run so far is in " + partial.string() + " (complete = 0): the same command with --resume goes on from " +
             checkpoint_file.string();
    } catch (const std::exception& also) {
      kept = std::string("; the run so far could not be kept: ") + also.what();
    }
    throw io::IoError(e.what() + kept);
  }
  line.clear();
  if (status == sim::RunStatus::Completed) {
    // The pictures first: the run file is marked complete (and moved to its
    // name) only once every file the scene asks for is written.
    std::filesystem::path movie_file;
    try {
      if (pictures) pictures->finish();
      if (movie) movie_file = movie->finish();
      if (snapshots && last.size() > 0)  // the workers are done
        write_snapshot(*renderer, last, file.style, file.title, dir / output.snapshot, &history);
    } catch (const std::exception& e) {
      // The simulation's results are kept, under the partial name, with a
      // checkpoint of its end: --resume then makes the pictures only.
      std::string kept;
      try {
        save_finished();
        const auto partial = writer->finish(simulation->profiles(), simulation->series(), simulation->stats(), false);
        kept = "; the simulation is complete and its results are in " + partial.string() +
               " (complete = 0): the same command with --resume makes the pictures without simulating again";
      } catch (const std::exception& also) {
        kept = std::string("; the simulation's results could not be kept either: ") + also.what();
      }
      throw io::IoError(e.what() + kept);
    }
    const auto written = writer->finish(simulation->profiles(), simulation->series(), simulation->stats(), true);
    std::filesystem::remove(checkpoint_file, error);
    std::filesystem::remove(checkpoint_file.string() + ".new", error);  // left by a kill while writing one
    if (!options.quiet) {
      print_summary(*simulation, file.physics, simulation->stats(), written);
      if (movie) std::cout << "  wrote " << movie_file.string() << " (" << movie->frames() << " frames)\n";
      if (cost.count > 0)
        std::cout << "  checkpoints " << cost.count << " (" << static_cast<double>(cost.bytes) / 1e6 << " MB, "
                  << 1e3 * cost.seconds / cost.count << " ms each)\n";
      if (checkpoint) std::cout << "  resumed " << checkpoint->resumes + 1 << " times\n";
      if (checkpoint && checkpoint->finished)
        std::cout << "  the simulation had finished: the pictures were made from the stored frames\n";
    }
    return 0;
  }
  if (status == sim::RunStatus::Stopped) save();
  const auto written = writer->finish(simulation->profiles(), simulation->series(), simulation->stats(), false);
  if (status != sim::RunStatus::Stopped) {  // nothing to go on from
    std::filesystem::remove(checkpoint_file, error);
    std::filesystem::remove(checkpoint_file.string() + ".new", error);  // left by a kill while writing one
  }
  if (pictures) pictures->finish();
  std::filesystem::path movie_file;
  // A stopped or collapsed run's movie plays up to its last frame, under its ".partial" name.
  if (movie) movie_file = movie->finish_partial();
  if (status == sim::RunStatus::Collapsed) {
    const auto& c = simulation->collapse();
    std::ostringstream msg;
    msg << options.scene.string() << ": inelastic collapse at t = " << c.time << " s: " << c.collisions << " collisions "
        << (c.window > 0 ? "in " + std::to_string(c.window) + " s of simulated time" : std::string("with the clock stalled"))
        << " (mean free path " << c.free_path << " of the smallest radius): collisions per unit time diverge and the run "
        << "cannot go on. Use the TC model: set [collisions] tc, the time after a collision during which "
        << "a disk's next collisions are elastic, e.g. tc = " << 0.02 * c.initial_free_time
        << " (2 % of the initial mean free time by Enskog, " << c.initial_free_time
        << " s). The partial run is in " << written.string() << " (attribute complete = 0)";
    report("run", msg.str());
    return 3;
  }
  std::ostringstream msg;
  msg << "stopped at t = " << simulation->time() << " s; the partial run is in " << written.string()
      << " (attribute complete = 0)";
  if (movie) msg << "; " << movie_file.string() << " holds the " << movie->frames() << " frames made";
  msg << "; the same command with --resume goes on from " << checkpoint_file.string();
  report("run", msg.str());
  return 128 + stop_signal();
}

}  // namespace granmovie::tools
