#pragma once
// Glue between scenes and the renderer: styles from [render], PNG metadata,
// and the labelled grid of Figure 1.

#include <filesystem>
#include <string>
#include <vector>

#include "granmovie/frame.hpp"
#include "granmovie/render/image.hpp"
#include "granmovie/render/png_file.hpp"
#include "granmovie/render/renderer.hpp"
#include "granmovie/sim/scene.hpp"

namespace granmovie::tools {

render::RenderStyle style_of(const sim::RenderSpec& spec);
render::PngOptions png_options(const Frame& frame, int compression = 1);
// Renders a frame and writes it as PNG.
void write_snapshot(render::Renderer& renderer, const Frame& frame, const sim::RenderSpec& spec,
                    const std::filesystem::path& path);
// Panels in a grid (columns given), each with its label set above it.
render::Image labelled_grid(const std::vector<render::Image>& panels, const std::vector<std::string>& labels,
                            int columns);
// "snap_%04d.png" with k -> "snap_0007.png"; a name without '%' gets "_k" before the extension.
std::filesystem::path numbered(const std::string& pattern, std::size_t k);

}  // namespace granmovie::tools
