#pragma once
// Glue between scene files and the renderer: PNG metadata, snapshots, the
// labelled grid of Figure 1, and movies with their text overlay.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "granmovie/frame.hpp"
#include "granmovie/render/frame_history.hpp"
#include "granmovie/render/image.hpp"
#include "granmovie/render/movie_encoder.hpp"
#include "granmovie/render/overlay.hpp"
#include "granmovie/render/png_file.hpp"
#include "granmovie/render/renderer.hpp"
#include "granmovie/render/text.hpp"
#include "granmovie/scene/scene_file.hpp"

namespace granmovie::tools {

// tEXt chunks of a figure: its title, the simulated time (s), the program.
render::PngOptions png_options(const std::string& title, double time, int compression = 1);
// Renders a frame and writes it as PNG; with a history, as a frame of that
// sequence (the movie's colour range, labels and running means).
void write_snapshot(render::Renderer& renderer, const Frame& frame, const render::RenderStyle& style,
                    const std::string& title, const std::filesystem::path& path, render::FrameHistory* history = nullptr);
// Panels in a grid (columns given), each with its label set above it.
render::Image labelled_grid(const std::vector<render::Image>& panels, const std::vector<std::string>& labels,
                            int columns);

// Frames rendered in a scene's movie style (scene::movie_style) and encoded, as one
// sequence: a colour means the same in every frame (render::FrameHistory).
class MovieSink {
 public:
  // Opens the movie file at once (so a bad path fails before the run starts).
  MovieSink(const std::filesystem::path& path, const scene::SceneFile& scene, const render::MovieOptions& options);
  void add(render::Renderer& renderer, const Frame& frame);
  std::filesystem::path finish();
  std::filesystem::path finish_partial();  // a stopped run's movie: keeps the ".partial" name
  long long frames() const { return encoder_.frames(); }
  // The movie's history, which a run's snapshots share so that they look
  // like the movie's frames.
  render::FrameHistory& history() { return history_; }

 private:
  render::RenderStyle style_;
  render::FrameHistory history_;
  render::MovieEncoder encoder_;
  render::Image image_;  // the frame being drawn, reused from frame to frame
};

// "snap_%04d.png" with k -> "snap_0007.png"; a name without '%' gets "_k" before the extension.
std::filesystem::path numbered(const std::string& pattern, std::size_t k);

}  // namespace granmovie::tools
