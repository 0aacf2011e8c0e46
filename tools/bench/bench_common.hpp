#pragma once
// Helpers shared by the benchmarks: timing, a supersampled reference image.

#include <chrono>

#include "granmovie/render/image.hpp"

namespace granmovie::bench {

// Mean wall milliseconds of f over `repeat` calls, after one untimed call.
template <class F>
double milliseconds(int repeat, F f) {
  f();  // warm-up: shader compilation, buffer allocation
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < repeat; ++k) f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / repeat;
}

// Averages each f x f block of pixels: with `big` drawn f times larger with
// hard edges, an image of f^2 point samples per pixel.
inline render::Image downsample(const render::Image& big, int f) {
  render::Image out(big.width / f, big.height / f);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < f; ++dy)
          for (int dx = 0; dx < f; ++dx) sum += big.pixel(x * f + dx, y * f + dy)[c];
        out.pixel(x, y)[c] = static_cast<std::uint8_t>((sum + f * f / 2) / (f * f));
      }
  return out;
}

}  // namespace granmovie::bench
