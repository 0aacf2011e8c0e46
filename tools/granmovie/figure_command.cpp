// granmovie figure RUN.h5... -o FIGURE.png [--labels L...] [--columns C] [--size PX] [--set render.key=value]...
// The last frame of each run, side by side in a grid, each labelled (Figure 1).

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "granmovie/files/output_files.hpp"
#include "figures.hpp"
#include "granmovie/io/run_reader.hpp"
#include "run_files.hpp"

namespace granmovie::tools {
namespace {

struct FigureOptions {
  std::vector<std::string> runs, labels, overrides;
  std::string output;
  int columns = 2;
  int size = 512;
};

std::string default_label(const scene::SceneFile& scene) {
  std::ostringstream out;
  out << "r = " << scene.physics.restitution;
  return out.str();
}

int figure(const FigureOptions& o) {
  if (!o.labels.empty() && o.labels.size() != o.runs.size())
    throw UsageError(std::to_string(o.labels.size()) + " labels for " + std::to_string(o.runs.size()) + " runs");
  check_look_overrides(o.overrides, scene::LookUse::Figure);
  files::CommandFiles checked;
  for (const auto& run : o.runs) checked.input("the run file", run);
  checked.output("-o", o.output);
  checked.check();
  render::Renderer renderer;
  std::vector<render::Image> panels;
  std::vector<std::string> labels;
  for (std::size_t k = 0; k < o.runs.size(); ++k) {
    io::RunReader run(o.runs[k], o.overrides);
    warn_if_incomplete("figure", run, o.runs[k]);
    if (run.frame_times().empty()) throw UsageError(o.runs[k] + ": " + no_frames_reason(run));
    auto style = run.scene().style;
    const auto& physics = run.scene().physics;
    style.height = std::clamp(static_cast<int>(std::lround(o.size * physics.height / physics.width)), 1,
                              render::max_image_side);
    style.width = o.size;
    panels.push_back(renderer.render(run.frame(run.frame_times().size() - 1), style));
    labels.push_back(o.labels.empty() ? default_label(run.scene()) : o.labels[k]);
  }
  render::write_png(o.output, labelled_grid(panels, labels, o.columns), png_options("granmovie figure", 0));
  return 0;
}

}  // namespace

Command add_figure_command(CLI::App& app) {
  auto o = std::make_shared<FigureOptions>();
  CLI::App* cmd = app.add_subcommand("figure", "Compose the last frames of runs into a labelled grid (Figure 1)");
  cmd->add_option("runs", o->runs, "Run files (HDF5)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "Output PNG")->required()->check(png_output);
  cmd->add_option("--labels", o->labels, "One label per run (default: r = restitution)");
  cmd->add_option("--columns", o->columns, "Panels per row")->check(CLI::Range(1, 16));
  cmd->add_option("--size", o->size, "Panel width (px)")->check(CLI::Range(16, 8192));
  cmd->add_option("--set", o->overrides, "Override a key of every panel's look: render.* (but the size), "
                  "species.NAME.color, output.layout");
  return [o] { return figure(*o); };
}

}  // namespace granmovie::tools
