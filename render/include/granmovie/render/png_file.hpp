#pragma once
// PNG files through libpng: RGB8 with tEXt metadata. Written to a temporary
// name and renamed, so a failed write never leaves a complete-looking file.
// Unfiltered images (the default) are deflated on two cores, each half of the
// rows apart, and joined into one zlib stream.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "granmovie/render/error.hpp"
#include "granmovie/render/image.hpp"

namespace granmovie::render {

struct PngOptions {
  // zlib level 1 with no row filters: about 4x faster than libpng's default
  // (level 6, adaptive filters) and, for flat-coloured figures, no larger.
  int compression = 1;
  bool filters = false;
  // zlib's run-length strategy: on figures of flat colours it is faster still
  // than level 1 and the files are about as small (tools/bench/bench_render).
  bool run_length = true;
  std::vector<std::pair<std::string, std::string>> text;  // tEXt chunks, e.g. {"Title", ...}
};

// The largest PNG read or written: a side of max_png_side px, max_png_pixels
// pixels in all (1 GiB of RGBA). A file that claims more is refused before
// anything is allocated for it.
inline constexpr int max_png_side = 32768;
inline constexpr long long max_png_pixels = 1LL << 28;

// Writes through a symbolic link (the file it names is replaced); a folder,
// a FIFO or a device is refused (granmovie/files/output_files.hpp).
void write_png(const std::filesystem::path& path, const Image& image, const PngOptions& options = {});
// Reads any 8-bit or 16-bit PNG (grey, RGB, palette, with or without alpha) into RGBA8.
Image read_png(const std::filesystem::path& path);
// The size a PNG's header gives, without decoding it.
struct ImageSize {
  int width = 0, height = 0;
  friend bool operator==(const ImageSize&, const ImageSize&) = default;
};
ImageSize read_png_size(const std::filesystem::path& path);
// The tEXt chunks of a PNG file.
std::vector<std::pair<std::string, std::string>> read_png_text(const std::filesystem::path& path);

}  // namespace granmovie::render
