// granmovie run SCENE.toml [-o DIR] [--set table.key=value]... [--quality Q] [--quiet]
// Simulates a scene and writes DIR/<output.hdf5> (docs/run-file.md), and the
// snapshots and movie the scene asks for.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "figures.hpp"
#include "frame_pipeline.hpp"
#include "granmovie/io/run_writer.hpp"
#include "granmovie/scene/scene_file.hpp"
#include "granmovie/sim/initial_state.hpp"
#include "granmovie/sim/simulation.hpp"
#include "terminal.hpp"

namespace granmovie::tools {
namespace {

struct RunOptions {
  std::string scene;
  std::string out_dir = ".";
  std::vector<std::string> overrides;
  std::string quality = "paper";
  bool quiet = false;
  bool force = false;
};

// The files a run of this scene writes in DIR. Another run's files there are
// never mixed with this one's: without --force an existing one is refused,
// with it every one is removed before the run starts.
std::vector<std::filesystem::path> run_outputs(const scene::SceneFile& file, const std::filesystem::path& dir) {
  const auto& out = file.output;
  std::vector<std::filesystem::path> paths{dir / out.hdf5, dir / (out.hdf5 + ".partial")};
  if (!out.movie.empty()) {
    paths.push_back(dir / out.movie);
    paths.push_back(render::movie_partial_path(dir / out.movie));
  }
  if (!out.snapshot.empty()) {
    paths.push_back(dir / out.snapshot);
    for (std::size_t k = 0; k < out.snapshot_times.size(); ++k) paths.push_back(dir / numbered(out.snapshot, k));
  }
  return paths;
}

void claim_output_folder(const scene::SceneFile& file, const std::filesystem::path& dir, bool force) {
  for (const auto& path : run_outputs(file, dir)) {
    std::error_code error;
    if (!std::filesystem::exists(std::filesystem::symlink_status(path, error))) continue;
    if (!force)
      throw UsageError(dir.string() + " already holds " + path.filename().string() +
                       " from an earlier run: choose another -o folder, or give --force to replace that run's files");
    std::filesystem::remove(path, error);
    if (error) throw UsageError("cannot remove " + path.string() + ": " + error.message());
  }
}

// Quality presets: points on the cost-against-error curves of the trade-off
// report (tools/bench/tradeoffs, docs/performance.md). "paper" is the scene as written (the
// paper scenes' durations hold errors of rho_L near 3 % of its peak); the
// others shorten the recording, errors growing as 1/sqrt(duration):
//   standard  duration / 4                                  (errors x 2)
//   draft     duration / 16, warm-up / 2, frame interval x 2 (errors x 4)
// Keys given with --set win over the preset.
std::vector<std::string> quality_overrides(const sim::Scene& scene, const std::string& quality,
                                           const std::vector<std::string>& user) {
  auto given = [&](const std::string& key) {
    return std::any_of(user.begin(), user.end(), [&](const std::string& o) { return o.rfind(key + "=", 0) == 0; });
  };
  std::vector<std::string> out;
  auto set = [&](const std::string& key, double value) {
    if (given(key)) return;
    char digits[32];
    const auto end = std::to_chars(digits, digits + sizeof digits, value).ptr;  // shortest exact form
    out.push_back(key + "=" + std::string(digits, end));
  };
  // (The scene was loaded with the user's --set: a given duration is final.)
  const double duration = given("run.duration") ? scene.duration : scene.duration / (quality == "draft" ? 16 : 4);
  set("run.duration", duration);
  // Sampling intervals may not exceed the duration.
  double frames = scene.frame_interval.value_or(0) * (quality == "draft" ? 2 : 1);
  if (scene.frame_interval && (quality == "draft" || frames > duration)) set("frames.interval", std::min(frames, duration));
  if (scene.profiles && scene.profiles->interval > duration) set("profiles.interval", duration);
  if (scene.series_interval && *scene.series_interval > duration) set("series.interval", duration);
  if (quality == "draft") set("run.warmup", scene.warmup / 2);
  out.insert(out.end(), user.begin(), user.end());
  return out;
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

void print_summary(const sim::Simulation& simulation, const sim::RunStats& s, const std::filesystem::path& file) {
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
  out << "\n  wrote " << file.string() << '\n';
  std::cout << out.str();
}

int run(const RunOptions& options) {
  scene::SceneFile file = scene::load_scene_file(options.scene, options.overrides);
  if (options.quality != "paper")
    file = scene::load_scene_file(options.scene, quality_overrides(file.physics, options.quality, options.overrides));
  const sim::Scene& scene = file.physics;
  const auto& output = file.output;
  const std::filesystem::path dir = options.out_dir;
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw UsageError("cannot create the output folder " + dir.string() + ": " + error.message());

  claim_output_folder(file, dir, options.force);

  std::unique_ptr<sim::Simulation> simulation;
  try {
    simulation = std::make_unique<sim::Simulation>(scene);
  } catch (const sim::SimulationError& e) {
    throw UsageError(options.scene + ": initial state: " + e.what());
  }
  io::RunWriter writer(dir / output.hdf5, file, simulation->frame().species);

  // Pictures: snapshots (the last frame, and the frames nearest to the
  // requested times) and the movie, drawn on a second thread while the
  // simulation goes on. The movie file is opened now, so a bad path fails early.
  const bool snapshots = scene.frame_interval && !output.snapshot.empty();
  std::unique_ptr<MovieSink> movie;
  if (scene.frame_interval && !output.movie.empty())
    movie = std::make_unique<MovieSink>(dir / output.movie, file, output.movie_options);
  std::unique_ptr<render::Renderer> renderer;  // made on the worker thread, which owns its GL context
  Frame last;
  auto draw = [&](const Frame& f) {
    if (!renderer) renderer = std::make_unique<render::Renderer>();
    if (snapshots) {
      for (std::size_t k = 0; k < output.snapshot_times.size(); ++k)
        if (std::abs(f.time - output.snapshot_times[k]) <= 0.5 * *scene.frame_interval * (1 + 1e-9))
          write_snapshot(*renderer, f, file.style, file.title, dir / numbered(output.snapshot, k));
      last = f;
    }
    if (movie) movie->add(*renderer, f);
  };
  std::unique_ptr<FramePipeline> pictures;
  if (snapshots || movie) pictures = std::make_unique<FramePipeline>(draw);

  const auto& stop = install_stop_handlers();
  ProgressLine line(!options.quiet);
  sim::RunCallbacks callbacks;
  if (scene.frame_interval) callbacks.frame = [&](const Frame& f) {
    writer.write_frame(f);
    if (pictures) pictures->push(f);
  };
  callbacks.progress = [&](const sim::Progress& p) { line.show(progress_text(p)); };
  callbacks.stop = &stop;

  const sim::RunStatus status = simulation->run(callbacks);
  line.clear();
  const bool complete = status == sim::RunStatus::Completed;
  const auto written = writer.finish(simulation->profiles(), simulation->series(), simulation->stats(), complete);
  if (pictures) pictures->finish();
  std::filesystem::path movie_file;
  // A stopped or collapsed run's movie plays up to its last frame, under its ".partial" name.
  if (movie) movie_file = complete ? movie->finish() : movie->finish_partial();
  if (status == sim::RunStatus::Collapsed) {
    const auto& c = simulation->collapse();
    std::ostringstream msg;
    msg << options.scene << ": inelastic collapse at t = " << c.time << " s: " << c.collisions << " collisions "
        << (c.window > 0 ? "in " + std::to_string(c.window) + " s of simulated time" : std::string("with the clock stalled"))
        << " (mean free path " << c.free_path << " of the smallest radius): collisions per unit time diverge and the run "
        << "cannot go on. Use the TC model: set [collisions] tc, the time after a collision during which "
        << "a disk's next collisions are elastic, e.g. tc = " << 0.02 * c.initial_free_time
        << " (2 % of the initial mean free time by Enskog, " << c.initial_free_time
        << " s). The partial run is in " << written.string() << " (attribute complete = 0)";
    report("run", msg.str());
    return 3;
  }
  if (!complete) {
    std::ostringstream msg;
    msg << "stopped at t = " << simulation->time() << " s; the partial run is in " << written.string()
        << " (attribute complete = 0)";
    if (movie) msg << "; " << movie_file.string() << " holds the " << movie->frames() << " frames made";
    report("run", msg.str());
    return 128 + stop_signal();
  }

  if (snapshots && last.size() > 0)  // the workers are done
    write_snapshot(*renderer, last, file.style, file.title, dir / output.snapshot);
  if (!options.quiet) {
    print_summary(*simulation, simulation->stats(), written);
    if (movie) std::cout << "  wrote " << movie_file.string() << " (" << movie->frames() << " frames)\n";
  }
  return 0;
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Simulate a scene and write its run file (HDF5)");
  cmd->add_option("scene", options->scene, "Scene file (TOML)")->required();
  cmd->add_option("-o,--output", options->out_dir, "Output folder (created if missing)");
  cmd->add_option("--set", options->overrides, "Override a scene key: table.key=value (repeatable)");
  cmd->add_option("--quality", options->quality,
                  "paper: the scene as written; standard: duration / 4; draft: duration / 16, warm-up / 2, "
                  "frame interval x 2")
      ->check(CLI::IsMember({"draft", "standard", "paper"}));
  cmd->add_flag("-q,--quiet", options->quiet, "No progress and no summary");
  cmd->add_flag("--force", options->force,
                "Replace the files of an earlier run in the output folder (without it, they are refused)");
  return [options] { return run(*options); };
}

}  // namespace granmovie::tools
