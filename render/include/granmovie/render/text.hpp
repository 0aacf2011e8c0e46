#pragma once
// Text set with FreeType into images (figure labels, movie overlays).

#include <filesystem>
#include <memory>
#include <string>

#include "granmovie/render/error.hpp"
#include "granmovie/render/image.hpp"

namespace granmovie::render {

class Font {
 public:
  Font(const std::filesystem::path& file, int pixel_size);  // throws RenderError
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  int text_width(const std::string& text) const;  // px; UTF-8 text (a byte that is not UTF-8: Latin-1)
  int line_height() const;
  int ascender() const;  // px from a line's top to its baseline
  // Draws text with its top-left corner at (x, y), anti-aliased over the image.
  void draw(Image& image, int x, int y, const std::string& text, Rgb color) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The font shipped with granmovie (assets/fonts/DejaVuSans.ttf), found next to
// the executable's source tree or through GRANMOVIE_ASSETS.
std::filesystem::path default_font_path();

}  // namespace granmovie::render
