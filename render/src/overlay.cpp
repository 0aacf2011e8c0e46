#include "granmovie/render/overlay.hpp"

#include <algorithm>
#include <cstdio>

namespace granmovie::render {

std::optional<Overlay> parse_overlay(std::string_view text) {
  if (text == "none") return Overlay::None;
  if (text == "time") return Overlay::Time;
  if (text == "title") return Overlay::Title;
  if (text == "both") return Overlay::Both;
  return std::nullopt;
}

std::string overlay_text(Overlay overlay, double time, const std::string& title) {
  std::string text;
  if (overlay == Overlay::Time || overlay == Overlay::Both) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "t = %.3f s", time);
    text = buffer;
  }
  if ((overlay == Overlay::Title || overlay == Overlay::Both) && !title.empty())
    text = text.empty() ? title : title + "   " + text;
  return text;
}

void draw_overlay(Image& image, const Font& font, const std::string& text) {
  if (text.empty()) return;
  const int margin = font.line_height() / 3;
  const int w = font.text_width(text) + 2 * margin, h = font.line_height() + margin;
  blit(image, Image(std::min(w, image.width), std::min(h, image.height), Rgb{255, 255, 255}), 0, 0);
  font.draw(image, margin, margin / 2, text, Rgb{0, 0, 0});
}

}  // namespace granmovie::render
