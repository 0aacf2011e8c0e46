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

// DejaVu Sans, the font of every label: GRANMOVIE_ASSETS/fonts/DejaVuSans.ttf
// when that variable is set and the file exists, else the system's DejaVu Sans
// through fontconfig (Debian: fonts-dejavu-core), else the copy shipped in
// share/granmovie/fonts/ (data_files.hpp). Throws RenderError when none is found.
std::filesystem::path default_font_path();

}  // namespace granmovie::render
