#include "granmovie/render/text.hpp"

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "granmovie/render/data_files.hpp"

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

namespace {

constexpr const char* font_file = "fonts/DejaVuSans.ttf";

// The system's DejaVu Sans (Book), through fontconfig. Only that face: for any
// name fontconfig returns its best substitute, and another font would change
// every label's metrics.
std::optional<std::filesystem::path> system_dejavu_sans() {
  if (!FcInit()) return std::nullopt;
  FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>("DejaVu Sans:style=Book"));
  if (!pattern) return std::nullopt;
  FcConfigSubstitute(nullptr, pattern, FcMatchPattern);
  FcDefaultSubstitute(pattern);
  FcResult result = FcResultNoMatch;
  FcPattern* match = FcFontMatch(nullptr, pattern, &result);
  FcPatternDestroy(pattern);
  if (!match) return std::nullopt;
  std::optional<std::filesystem::path> found;
  FcChar8 *family = nullptr, *style = nullptr, *file = nullptr;
  if (FcPatternGetString(match, FC_FAMILY, 0, &family) == FcResultMatch &&
      FcPatternGetString(match, FC_STYLE, 0, &style) == FcResultMatch &&
      FcPatternGetString(match, FC_FILE, 0, &file) == FcResultMatch &&
      std::strcmp(reinterpret_cast<const char*>(family), "DejaVu Sans") == 0 &&
      std::strcmp(reinterpret_cast<const char*>(style), "Book") == 0) {
    std::error_code error;
    const std::filesystem::path path(reinterpret_cast<const char*>(file));
    if (std::filesystem::is_regular_file(path, error)) found = path;
  }
  FcPatternDestroy(match);
  return found;
}

std::filesystem::path find_default_font() {
  // An explicit GRANMOVIE_ASSETS wins, then the system's font, then the copy
  // shipped in share/granmovie/fonts/ (found like every data file).
  if (const char* assets = std::getenv("GRANMOVIE_ASSETS"); assets && *assets) {
    std::error_code error;
    const auto path = std::filesystem::path(assets) / font_file;
    if (std::filesystem::is_regular_file(path, error)) return path;
  }
  if (auto path = system_dejavu_sans()) return *path;
  return data_file(font_file);
}

}  // namespace

std::filesystem::path default_font_path() {
  // Looked up once: fontconfig reads its configuration and caches on the first call.
  static const std::filesystem::path path = find_default_font();
  return path;
}

}  // namespace granmovie::render
