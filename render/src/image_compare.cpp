#include "granmovie/render/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace granmovie::render {

Comparison compare_images(const Image& expected, const Image& actual, int threshold) {
  Comparison c;
  if (expected.width != actual.width || expected.height != actual.height) {
    c.same_size = false;
    return c;
  }
  double sum = 0;
  for (std::size_t p = 0; p < expected.rgba.size(); p += 4) {
    int worst = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const int d = std::abs(static_cast<int>(expected.rgba[p + k]) - static_cast<int>(actual.rgba[p + k]));
      worst = std::max(worst, d);
      sum += static_cast<double>(d) * d;
    }
    c.max_difference = std::max(c.max_difference, worst);
    if (worst > threshold) ++c.bad_pixels;
  }
  const double channels = 3.0 * static_cast<double>(expected.width) * expected.height;
  c.rms = channels > 0 ? std::sqrt(sum / channels) : 0;
  return c;
}

Image difference_image(const Image& expected, const Image& actual, int threshold) {
  Image out(expected.width, expected.height);
  for (std::size_t p = 0; p < expected.rgba.size() && p < actual.rgba.size(); p += 4) {
    int worst = 0;
    for (std::size_t k = 0; k < 3; ++k)
      worst = std::max(worst, std::abs(static_cast<int>(expected.rgba[p + k]) - static_cast<int>(actual.rgba[p + k])));
    if (worst > threshold) {
      out.rgba[p] = 255, out.rgba[p + 1] = 0, out.rgba[p + 2] = 0;
    } else if (worst > 0) {
      out.rgba[p] = 255, out.rgba[p + 1] = 165, out.rgba[p + 2] = 0;
    } else {
      for (std::size_t k = 0; k < 3; ++k) out.rgba[p + k] = static_cast<std::uint8_t>(192 + expected.rgba[p + k] / 4);
    }
  }
  return out;
}

}  // namespace granmovie::render
