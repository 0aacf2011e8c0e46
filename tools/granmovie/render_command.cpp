// granmovie render RUN.h5 [--frame K | --time T | --all] -o OUT.png|PATTERN [--set render.key=value]...
// Re-renders stored frames without simulating.

#include <cmath>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "figures.hpp"
#include "granmovie/io/run_reader.hpp"
#include "granmovie/render/renderer.hpp"

namespace granmovie::tools {
namespace {

struct RenderOptions {
  std::string run;
  std::optional<std::size_t> frame;
  std::optional<double> time;
  bool all = false;
  std::string output;
  std::vector<std::string> overrides;
};

int render_frames(const RenderOptions& o) {
  for (const auto& s : o.overrides)
    if (s.rfind("render.", 0) != 0 && s.rfind("title=", 0) != 0 && s.rfind("species.", 0) != 0) {
      std::cerr << "granmovie render: --set " << s << ": only render.*, species.*.color and title can change here\n";
      return 2;
    }
  io::RunReader run(o.run, o.overrides);
  const auto& times = run.frame_times();
  if (times.empty()) {
    std::cerr << "granmovie render: " << o.run << ": the run has no frames (its scene has no [frames] table)\n";
    return 2;
  }
  std::vector<std::size_t> which;
  if (o.all) {
    for (std::size_t k = 0; k < times.size(); ++k) which.push_back(k);
  } else if (o.time) {
    // The stored frame nearest in time.
    std::size_t best = 0;
    for (std::size_t k = 1; k < times.size(); ++k)
      if (std::abs(times[k] - *o.time) < std::abs(times[best] - *o.time)) best = k;
    which.push_back(best);
  } else {
    const std::size_t k = o.frame.value_or(times.size() - 1);
    if (k >= times.size()) {
      std::cerr << "granmovie render: --frame " << k << ": the run has frames 0 to " << times.size() - 1 << '\n';
      return 2;
    }
    which.push_back(k);
  }
  render::Renderer renderer;
  for (std::size_t k : which) {
    const auto path = o.all ? numbered(o.output, k) : std::filesystem::path(o.output);
    write_snapshot(renderer, run.frame(k), run.scene().render, path);
  }
  return 0;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render stored frames of a run file to PNG");
  cmd->add_option("run", o->run, "Run file (HDF5)")->required()->check(CLI::ExistingFile);
  auto* frame = cmd->add_option("--frame", o->frame, "Frame index (default: the last)");
  auto* time = cmd->add_option("--time", o->time, "Simulated time (s): the nearest stored frame");
  auto* all = cmd->add_flag("--all", o->all, "Every frame; OUT is a pattern such as snap_%04d.png");
  frame->excludes(time)->excludes(all);
  time->excludes(all);
  cmd->add_option("-o,--output", o->output, "Output PNG (or pattern with --all)")->required();
  cmd->add_option("--set", o->overrides, "Override render.key=value (size, colours)");
  return [o] { return render_frames(*o); };
}

}  // namespace granmovie::tools
