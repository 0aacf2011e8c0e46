#include "granmovie/render/text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace granmovie::render {

struct Font::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Impl() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
  FT_GlyphSlot load(unsigned char c) const {
    if (FT_Load_Char(face, c, FT_LOAD_RENDER)) throw RenderError("FreeType: cannot render a glyph");
    return face->glyph;
  }
};

Font::Font(const std::filesystem::path& file, int pixel_size) : impl_(std::make_unique<Impl>()) {
  if (FT_Init_FreeType(&impl_->library)) throw RenderError("FreeType: cannot initialise");
  if (FT_New_Face(impl_->library, file.c_str(), 0, &impl_->face))
    throw RenderError(file.string() + ": FreeType cannot open this font");
  if (pixel_size < 1 || FT_Set_Pixel_Sizes(impl_->face, 0, static_cast<FT_UInt>(pixel_size)))
    throw RenderError(file.string() + ": FreeType cannot set the size " + std::to_string(pixel_size) + " px");
}

Font::~Font() = default;

int Font::line_height() const { return static_cast<int>(impl_->face->size->metrics.height >> 6); }

int Font::text_width(const std::string& text) const {
  long width = 0;
  for (unsigned char c : text) width += impl_->load(c)->advance.x >> 6;
  return static_cast<int>(width);
}

void Font::draw(Image& image, int x, int y, const std::string& text, Rgb color) const {
  const int ascender = static_cast<int>(impl_->face->size->metrics.ascender >> 6);
  int pen = x;
  for (unsigned char c : text) {
    const FT_GlyphSlot g = impl_->load(c);
    const FT_Bitmap& bm = g->bitmap;
    for (unsigned row = 0; row < bm.rows; ++row)
      for (unsigned col = 0; col < bm.width; ++col) {
        const int px = pen + g->bitmap_left + static_cast<int>(col);
        const int py = y + ascender - g->bitmap_top + static_cast<int>(row);
        if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
        const int alpha = bm.buffer[row * static_cast<unsigned>(bm.pitch) + col];
        std::uint8_t* p = image.pixel(px, py);
        const std::uint8_t rgb[3] = {color.r, color.g, color.b};
        for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>((rgb[k] * alpha + p[k] * (255 - alpha) + 127) / 255);
      }
    pen += static_cast<int>(g->advance.x >> 6);
  }
}

std::filesystem::path default_font_path() {
  if (const char* assets = std::getenv("GRANMOVIE_ASSETS")) return std::filesystem::path(assets) / "fonts/DejaVuSans.ttf";
  return std::filesystem::path(GRANMOVIE_SOURCE_DIR) / "assets/fonts/DejaVuSans.ttf";
}

}  // namespace granmovie::render
