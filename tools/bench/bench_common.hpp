#pragma once
// Helpers shared by the benchmarks: timing, a supersampled reference image.

#include <algorithm>
#include <chrono>
#include <vector>

#include "granmovie/render/image.hpp"

namespace granmovie::bench {

// Median wall milliseconds of f over `repeat` calls, after one untimed call.
// The median, not the mean: on a shared machine a few calls are slowed by
// other work (the mean of 20 moved by up to 1.5x between runs).
template <class F>
double milliseconds(int repeat, F f) {
  f();  // warm-up: shader compilation, buffer allocation
  std::vector<double> ms;
  for (int k = 0; k < std::max(1, repeat); ++k) {
    const auto start = std::chrono::steady_clock::now();
    f();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  const std::size_t n = ms.size();
  return n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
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
