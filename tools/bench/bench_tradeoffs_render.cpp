// Rendering knobs against their error, for the trade-off report
// (tools/bench/tradeoffs): image size and anti-aliasing against a
// 16x-supersampled reference (the same frame drawn 4x larger with hard edges,
// each 4x4 block averaged: 16 point samples per pixel), and the PNG
// compression level against time and bytes. Prints CSV; asserts nothing.
//
//   build/bin/bench_tradeoffs_render RUN.h5 [--repeat K]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "bench_common.hpp"
#include "granmovie/io/run_reader.hpp"
#include "granmovie/render/png_file.hpp"
#include "granmovie/render/renderer.hpp"
#include "temp_dir.hpp"

using namespace granmovie;
using bench::downsample;
using bench::milliseconds;

namespace {

struct Error {
  double rms = 0, max = 0, off = 0;  // levels; fraction of pixels off by more than 32 levels
};

Error difference(const render::Image& a, const render::Image& b) {
  Error e;
  double sum = 0;
  std::size_t off = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int{a.rgba[i + static_cast<std::size_t>(c)]} - int{b.rgba[i + static_cast<std::size_t>(c)]});
      sum += d * d;
      worst = std::max(worst, d);
    }
    e.max = std::max(e.max, double(worst));
    off += worst > 32;
  }
  const double pixels = static_cast<double>(a.rgba.size() / 4);
  e.rms = std::sqrt(sum / (3 * pixels));
  e.off = static_cast<double>(off) / pixels;
  return e;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_tradeoffs_render RUN.h5 [--repeat K]\n");
    return 2;
  }
  int repeat = 10;
  if (argc == 4 && !std::strcmp(argv[2], "--repeat")) repeat = std::max(1, std::atoi(argv[3]));
  io::RunReader run(argv[1]);
  if (run.frame_times().empty()) {
    std::fprintf(stderr, "bench_tradeoffs_render: %s holds no frames\n", argv[1]);
    return 2;
  }
  const Frame frame = run.frame(run.frame_times().size() - 1);
  render::Renderer renderer;
  render::RenderStyle style;
  style.reservoir_width = 0;  // disks only: lines are drawn the same way at every setting

  std::printf("knob,value,antialias,ms,bytes,rms_levels,max_levels,fraction_off_32\n");
  for (int size : {256, 512, 1024, 2048}) {
    render::RenderStyle big = style;
    big.width = big.height = 4 * size;
    big.antialias = false;
    const render::Image reference = downsample(renderer.render(frame, big), 4);
    for (bool aa : {true, false}) {
      render::RenderStyle s = style;
      s.width = s.height = size;
      s.antialias = aa;
      render::Image image;
      const double ms = milliseconds(repeat, [&] { renderer.render(frame, s, image); });
      const Error e = difference(image, reference);
      std::printf("size,%d,%s,%.2f,,%.2f,%.0f,%.5f\n", size, aa ? "on" : "off", ms, e.rms, e.max, e.off);
    }
  }
  render::RenderStyle s = style;
  s.reservoir_width = 1.5;
  const render::Image image = renderer.render(frame, s);
  const granmovie::test::TempDir scratch("bench-tradeoffs");
  const auto path = scratch / "tradeoffs.png";
  for (int level = 0; level <= 9; ++level)
    for (bool run_length : {true, false}) {
      if (level == 0 && !run_length) continue;
      render::PngOptions options;
      options.compression = level;
      options.run_length = run_length;
      const double ms = milliseconds(repeat, [&] { render::write_png(path, image, options); });
      std::printf("png_level,%d,%s,%.2f,%ju,,,\n", level, run_length ? "rle" : "default", ms,
                  static_cast<std::uintmax_t>(std::filesystem::file_size(path)));
    }
  std::filesystem::remove(path);
  return 0;
}
