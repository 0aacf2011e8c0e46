#include "granmovie/render/png_file.hpp"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdio>
#include <memory>
#include <system_error>
#include <thread>

namespace granmovie::render {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors through this callback; we turn them into exceptions
// by longjmp back into the function that set the jump buffer.
void on_error(png_structp png, png_const_charp message) {
  auto* text = static_cast<std::string*>(png_get_error_ptr(png));
  if (text) *text = message;
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

// Row y of an RGBA image as RGB bytes.
void rgb_row(const Image& image, int y, std::uint8_t* out) {
  const std::uint8_t* src = image.pixel(0, y);
  for (int x = 0; x < image.width; ++x, out += 3, src += 4) {
    out[0] = src[0];
    out[1] = src[1];
    out[2] = src[2];
  }
}

// One part of an image's deflate stream: raw deflate (no zlib header) of
// `size` bytes, ended on a byte boundary (Z_SYNC_FLUSH) or, for the last part,
// with the final block; and the Adler-32 of its input.
struct DeflatedPart {
  std::vector<std::uint8_t> bytes;
  uLong adler = 0;
  bool ok = false;
};

DeflatedPart deflate_part(const std::uint8_t* data, std::size_t size, const PngOptions& options, bool last) {
  DeflatedPart part;
  z_stream z{};
  if (deflateInit2(&z, options.compression, Z_DEFLATED, -15, 8, options.run_length ? Z_RLE : Z_DEFAULT_STRATEGY) != Z_OK)
    return part;
  part.bytes.resize(deflateBound(&z, size) + 64);  // + room for the sync flush's empty block
  z.next_in = const_cast<Bytef*>(data);
  z.avail_in = static_cast<uInt>(size);
  z.next_out = part.bytes.data();
  z.avail_out = static_cast<uInt>(part.bytes.size());
  const int status = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
  part.ok = (last ? status == Z_STREAM_END : status == Z_OK) && z.avail_in == 0;
  part.bytes.resize(part.bytes.size() - z.avail_out);
  deflateEnd(&z);
  part.adler = adler32_z(1, data, size);
  return part;
}

// The IDAT data of an unfiltered RGB8 image, compressed on two cores: the rows
// (each behind its filter byte 0) are cut in two halves, deflated apart and
// joined into one zlib stream (a sync flush ends the first half on a byte
// boundary; the Adler-32s are combined). Row data never refers across the cut
// without filters, so nothing is lost but a few bytes. Deflate is nearly all
// of a PNG's cost: this halves it (tools/bench/bench_tradeoffs_render).
std::vector<std::uint8_t> idat_on_two_cores(const Image& image, const PngOptions& options, bool& ok) {
  const std::size_t stride = static_cast<std::size_t>(image.width) * 3 + 1;
  std::vector<std::uint8_t> rows(stride * static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    std::uint8_t* out = &rows[static_cast<std::size_t>(y) * stride];
    *out = 0;  // filter: none
    rgb_row(image, y, out + 1);
  }
  const std::size_t cut = stride * static_cast<std::size_t>(image.height / 2);
  DeflatedPart first;
  std::thread worker([&] { first = deflate_part(rows.data(), cut, options, false); });
  const DeflatedPart second = deflate_part(rows.data() + cut, rows.size() - cut, options, true);
  worker.join();
  ok = first.ok && second.ok;
  std::vector<std::uint8_t> stream{0x78, 0x01};  // zlib header: deflate, 32 KB window
  stream.insert(stream.end(), first.bytes.begin(), first.bytes.end());
  stream.insert(stream.end(), second.bytes.begin(), second.bytes.end());
  const uLong adler = adler32_combine(first.adler, second.adler, static_cast<z_off_t>(rows.size() - cut));
  for (int shift = 24; shift >= 0; shift -= 8) stream.push_back(static_cast<std::uint8_t>(adler >> shift));
  return stream;
}

}  // namespace

void write_png(const std::filesystem::path& path, const Image& image, const PngOptions& options) {
  const std::filesystem::path temporary = path.string() + ".partial";
  File file(std::fopen(temporary.c_str(), "wb"));
  if (!file) throw RenderError(path.string() + ": cannot write: " + std::error_code(errno, std::generic_category()).message());
  std::string message;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &message, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw RenderError(path.string() + ": libpng: out of memory");
  }
  std::vector<std::uint8_t> row(static_cast<std::size_t>(image.width) * 3);
  std::vector<png_text> texts;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    file.reset();
    std::filesystem::remove(temporary);
    throw RenderError(path.string() + ": libpng: " + message);
  }
  png_init_io(png, file.get());
  // Large IDAT chunks on libpng's own path (filtered images): the default
  // 8 KB made a 1024^2 frame some 300 small writes.
  png_set_compression_buffer_size(png, 1 << 18);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, options.compression);
  if (options.run_length) png_set_compression_strategy(png, 3 /* Z_RLE */);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, options.filters ? PNG_ALL_FILTERS : PNG_FILTER_NONE);
  for (const auto& [key, value] : options.text) {
    png_text t{};
    t.compression = PNG_TEXT_COMPRESSION_NONE;
    t.key = const_cast<char*>(key.c_str());
    t.text = const_cast<char*>(value.c_str());
    texts.push_back(t);
  }
  if (!texts.empty()) png_set_text(png, info, texts.data(), static_cast<int>(texts.size()));
  png_write_info(png, info);
  if (!options.filters && image.height >= 2) {
    // Unfiltered images (the default) are compressed here, on two cores, and
    // written as one IDAT chunk; libpng writes the other chunks.
    bool ok = false;
    const std::vector<std::uint8_t> idat = idat_on_two_cores(image, options, ok);
    if (!ok) png_error(png, "zlib could not compress the image");
    png_write_chunk(png, reinterpret_cast<png_const_bytep>("IDAT"), idat.data(), idat.size());
    png_write_chunk(png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
  } else {
    for (int y = 0; y < image.height; ++y) {
      rgb_row(image, y, row.data());
      png_write_row(png, row.data());
    }
    png_write_end(png, info);
  }
  png_destroy_write_struct(&png, &info);
  const bool flushed = std::fflush(file.get()) == 0;
  const bool closed = std::fclose(file.release()) == 0;
  if (!flushed || !closed) {
    std::filesystem::remove(temporary);
    throw RenderError(path.string() + ": write failed (disk full?)");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) throw RenderError(path.string() + ": cannot rename the written file: " + error.message());
}

