// granmovie render RUN.h5 [--frame K | --time T | --all] -o OUT.png|PATTERN [--set render.key=value]...
// Re-renders stored frames without simulating.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <new>
#include <stdexcept>

#include "commands.hpp"
#include "figures.hpp"
#include "granmovie/files/output_files.hpp"
#include "granmovie/io/run_reader.hpp"
#include "granmovie/render/frame_history.hpp"
#include "granmovie/render/renderer.hpp"
#include "run_files.hpp"
#include "terminal.hpp"

namespace granmovie::tools {
namespace {

struct RenderOptions {
  std::string run;
  std::optional<long long> frame;
  std::optional<double> time;
  bool all = false;
  std::string output;
  std::vector<std::string> overrides;
};

int render_frames(const RenderOptions& o) {
  check_look_overrides(o.overrides, scene::LookUse::Render);
  io::RunReader run(o.run, o.overrides);
  warn_if_incomplete("render", run, o.run);
  const auto& times = run.frame_times();
  if (times.empty()) throw UsageError(o.run + ": " + no_frames_reason(run));
  std::vector<std::size_t> which;
  if (o.all) {
    for (std::size_t k = 0; k < times.size(); ++k) which.push_back(k);
  } else if (o.time) {
    which.push_back(nearest_frame(times, *o.time, "--time"));
  } else {
    const long long k = o.frame.value_or(static_cast<long long>(times.size()) - 1);
    if (k < 0 || static_cast<std::size_t>(k) >= times.size())
      throw UsageError("--frame " + std::to_string(k) + ": the run has frames 0 to " + std::to_string(times.size() - 1));
    which.push_back(static_cast<std::size_t>(k));
  }
  // Before a frame is drawn: no image over the run file, none into a special file.
  files::CommandFiles checked;
  checked.input("the run file", o.run);
  for (std::size_t k : which) checked.output("-o", o.all ? numbered(o.output, k) : std::filesystem::path(o.output));
  checked.check();
  render::Renderer renderer;
  const auto& stop = install_stop_handlers();
  // A frame looks as it does in the run's movie: the frames before it are
  // taken into the history first, as far as the style needs them (the
  // first, for an automatic colour range; all, for cluster labels and the
  // profiles' running mean).
  const auto& style = run.scene().style;
  render::FrameHistory history;
  const std::size_t before = history_frames_before(style, which.front());
  for (std::size_t k = 0; k < before; ++k) {
    if (stop) return 128 + stop_signal();
    history.observe(run.frame(k), style);
  }
  std::size_t written = 0;
  for (std::size_t k : which) {
    if (stop) {
      report("render", "stopped after " + std::to_string(k) + " of " + std::to_string(which.size()) + " frames");
      return 128 + stop_signal();
    }
    const auto path = o.all ? numbered(o.output, k) : std::filesystem::path(o.output);
    try {
      write_snapshot(renderer, run.frame(k), style, run.scene().title, path, &history);
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& e) {
      // With --all, the frames before are complete images: say which.
      if (written == 0) throw;
      throw std::runtime_error(std::string(e.what()) + "; the " + std::to_string(written) + " frames before it (" +
                               numbered(o.output, which.front()).string() + " to " +
                               numbered(o.output, which[written - 1]).string() + ") were written");
    }
    ++written;
  }
  return 0;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render stored frames of a run file to PNG");
  cmd->add_option("run", o->run, "Run file (HDF5)")->required()->check(CLI::ExistingFile);
  auto* frame = cmd->add_option("--frame", o->frame, "Frame index (default: the last)");
  auto* time = cmd->add_option("--time", o->time, "Simulated time (s): the nearest stored frame")
                   ->check([](const std::string& v) {
                     char* end = nullptr;
                     const double t = std::strtod(v.c_str(), &end);
                     return end != v.c_str() && *end == '\0' && std::isfinite(t) ? std::string() : "expected a finite time (s)";
                   });
  auto* all = cmd->add_flag("--all", o->all, "Every frame; OUT is a pattern such as snap_%04d.png");
  frame->excludes(time)->excludes(all);
  time->excludes(all);
  cmd->add_option("-o,--output", o->output, "Output PNG (or pattern with --all)")->required()->check(png_output);
  cmd->add_option("--set", o->overrides, "Override a key of the look: render.*, species.NAME.color, title, output.layout");
  return [o] { return render_frames(*o); };
}

}  // namespace granmovie::tools
