#include "granmovie/render/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "granmovie/render/antialiased_pixel.hpp"
#include "granmovie/render/structural_similarity.hpp"

namespace granmovie::render {
namespace {

Tolerance at_threshold(int threshold) {
  Tolerance t;
  t.threshold = threshold;
  return t;
}

// The largest difference of a pixel's three channels, levels.
int worst_channel(const std::uint8_t* e, const std::uint8_t* a) {
  int worst = 0;
  for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(static_cast<int>(e[k]) - static_cast<int>(a[k])));
  return worst;
}

}  // namespace

Comparison compare_images(const Image& expected, const Image& actual, const Tolerance& tolerance) {
  Comparison c;
  if (expected.width != actual.width || expected.height != actual.height) {
    c.same_size = false;
    return c;
  }
  double sum = 0;
  AntialiasedPixels antialiased(expected, actual);
  for (int y = 0; y < expected.height; ++y) {
    const std::uint8_t* e = expected.pixel(0, y);
    const std::uint8_t* a = actual.pixel(0, y);
    for (int x = 0; x < expected.width; ++x, e += 4, a += 4) {
      int worst = 0;
      for (int k = 0; k < 3; ++k) {
        const int d = std::abs(static_cast<int>(e[k]) - static_cast<int>(a[k]));
        worst = std::max(worst, d);
        sum += static_cast<double>(d) * d;
      }
      c.max_difference = std::max(c.max_difference, worst);
      if (worst <= tolerance.threshold) continue;
      if (tolerance.antialias && antialiased.in_either(x, y))
        ++c.antialiased_pixels;
      else
        ++c.bad_pixels;
    }
  }
  const double channels = 3.0 * static_cast<double>(expected.width) * expected.height;
  c.rms = channels > 0 ? std::sqrt(sum / channels) : 0;
  c.match = c.bad_pixels <= tolerance.max_bad_pixels;
  if (tolerance.min_ssim) {
    c.ssim = structural_similarity(expected, actual);
    c.match = c.match && *c.ssim >= *tolerance.min_ssim;
  }
  return c;
}

Comparison compare_images(const Image& expected, const Image& actual, int threshold) {
  return compare_images(expected, actual, at_threshold(threshold));
}

GoldenVerdict compare_with_goldens(const std::vector<Image>& goldens, const Image& actual, const Tolerance& tolerance) {
  GoldenVerdict v;
  for (std::size_t k = 0; k < goldens.size(); ++k) {
    v.comparisons.push_back(compare_images(goldens[k], actual, tolerance));
    const Comparison& c = v.comparisons.back();
    if (c.match && !v.matched) v.matched = k;
    const Comparison& best = v.comparisons[v.closest];
    if (!v.matched && ((c.same_size && !best.same_size) || (c.same_size == best.same_size && c.bad_pixels < best.bad_pixels)))
      v.closest = k;
  }
  if (v.matched) v.closest = *v.matched;
  return v;
}

Image difference_image(const Image& expected, const Image& actual, const Tolerance& tolerance) {
  Image out(expected.width, expected.height);
  if (expected.width != actual.width || expected.height != actual.height) return out;
  AntialiasedPixels antialiased(expected, actual);
  for (int y = 0; y < expected.height; ++y)
    for (int x = 0; x < expected.width; ++x) {
      const std::uint8_t* e = expected.pixel(x, y);
      std::uint8_t* o = out.pixel(x, y);
      const int worst = worst_channel(e, actual.pixel(x, y));
      if (worst > tolerance.threshold && tolerance.antialias && antialiased.in_either(x, y)) {
        o[0] = 255, o[1] = 230, o[2] = 0;  // yellow: forgiven as anti-aliasing
      } else if (worst > tolerance.threshold) {
        o[0] = 255, o[1] = 0, o[2] = 0;
      } else if (worst > 0) {
        o[0] = 255, o[1] = 165, o[2] = 0;
      } else {
        for (int k = 0; k < 3; ++k) o[k] = static_cast<std::uint8_t>(192 + e[k] / 4);
      }
    }
  return out;
}

Image difference_image(const Image& expected, const Image& actual, int threshold) {
  return difference_image(expected, actual, at_threshold(threshold));
}

}  // namespace granmovie::render
