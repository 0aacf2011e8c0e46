#include "figures.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <stdexcept>

#include "granmovie/io/run_writer.hpp"
#include "granmovie/render/text.hpp"

namespace granmovie::tools {

render::RenderStyle style_of(const sim::RenderSpec& spec) {
  render::RenderStyle s;
  s.width = spec.width;
  s.height = spec.height;
  s.background = spec.background;
  s.reservoir_color = spec.reservoir_color;
  s.reservoir_width = spec.reservoir_width;
  s.outline = spec.outline;
  s.outline_width = spec.outline_width;
  s.antialias = spec.antialias;
  return s;
}

render::PngOptions png_options(const Frame& frame, int compression) {
  render::PngOptions o;
  o.compression = compression;
  char time[64];
  std::snprintf(time, sizeof time, "%.9g s", frame.time);
  o.text = {{"Title", frame.title}, {"Time", time}, {"Software", "granmovie " + io::program_version()}};
  return o;
}

void write_snapshot(render::Renderer& renderer, const Frame& frame, const sim::RenderSpec& spec,
                    const std::filesystem::path& path) {
  render::write_png(path, renderer.render(frame, style_of(spec)), png_options(frame));
}

render::Image labelled_grid(const std::vector<render::Image>& panels, const std::vector<std::string>& labels,
                            int columns) {
  if (panels.empty()) return {};
  const int w = panels.front().width, h = panels.front().height;
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  const int font_size = std::max(12, w / 20);
  const render::Font font(render::default_font_path(), font_size);
  const int label_h = font.line_height() + font_size / 3, gap = std::max(4, w / 40);
  render::Image out(columns * w + (columns + 1) * gap, rows * (h + label_h) + (rows + 1) * gap);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const int col = static_cast<int>(k) % columns, row = static_cast<int>(k) / columns;
    const int x = gap + col * (w + gap), y = gap + row * (h + label_h + gap);
    if (k < labels.size()) font.draw(out, x + (w - font.text_width(labels[k])) / 2, y, labels[k], {0, 0, 0});
    render::blit(out, panels[k], x, y + label_h);
  }
  return out;
}

render::MovieOptions movie_options(const sim::OutputSpec& output) {
  render::MovieOptions o;
  o.fps = output.fps;
  o.crf = output.crf;
  o.preset = output.preset;
  return o;
}

MovieSink::MovieSink(const std::filesystem::path& path, const sim::Scene& scene, const render::MovieOptions& options)
    : style_(style_of(scene.render)),
      overlay_(scene.output.overlay),
      font_(overlay_ == "none" ? nullptr
                               : std::make_unique<render::Font>(render::default_font_path(),
                                                                std::max(12, scene.render.height / 32))),
      encoder_(path, scene.render.width, scene.render.height, options) {}

void MovieSink::add(render::Renderer& renderer, const Frame& frame) {
  render::Image& image = image_;
  renderer.render(frame, style_, image);
  if (font_) {
    std::string text;
    if (overlay_ == "time" || overlay_ == "both") {
      char buffer[64];
      std::snprintf(buffer, sizeof buffer, "t = %.3f s", frame.time);
      text = buffer;
    }
    if ((overlay_ == "title" || overlay_ == "both") && !frame.title.empty())
      text = text.empty() ? frame.title : frame.title + "   " + text;
    const int margin = font_->line_height() / 3;
    // A white plate under the text keeps it readable over disks.
    const int w = font_->text_width(text) + 2 * margin, h = font_->line_height() + margin;
    render::Image plate(std::min(w, image.width), std::min(h, image.height), Rgb{255, 255, 255});
    render::blit(image, plate, 0, 0);
    font_->draw(image, margin, margin / 2, text, Rgb{0, 0, 0});
  }
  encoder_.add(image);
}

std::filesystem::path MovieSink::finish() { return encoder_.finish(); }

std::filesystem::path numbered(const std::string& pattern, std::size_t k) {
  if (const auto at = pattern.find('%'); at != std::string::npos) {
    // Only one %d or %0Nd is allowed: the pattern is never used as a format string.
    std::size_t end = at + 1;
    int width = 0;
    while (end < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[end])))
      width = width * 10 + (pattern[end++] - '0');
    if (end >= pattern.size() || pattern[end] != 'd' || pattern.find('%', end) != std::string::npos || width > 12)
      throw std::invalid_argument("output pattern \"" + pattern + "\": expected one %d or %0Nd");
    std::string number = std::to_string(k);
    if (static_cast<int>(number.size()) < width) number.insert(0, static_cast<std::size_t>(width) - number.size(), '0');
    return pattern.substr(0, at) + number + pattern.substr(end + 1);
  }
  std::filesystem::path p(pattern);
  return p.parent_path() / (p.stem().string() + "_" + std::to_string(k) + p.extension().string());
}

}  // namespace granmovie::tools
