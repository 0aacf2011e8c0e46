// granmovie movie RUN.h5 -o OUT.mp4 [--fps F] [--crf C] [--preset P] [--tune T] [--overlay O] [--set render.key=value]...
// Re-renders the stored frames of a run into a movie.

#include <filesystem>
#include <iostream>
#include <memory>
#include <new>
#include <stdexcept>

#include "commands.hpp"
#include "figures.hpp"
#include "granmovie/files/output_files.hpp"
#include "granmovie/io/run_reader.hpp"
#include "run_files.hpp"
#include "terminal.hpp"

namespace granmovie::tools {
namespace {

struct MovieOptions {
  std::string run, output;
  std::optional<double> fps;
  std::optional<int> crf;
  std::optional<std::string> preset, tune, overlay;
  std::vector<std::string> overrides;
};

int make_movie(const MovieOptions& o) {
  check_look_overrides(o.overrides, scene::LookUse::Movie);
  std::vector<std::string> overrides = o.overrides;
  if (o.overlay) overrides.push_back("output.overlay=\"" + *o.overlay + "\"");
  io::RunReader run(o.run, overrides);
  warn_if_incomplete("movie", run, o.run);
  const auto& times = run.frame_times();
  if (times.empty()) throw UsageError(o.run + ": " + no_frames_reason(run));
  auto options = run.scene().output.movie_options;
  if (o.fps) options.fps = *o.fps;
  if (o.crf) options.crf = *o.crf;
  if (o.preset) options.preset = *o.preset;
  if (o.tune) options.tune = *o.tune;
  render::check_movie_options(o.output, options);
  files::CommandFiles checked;
  checked.input("the run file", o.run);
  checked.output("-o", o.output);
  checked.check();
  render::Renderer renderer;
  MovieSink movie(o.output, run.scene(), options);
  const auto& stop = install_stop_handlers();
  ProgressLine line(true);
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (stop) break;
    try {
      movie.add(renderer, run.frame(k));
    } catch (const std::bad_alloc&) {
      throw;  // main says "out of memory" best
    } catch (const std::exception& e) {
      // A frame that cannot be read (a damaged file) or drawn: the movie so
      // far is closed under its ".partial" name, and the message says so;
      // with no frame in it, nothing is left.
      line.clear();
      const auto frames = movie.frames();
      auto partial = render::movie_partial_path(o.output);
      std::string kept;
      try {
        partial = movie.finish_partial();
        if (frames > 0) kept = "; " + partial.string() + " plays the " + std::to_string(frames) + " frames before it";
      } catch (const std::exception& also) {
        if (frames > 0) kept = "; closing the movie of the frames before it failed too: " + std::string(also.what());
      }
      if (frames == 0) {
        std::error_code ignored;
        std::filesystem::remove(partial, ignored);
      }
      throw std::runtime_error(e.what() + kept);
    }
    if (k % 16 == 0) line.show("frame " + std::to_string(k + 1) + " / " + std::to_string(times.size()));
  }
  line.clear();
  const auto written = stop ? movie.finish_partial() : movie.finish();
  if (stop) {
    report("movie", "stopped after " + std::to_string(movie.frames()) + " frames; " + written.string() +
                        " plays up to there");
    return 128 + stop_signal();
  }
  return 0;
}

}  // namespace

Command add_movie_command(CLI::App& app) {
  auto o = std::make_shared<MovieOptions>();
  CLI::App* cmd = app.add_subcommand("movie", "Render the stored frames of a run into a movie (MP4 or GIF)");
  cmd->add_option("run", o->run, "Run file (HDF5)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "Movie file: .mp4, .mkv, .mov (H.264) or .gif")->required();
  cmd->add_option("--fps", o->fps, "Frames per second (default: the scene's output.fps)");
  cmd->add_option("--crf", o->crf, "H.264 quality, 0 (lossless) to 51 (default 18)");
  cmd->add_option("--preset", o->preset, "libx264 preset, ultrafast ... placebo (default ultrafast)");
  cmd->add_option("--tune", o->tune, "libx264 tune: none, animation, stillimage, film, ... (default: the scene's output.tune)");
  cmd->add_option("--overlay", o->overlay, "Text on the frames: none, time, title, both (default: the scene's output.overlay)")
      ->check(CLI::IsMember({"none", "time", "title", "both"}));
  cmd->add_option("--set", o->overrides, "Override a key of the look: render.*, species.NAME.color, title, output.overlay, "
                  "output.overlay_position, output.overlay_opacity, output.layout");
  return [o] { return make_movie(*o); };
}

}  // namespace granmovie::tools
