#include "figures.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <stdexcept>

#include "commands.hpp"
#include "granmovie/io/run_writer.hpp"
#include "granmovie/render/text.hpp"
#include "granmovie/scene/look_overrides.hpp"

namespace granmovie::tools {

render::PngOptions png_options(const std::string& title, double time, int compression) {
  render::PngOptions o;
  o.compression = compression;
  char text[64];
  std::snprintf(text, sizeof text, "%.9g s", time);
  o.text = {{"Title", title}, {"Time", text}, {"Software", "granmovie " + io::program_version()}};
  return o;
}

void write_snapshot(render::Renderer& renderer, const Frame& frame, const render::RenderStyle& style,
                    const std::string& title, const std::filesystem::path& path, render::FrameHistory* history) {
  render::Image image;
  renderer.render(frame, style, image, history);
  render::write_png(path, image, png_options(title, frame.time));
}

render::Image labelled_grid(const std::vector<render::Image>& panels, const std::vector<std::string>& labels,
                            int columns) {
  if (panels.empty()) return {};
  // Panels of boxes of other shapes differ in height (a tall bed beside a
  // square box): every column is as wide as the widest panel, every row as
  // tall as its tallest, and each panel sits centred under its label at the
  // top of its cell. Panels of one size tile exactly as they always did.
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  int w = 0;
  std::vector<int> row_h(static_cast<std::size_t>(rows), 0);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    w = std::max(w, panels[k].width);
    auto& h = row_h[k / static_cast<std::size_t>(columns)];
    h = std::max(h, panels[k].height);
  }
  const int font_size = std::max(12, w / 20);
  const render::Font font(render::default_font_path(), font_size);
  const int label_h = font.line_height() + font_size / 3, gap = std::max(4, w / 40);
  std::vector<int> row_y(static_cast<std::size_t>(rows), gap);
  for (std::size_t r = 1; r < row_y.size(); ++r) row_y[r] = row_y[r - 1] + row_h[r - 1] + label_h + gap;
  render::Image out(columns * w + (columns + 1) * gap, row_y.back() + row_h.back() + label_h + gap);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const int col = static_cast<int>(k) % columns;
    const int x = gap + col * (w + gap), y = row_y[k / static_cast<std::size_t>(columns)];
    if (k < labels.size()) font.draw(out, x + (w - font.text_width(labels[k])) / 2, y, labels[k], {0, 0, 0});
    render::blit(out, panels[k], x + (w - panels[k].width) / 2, y + label_h);
  }
  return out;
}

MovieSink::MovieSink(const std::filesystem::path& path, const scene::SceneFile& scene,
                     const render::MovieOptions& options)
    : style_(scene::movie_style(scene)),
      encoder_(path, render::page_size(style_).width, render::page_size(style_).height, options) {}

void MovieSink::add(render::Renderer& renderer, const Frame& frame) {
  renderer.render(frame, style_, image_, &history_);
  encoder_.add(image_);
}

std::filesystem::path MovieSink::finish() { return encoder_.finish(); }
std::filesystem::path MovieSink::finish_partial() { return encoder_.finish_partial(); }

std::filesystem::path numbered(const std::string& pattern, std::size_t k) {
  if (const auto at = pattern.find('%'); at != std::string::npos) {
    // Only one %d or %0Nd is allowed: the pattern is never used as a format string.
    std::size_t end = at + 1;
    int width = 0;
    while (end < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[end])))
      width = width * 10 + (pattern[end++] - '0');
    if (end >= pattern.size() || pattern[end] != 'd' || pattern.find('%', end) != std::string::npos || width > 12)
      throw UsageError("output pattern \"" + pattern + "\": expected one %d or %0Nd");
    std::string number = std::to_string(k);
    if (static_cast<int>(number.size()) < width) number.insert(0, static_cast<std::size_t>(width) - number.size(), '0');
    return pattern.substr(0, at) + number + pattern.substr(end + 1);
  }
  std::filesystem::path p(pattern);
  return p.parent_path() / (p.stem().string() + "_" + std::to_string(k) + p.extension().string());
}

}  // namespace granmovie::tools
