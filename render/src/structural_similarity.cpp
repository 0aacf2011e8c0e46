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

// out[c] = sum_k taps[k] src[c + k * stride], c < n: the window along a row
// (stride 1) or down a column (stride = the row's length). Cloned for AVX2,
// which takes four doubles a step; the sums are in the same order either way.
__attribute__((target_clones("avx2", "default"))) void filter(const double* src, std::size_t stride, std::size_t n,
                                                              const std::array<double, ssim_window>& taps, double* out) {
  std::fill(out, out + n, 0.0);
  for (std::size_t k = 0; k < ssim_window; ++k) {
    const double wk = taps[k];
    const double* s = src + k * stride;
    for (std::size_t c = 0; c < n; ++c) out[c] += wk * s[c];
  }
}

}  // namespace

double structural_similarity(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height)
    throw RenderError("structural similarity of images of different sizes");
  if (a.width < ssim_window || a.height < ssim_window)
    throw RenderError("structural similarity needs images of at least " + std::to_string(ssim_window) + " x " +
                      std::to_string(ssim_window) + " px, not " + std::to_string(a.width) + " x " +
                      std::to_string(a.height));
  static const auto taps = gaussian_taps();
  const int w = a.width, h = a.height;
  // Only the pixels whose window lies inside the image are averaged, so the
  // horizontal pass is needed only for columns radius .. w - radius - 1 and
  // no border rule (reflection) is ever used.
  const std::size_t width = static_cast<std::size_t>(w), cols = width - 2 * radius;
  const std::size_t rows = static_cast<std::size_t>(h);
  // The five quantities the window averages: x, y, x^2, y^2, x y, a plane
  // each; then the same planes filtered along rows. Every inner loop runs
  // along a row, contiguous, so the compiler vectorizes it.
  std::array<std::vector<double>, 5> plane, filtered;
  for (auto& p : plane) p.resize(width * rows);
  for (auto& f : filtered) f.resize(cols * rows);
  std::array<std::vector<double>, 5> window;  // one output row of each, filtered both ways
  for (auto& v : window) v.resize(cols);
  double total = 0;
  for (int channel = 0; channel < 3; ++channel) {
    for (std::size_t i = 0; i < width * rows; ++i) {
      const double x = a.rgba[4 * i + static_cast<std::size_t>(channel)];
      const double y = b.rgba[4 * i + static_cast<std::size_t>(channel)];
      plane[0][i] = x, plane[1][i] = y, plane[2][i] = x * x, plane[3][i] = y * y, plane[4][i] = x * y;
    }
    for (std::size_t q = 0; q < 5; ++q)
      for (std::size_t y = 0; y < rows; ++y) filter(plane[q].data() + y * width, 1, cols, taps, filtered[q].data() + y * cols);
    double channel_sum = 0;
    for (std::size_t y = radius; y + radius < rows; ++y) {
      for (std::size_t q = 0; q < 5; ++q) filter(filtered[q].data() + (y - radius) * cols, cols, cols, taps, window[q].data());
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
