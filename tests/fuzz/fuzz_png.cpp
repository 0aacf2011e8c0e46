// fuzz_png: bytes as a PNG file, through render::read_png_size, read_png and
// read_png_text (what `granmovie compare` and the golden tests read).
//
// The input is written to a scratch file, as compare reads its files.
// RenderError is the documented answer to a bad file. A finding is anything
// else: another exception, a crash, a sanitizer report, a leak, a hang, or an
// image whose size differs from its header's or whose pixels do not fill it.

#include <cstdint>

#include "fuzz_input.hpp"
#include "granmovie/render/png_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace granmovie;
  const auto& path = fuzz::write_input("fuzz-png", "image.png", data, size);
  render::ImageSize header;
  try {
    header = render::read_png_size(path);
  } catch (const render::RenderError&) {
    return 0;
  }
  try {
    const render::Image image = render::read_png(path);
    if (image.width != header.width || image.height != header.height)
      fuzz::finding("read_png's size differs from read_png_size's");
    if (image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
      fuzz::finding("read_png's pixels do not fill the image");
  } catch (const render::RenderError&) {
  }
  try {
    (void)render::read_png_text(path);
  } catch (const render::RenderError&) {
  }
  return 0;
}
