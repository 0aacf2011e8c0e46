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
#include <unordered_map>
#include <vector>

#include "granmovie/render/data_files.hpp"

namespace granmovie::render {
namespace {

// The code points of UTF-8 text; a byte that does not start a valid UTF-8
// sequence is taken as Latin-1 (text written before UTF-8 was read).
std::vector<char32_t> code_points(const std::string& text) {
  std::vector<char32_t> out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const int extra = c >= 0xC2 && c <= 0xDF ? 1 : c >= 0xE0 && c <= 0xEF ? 2 : c >= 0xF0 && c <= 0xF4 ? 3 : 0;
    bool valid = extra > 0;
    char32_t cp = extra == 3 ? c & 0x07u : extra == 2 ? c & 0x0Fu : c & 0x1Fu;
    for (int k = 1; valid && k <= extra; ++k) {
      if (i + static_cast<std::size_t>(k) >= text.size()) {
        valid = false;
        break;
      }
      const auto next = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      if ((next & 0xC0) != 0x80) valid = false;
      cp = (cp << 6) | (next & 0x3Fu);
    }
    if (valid) {
      out.push_back(cp);
      i += static_cast<std::size_t>(extra) + 1;
    } else {
      out.push_back(c);
      ++i;
    }
  }
  return out;
}

}  // namespace

struct Font::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  // Rendered glyphs, kept: a movie sets the same few characters in every
  // frame, and FreeType's rasteriser costs tens of microseconds a glyph.
  struct Glyph {
    int left = 0, top = 0, width = 0, rows = 0, advance = 0;  // px
    std::vector<std::uint8_t> alpha;                          // rows x width coverage
  };
  mutable std::unordered_map<char32_t, Glyph> glyphs;
  ~Impl() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
  const Glyph& load(char32_t c) const {
    if (const auto found = glyphs.find(c); found != glyphs.end()) return found->second;
    if (FT_Load_Char(face, c, FT_LOAD_RENDER)) throw RenderError("FreeType: cannot render a glyph");
    const FT_GlyphSlot g = face->glyph;
    const FT_Bitmap& bm = g->bitmap;
    Glyph glyph;
    glyph.left = g->bitmap_left;
    glyph.top = g->bitmap_top;
    glyph.width = static_cast<int>(bm.width);
    glyph.rows = static_cast<int>(bm.rows);
    glyph.advance = static_cast<int>(g->advance.x >> 6);
    glyph.alpha.resize(static_cast<std::size_t>(glyph.width) * static_cast<std::size_t>(glyph.rows));
    for (unsigned row = 0; row < bm.rows; ++row)
      for (unsigned col = 0; col < bm.width; ++col)
        glyph.alpha[row * bm.width + col] = bm.buffer[row * static_cast<unsigned>(bm.pitch) + col];
    return glyphs.emplace(c, std::move(glyph)).first->second;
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
int Font::ascender() const { return static_cast<int>(impl_->face->size->metrics.ascender >> 6); }

int Font::text_width(const std::string& text) const {
  long width = 0;
  for (char32_t c : code_points(text)) width += impl_->load(c).advance;
  return static_cast<int>(width);
}

void Font::draw(Image& image, int x, int y, const std::string& text, Rgb color) const {
  const int ascender = this->ascender();
  int pen = x;
  const std::uint8_t rgb[3] = {color.r, color.g, color.b};
  for (char32_t c : code_points(text)) {
    const Impl::Glyph& g = impl_->load(c);
    for (int row = 0; row < g.rows; ++row) {
      const int py = y + ascender - g.top + row;
      if (py < 0 || py >= image.height) continue;
      for (int col = 0; col < g.width; ++col) {
        const int px = pen + g.left + col;
        if (px < 0 || px >= image.width) continue;
        const int alpha = g.alpha[static_cast<std::size_t>(row) * static_cast<std::size_t>(g.width) + static_cast<std::size_t>(col)];
        if (alpha == 0) continue;
        std::uint8_t* p = image.pixel(px, py);
        for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>((rgb[k] * alpha + p[k] * (255 - alpha) + 127) / 255);
      }
    }
    pen += g.advance;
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