namespace {

template <class Body>
void with_reader(const std::filesystem::path& path, Body body) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throw RenderError(path.string() + ": cannot open: " + std::error_code(errno, std::generic_category()).message());
  png_byte signature[8] = {};
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8))
    throw RenderError(path.string() + ": not a PNG file");
  std::string message;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &message, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw RenderError(path.string() + ": libpng: out of memory");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw RenderError(path.string() + ": libpng: " + message);
  }
  png_init_io(png, file.get());
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  body(png, info);
  png_destroy_read_struct(&png, &info, nullptr);
}

}  // namespace

Image read_png(const std::filesystem::path& path) {
  Image image;
  with_reader(path, [&](png_structp png, png_infop info) {
    const auto type = png_get_color_type(png, info);
    if (png_get_bit_depth(png, info) == 16) png_set_strip_16(png);
    if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
    if (png_get_bit_depth(png, info) < 8) png_set_expand(png);
    if (!(type & PNG_COLOR_MASK_ALPHA)) png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
    png_read_update_info(png, info);
    image.width = static_cast<int>(png_get_image_width(png, info));
    image.height = static_cast<int>(png_get_image_height(png, info));
    image.rgba.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4);
    std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
    for (int y = 0; y < image.height; ++y) rows[static_cast<std::size_t>(y)] = image.pixel(0, y);
    png_read_image(png, rows.data());
  });
  return image;
}

std::vector<std::pair<std::string, std::string>> read_png_text(const std::filesystem::path& path) {
  std::vector<std::pair<std::string, std::string>> out;
  with_reader(path, [&](png_structp png, png_infop info) {
    png_textp texts = nullptr;
    int count = 0;
    png_get_text(png, info, &texts, &count);
    for (int k = 0; k < count; ++k) out.emplace_back(texts[k].key, texts[k].text);
  });
  return out;
}

}  // namespace granmovie::render
