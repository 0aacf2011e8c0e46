#include "granmovie/render/png_file.hpp"

#include <libdeflate.h>
#include <png.h>
#include <zlib.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <system_error>

#include "helper_thread.hpp"
#include "granmovie/files/output_files.hpp"

namespace granmovie::render {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors through this callback: the message is kept (in a
// plain buffer) and control jumps back to the setjmp of the libpng call.
void on_error(png_structp png, png_const_charp message) {
  if (auto* text = static_cast<char*>(png_get_error_ptr(png))) std::snprintf(text, 256, "%s", message);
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

// One part of an image's deflate stream: rows [y0, y1) as RGB behind their
// filter byte 0, in `rows`, and their raw deflate (no zlib header), ended on
// a byte boundary (Z_SYNC_FLUSH) or, for the last part, with the final block,
// in `out` after `front` free bytes (room for the zlib header) and with 4
// free bytes after it (room for the Adler-32); and the Adler-32 of the rows.
// Both buffers are reused from image to image: their pages are faulted in
// and zeroed once, not for every frame.
struct DeflatedPart {
  std::size_t size = 0;  // bytes of `out` used, `front` included
  uLong adler = 0;
  bool ok = false;
};

DeflatedPart deflate_rows(const Image& image, int y0, int y1, const PngOptions& options, bool last,
                          std::vector<std::uint8_t>& rows, std::vector<std::uint8_t>& out, std::size_t front) {
  DeflatedPart part;
  const std::size_t stride = static_cast<std::size_t>(image.width) * 3 + 1;
  const std::size_t size = stride * static_cast<std::size_t>(y1 - y0);
  if (rows.size() < size) rows.resize(size);
  for (int y = y0; y < y1; ++y) {
    std::uint8_t* row = &rows[static_cast<std::size_t>(y - y0) * stride];
    *row = 0;  // filter: none
    rgb_row(image, y, row + 1);
  }
  z_stream z{};
  if (deflateInit2(&z, options.compression, Z_DEFLATED, -15, 8, options.run_length ? Z_RLE : Z_DEFAULT_STRATEGY) != Z_OK)
    return part;
  const std::size_t bound = deflateBound(&z, size) + 64;  // + room for the sync flush's empty block
  if (out.size() < front + bound + 4) out.resize(front + bound + 4);
  z.next_in = rows.data();
  z.avail_in = static_cast<uInt>(size);
  z.next_out = out.data() + front;
  z.avail_out = static_cast<uInt>(bound);
  const int status = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
  part.ok = (last ? status == Z_STREAM_END : status == Z_OK) && z.avail_in == 0;
  part.size = front + bound - z.avail_out;
  deflateEnd(&z);
  // libdeflate's Adler-32 (vectorised) takes 0.05 ms of a 1024^2 frame, zlib's 0.9.
  part.adler = libdeflate_adler32(1, rows.data(), size);
  return part;
}

// The IDAT data of an unfiltered RGB8 image, compressed on two cores: the rows
// are cut in two halves, converted and deflated apart (the first by the
// helper) and joined into one zlib stream (a sync flush ends the first half
// on a byte boundary; the Adler-32s are combined), written as two IDAT
// chunks. Row data never refers across the cut without filters, so nothing
// is lost but a few bytes. Deflate is nearly all of a PNG's cost: this halves
// it (tools/bench/bench_tradeoffs_render).
struct Idat {
  std::vector<std::uint8_t> rows[2], bytes[2];  // per half, reused
  std::size_t size[2] = {0, 0};
};

bool idat_on_two_cores(const Image& image, const PngOptions& options, Idat& idat) {
  const int cut = image.height / 2;
  detail::BorrowedHelper helper;  // an exception below waits for the first half before it leaves
  DeflatedPart first;
  helper.start([&] { first = deflate_rows(image, 0, cut, options, false, idat.rows[0], idat.bytes[0], 2); });
  DeflatedPart second = deflate_rows(image, cut, image.height, options, true, idat.rows[1], idat.bytes[1], 0);
  if (const std::exception_ptr failed = helper.wait()) std::rethrow_exception(failed);
  if (!first.ok || !second.ok) return false;
  idat.bytes[0][0] = 0x78;  // zlib header: deflate, 32 KB window
  idat.bytes[0][1] = 0x01;
  const auto second_rows = static_cast<z_off_t>(image.height - cut) * (static_cast<z_off_t>(image.width) * 3 + 1);
  const uLong adler = adler32_combine(first.adler, second.adler, second_rows);
  for (int shift = 24; shift >= 0; shift -= 8) idat.bytes[1][second.size++] = static_cast<std::uint8_t>(adler >> shift);
  idat.size[0] = first.size;
  idat.size[1] = second.size;
  return true;
}

// --- the libpng calls ----------------------------------------------------------
//
// libpng reports errors by longjmp back to the setjmp of the function that
// called it. Jumping over a live C++ object with a destructor is undefined
// behaviour, so every libpng call happens in the functions below, which hold
// only plain C data: the buffers they use are made, and the exceptions
// thrown, by their callers.

// What write_with_libpng writes: the header, the tEXt chunks, and either the
// IDAT stream made here (idat) or the rows for libpng to filter and deflate.
struct PngWrite {
  std::FILE* file;
  png_uint_32 width, height;
  const PngOptions* options;
  png_text* texts;
  int text_count;
  const Idat* idat;  // null: libpng deflates `rows`
  png_bytep* rows;
  char message[256];
};

bool write_with_libpng(PngWrite& w) {
  w.message[0] = '\0';
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, w.message, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(w.message, sizeof w.message, "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, w.file);
  // Large IDAT chunks on libpng's own path (filtered images): the default
  // 8 KB made a 1024^2 frame some 300 small writes.
  png_set_compression_buffer_size(png, 1 << 18);
  png_set_IHDR(png, info, w.width, w.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, w.options->compression);
  if (w.options->run_length) png_set_compression_strategy(png, 3 /* Z_RLE */);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, w.options->filters ? PNG_ALL_FILTERS : PNG_FILTER_NONE);
  if (w.text_count > 0) png_set_text(png, info, w.texts, w.text_count);
  png_write_info(png, info);
  if (w.idat) {
    for (int half = 0; half < 2; ++half)
      png_write_chunk(png, reinterpret_cast<png_const_bytep>("IDAT"), w.idat->bytes[half].data(), w.idat->size[half]);
    png_write_chunk(png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
  } else {
    png_write_image(png, w.rows);
    png_write_end(png, info);
  }
  png_destroy_write_struct(&png, &info);
  return true;
}

// Reading in two steps, so that the caller allocates the image (in C++)
// between them: the header, with its size, and then the rows.
struct PngRead {
  std::FILE* file;
  png_structp png;
  png_infop info;
  png_uint_32 width, height;
  png_textp texts;
  int text_count;
  char message[256];
};

bool read_header_with_libpng(PngRead& r, bool expand_to_rgba) {
  r.message[0] = '\0';
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, r.message, on_error, on_warning);
  r.info = r.png ? png_create_info_struct(r.png) : nullptr;
  if (!r.info) {
    std::snprintf(r.message, sizeof r.message, "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_init_io(r.png, r.file);
  png_set_sig_bytes(r.png, 8);
  // Bounds before any allocation: the sides a PNG may claim, and the memory
  // libpng may spend on one ancillary chunk.
  png_set_user_limits(r.png, max_png_side, max_png_side);
  png_set_chunk_malloc_max(r.png, 8u << 20);
  png_read_info(r.png, r.info);
  r.width = png_get_image_width(r.png, r.info);
  r.height = png_get_image_height(r.png, r.info);
  png_get_text(r.png, r.info, &r.texts, &r.text_count);
  if (expand_to_rgba) {
    const auto type = png_get_color_type(r.png, r.info);
    if (png_get_bit_depth(r.png, r.info) == 16) png_set_strip_16(r.png);
    if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(r.png);
    if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(r.png);
    if (png_get_bit_depth(r.png, r.info) < 8) png_set_expand(r.png);
    if (png_get_valid(r.png, r.info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(r.png);
    else if (!(type & PNG_COLOR_MASK_ALPHA)) png_set_add_alpha(r.png, 0xff, PNG_FILLER_AFTER);
    png_set_interlace_handling(r.png);
    png_read_update_info(r.png, r.info);
    if (png_get_rowbytes(r.png, r.info) != static_cast<std::size_t>(r.width) * 4) {
      std::snprintf(r.message, sizeof r.message, "unsupported pixel layout");
      return false;
    }
  }
  return true;
}

bool read_rows_with_libpng(PngRead& r, png_bytep* rows) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_read_image(r.png, rows);
  png_read_end(r.png, nullptr);
  return true;
}

}  // namespace

void write_png(const std::filesystem::path& path, const Image& image, const PngOptions& options) {
  if (image.width < 1 || image.height < 1 || image.width > max_png_side || image.height > max_png_side)
    throw RenderError(path.string() + ": cannot write a " + std::to_string(image.width) + "x" +
                      std::to_string(image.height) + " image as PNG");
  // Written under a temporary name made new in the target's folder (never a
  // file or link already there) and renamed, so that a failed write never
  // leaves a complete-looking PNG (granmovie/files/output_files.hpp).
  std::filesystem::path target, temporary;
  File file;
  try {
    target = files::output_target(path);
    temporary = files::partial_name(target);
    files::UniqueFd fd = files::create_new_file(temporary);
    file.reset(fdopen(fd.get(), "wb"));
    if (!file) throw RenderError(path.string() + ": cannot write: " + std::error_code(errno, std::generic_category()).message());
    fd.release();
  } catch (const files::FileError& e) {
    throw RenderError(e.what());
  }
  std::error_code error;

  std::vector<png_text> texts;
  for (const auto& [key, value] : options.text) {
    png_text t{};
    t.compression = PNG_TEXT_COMPRESSION_NONE;
    t.key = const_cast<char*>(key.c_str());
    t.text = const_cast<char*>(value.c_str());
    texts.push_back(t);
  }
  PngWrite w{file.get(), static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), &options,
             texts.data(), static_cast<int>(texts.size()), nullptr, nullptr, {}};
  // Kept per thread that writes PNGs (a movie or a sweep writes thousands).
  thread_local Idat idat;
  std::vector<std::uint8_t> pixels;
  std::vector<png_bytep> rows;
  if (!options.filters && image.height >= 2) {
    // Unfiltered images (the default) are compressed here, on two cores, and
    // written as two IDAT chunks; libpng writes the other chunks.
    if (!idat_on_two_cores(image, options, idat)) throw RenderError(path.string() + ": zlib could not compress the image");
    w.idat = &idat;
  } else {
    const std::size_t stride = static_cast<std::size_t>(image.width) * 3;
    pixels.resize(stride * static_cast<std::size_t>(image.height));
    for (int y = 0; y < image.height; ++y) {
      rgb_row(image, y, &pixels[static_cast<std::size_t>(y) * stride]);
      rows.push_back(&pixels[static_cast<std::size_t>(y) * stride]);
    }
    w.rows = rows.data();
  }
  // The reason of a failed write is errno's (libpng's own message for it is
  // just "Write Error"): kept from the first call that failed.
  errno = 0;
  const bool written = write_with_libpng(w);
  int reason = written ? 0 : errno;
  const bool flushed = written && std::fflush(file.get()) == 0;
  if (written && !flushed) reason = errno;
  const bool closed = std::fclose(file.release()) == 0;
  if (written && flushed && !closed) reason = errno;
  if (!written || !flushed || !closed) {
    std::filesystem::remove(temporary, error);
    const std::string why = reason != 0 ? std::error_code(reason, std::generic_category()).message() : std::string();
    if (written || reason != 0)
      throw RenderError(path.string() + ": cannot write: " + (why.empty() ? "the write failed" : why));
    throw RenderError(path.string() + ": libpng: " + w.message);
  }
  try {
    files::move_into_place(temporary, target);
  } catch (const files::FileError& e) {
    std::filesystem::remove(temporary, error);
    throw RenderError(e.what());
  }
}

namespace {

// libpng allocates a chunk's claimed length before it reads the chunk (a
// 100-byte file claiming a 2 GB tEXt chunk made it allocate 2 GB; its chunk
// limits do not cover text chunks). So the chunks' lengths are walked first,
// up to IEND, and a chunk that claims more bytes than the file holds after it
// is refused: what libpng allocates for a chunk never exceeds the file. The
// file is left after the signature. A file that cannot seek (a pipe) is left
// to libpng.
void check_chunk_lengths(std::FILE* file, const std::filesystem::path& path) {
  if (std::fseek(file, 0, SEEK_END) != 0) return;
  const long size = std::ftell(file);
  for (long at = 8; size > 0 && at + 8 <= size;) {
    png_byte header[8];
    if (std::fseek(file, at, SEEK_SET) != 0 || std::fread(header, 1, 8, file) != 8) break;
    const png_uint_32 length = png_get_uint_32(header);
    const std::string type(reinterpret_cast<const char*>(header + 4), 4);
    if (length > PNG_UINT_31_MAX || static_cast<long>(length) > size - at - 12)
      throw RenderError(path.string() + ": chunk " + type + " claims " + std::to_string(length) +
                        " bytes, more than the file holds (a truncated or damaged PNG)");
    if (type == "IEND") break;
    at += 12 + static_cast<long>(length);
  }
  if (std::fseek(file, 8, SEEK_SET) != 0) throw RenderError(path.string() + ": cannot read");
}

// Opens a PNG and reads its header (and, with expand, sets up RGBA8 rows).
// Frees libpng's state on every path out.
class PngReader {
 public:
  PngReader(const std::filesystem::path& path, bool expand) : path_(path) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) throw RenderError(path.string() + ": is a folder, not a PNG file");
    // A FIFO would block the read until a writer came.
    if (const std::string kind = files::special_kind(path); !kind.empty())
      throw RenderError(path.string() + ": not a regular file (" + kind + "), not a PNG file");
    file_.reset(std::fopen(path.c_str(), "rb"));
    if (!file_) throw RenderError(path.string() + ": cannot open: " + std::error_code(errno, std::generic_category()).message());
    png_byte signature[8] = {};
    if (std::fread(signature, 1, 8, file_.get()) != 8 || png_sig_cmp(signature, 0, 8))
      throw RenderError(path.string() + ": not a PNG file");
    check_chunk_lengths(file_.get(), path);
    r_ = PngRead{file_.get(), nullptr, nullptr, 0, 0, nullptr, 0, {}};
    if (!read_header_with_libpng(r_, expand)) {
      // A constructor that throws never runs its destructor: libpng's state
      // is freed here (every damaged PNG leaked it). The message stays in r_.
      png_destroy_read_struct(&r_.png, &r_.info, nullptr);
      fail();
    }
  }
  ~PngReader() { png_destroy_read_struct(&r_.png, &r_.info, nullptr); }
  PngReader(const PngReader&) = delete;
  PngReader& operator=(const PngReader&) = delete;

  int width() const { return static_cast<int>(r_.width); }
  int height() const { return static_cast<int>(r_.height); }
  std::vector<std::pair<std::string, std::string>> text() const {
    std::vector<std::pair<std::string, std::string>> out;
    for (int k = 0; k < r_.text_count; ++k) out.emplace_back(r_.texts[k].key, r_.texts[k].text ? r_.texts[k].text : "");
    return out;
  }
  void read(Image& image) {
    std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
    for (int y = 0; y < image.height; ++y) rows[static_cast<std::size_t>(y)] = image.pixel(0, y);
    if (!read_rows_with_libpng(r_, rows.data())) fail();
  }

 private:
  [[noreturn]] void fail() const { throw RenderError(path_.string() + ": libpng: " + r_.message); }
  std::filesystem::path path_;
  File file_;
  PngRead r_{};
};

}  // namespace

ImageSize read_png_size(const std::filesystem::path& path) {
  const PngReader reader(path, false);
  return {reader.width(), reader.height()};
}

Image read_png(const std::filesystem::path& path) {
  PngReader reader(path, true);
  Image image;
  image.width = reader.width();
  image.height = reader.height();
  if (static_cast<double>(image.width) * image.height > max_png_pixels)
    throw RenderError(path.string() + ": " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                      " pixels, more than granmovie reads (" + std::to_string(max_png_pixels) + ")");
  image.rgba.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4);
  reader.read(image);
  return image;
}

std::vector<std::pair<std::string, std::string>> read_png_text(const std::filesystem::path& path) {
  return PngReader(path, false).text();
}

}  // namespace granmovie::render
