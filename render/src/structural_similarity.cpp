#include "granmovie/render/structural_similarity.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "granmovie/render/error.hpp"

namespace granmovie::render {
namespace {

constexpr std::size_t radius = ssim_window / 2;  // 5 px
constexpr double sigma = 1.5;            // px
constexpr double C1 = (0.01 * 255) * (0.01 * 255), C2 = (0.03 * 255) * (0.03 * 255);

// The normalised 1D Gaussian; the 2D window is its outer product.
std::array<double, ssim_window> gaussian_taps() {
  std::array<double, ssim_window> w{};
  double sum = 0;
  for (std::size_t k = 0; k < ssim_window; ++k) {
    const double d = static_cast<double>(k) - static_cast<double>(radius);  // px from the centre
    sum += w[k] = std::exp(-0.5 * d * d / (sigma * sigma));
  }
  for (double& v : w) v /= sum;
  return w;
}

// out[c] += weight * src[c], c < n: one tap of the window, along a row.
// Cloned for AVX2, which takes four doubles a step (the same sums in the
// same order either way).
__attribute__((target_clones("avx2", "default"))) void add_scaled(double* out, const double* src, double weight,
                                                                  std::size_t n) {
  for (std::size_t c = 0; c < n; ++c) out[c] += weight * src[c];
}

}  // namespace

double structural_similarity(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height)
    throw RenderError("structural similarity of images of different sizes");
  if (a.width < ssim_window || a.height < ssim_window)
    throw RenderError("structural similarity needs images of at least " + std::to_string(ssim_window) + " x " +
                      std::to_string(ssim_window) + " px, not " + std::to_string(a.width) + " x " +
                      std::to_string(a.height));
  // Identical images: every window's two halves of the ratio are the same
  // expression of the same numbers, so the mean is 1 exactly; a regression
  // suite that passes is mostly such pairs.
  if (a.rgba == b.rgba) return 1.0;
  static const auto taps = gaussian_taps();
  const int w = a.width, h = a.height;
  // Only the pixels whose window lies inside the image are averaged, so the
  // horizontal pass is needed only for columns radius .. w - radius - 1 and
  // no border rule (reflection) is ever used.
  const std::size_t width = static_cast<std::size_t>(w), cols = width - 2 * radius;
  const std::size_t rows = static_cast<std::size_t>(h);
  // The five quantities the window averages, x, y, x^2, y^2 and x y, are
  // made one image row at a time and filtered along it; the last 11 such
  // rows are kept (a ring), and each output row is their weighted sum down
  // the columns. So nothing the size of the image is allocated, and every
  // inner loop runs along a row, contiguous.
  std::array<std::vector<double>, 5> row;  // this image row's quantities
  for (auto& v : row) v.resize(width);
  std::array<std::vector<double>, 5> ring;  // ssim_window filtered rows of each quantity
  for (auto& v : ring) v.resize(ssim_window * cols);
  std::array<std::vector<double>, 5> window;  // one output row of each, filtered both ways
  for (auto& v : window) v.resize(cols);
  double total = 0;
  for (std::size_t channel = 0; channel < 3; ++channel) {
    double channel_sum = 0;
    for (std::size_t y = 0; y < rows; ++y) {
      const std::uint8_t* pa = a.pixel(0, static_cast<int>(y)) + channel;
      const std::uint8_t* pb = b.pixel(0, static_cast<int>(y)) + channel;
      for (std::size_t x = 0; x < width; ++x) {
        const double u = pa[4 * x], v = pb[4 * x];
        row[0][x] = u, row[1][x] = v, row[2][x] = u * u, row[3][x] = v * v, row[4][x] = u * v;
      }
      const std::size_t slot = y % ssim_window;
      for (std::size_t q = 0; q < 5; ++q) {
        double* out = ring[q].data() + slot * cols;
        std::fill(out, out + cols, 0.0);
        for (std::size_t k = 0; k < ssim_window; ++k) add_scaled(out, row[q].data() + k, taps[k], cols);
      }
      if (y + 1 < ssim_window) continue;
      // Rows y - 10 .. y are filtered: output row y - 5.
      const std::size_t first = y + 1 - ssim_window;
      for (std::size_t q = 0; q < 5; ++q) {
        double* out = window[q].data();
        std::fill(out, out + cols, 0.0);
        for (std::size_t k = 0; k < ssim_window; ++k)
          add_scaled(out, ring[q].data() + ((first + k) % ssim_window) * cols, taps[k], cols);
      }
      for (std::size_t c = 0; c < cols; ++c) {
        const double ux = window[0][c], uy = window[1][c];
        const double vx = window[2][c] - ux * ux, vy = window[3][c] - uy * uy, vxy = window[4][c] - ux * uy;
        channel_sum += ((2 * ux * uy + C1) * (2 * vxy + C2)) / ((ux * ux + uy * uy + C1) * (vx + vy + C2));
      }
    }
    total += channel_sum / (static_cast<double>(cols) * static_cast<double>(rows - 2 * radius));
  }
  return total / 3;
}

}  // namespace granmovie::render
