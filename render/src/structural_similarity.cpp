#include "granmovie/render/structural_similarity.hpp"

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "granmovie/render/error.hpp"

namespace granmovie::render {
namespace {

constexpr int radius = ssim_window / 2;  // 5 px
constexpr double sigma = 1.5;            // px
constexpr double C1 = (0.01 * 255) * (0.01 * 255), C2 = (0.03 * 255) * (0.03 * 255);

// The normalised 1D Gaussian; the 2D window is its outer product.
std::array<double, ssim_window> gaussian_taps() {
  std::array<double, ssim_window> w{};
  double sum = 0;
  for (int k = -radius; k <= radius; ++k) sum += w[static_cast<std::size_t>(k + radius)] = std::exp(-0.5 * k * k / (sigma * sigma));
  for (double& v : w) v /= sum;
  return w;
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
  const int cols = w - 2 * radius;
  const std::size_t plane = static_cast<std::size_t>(cols) * static_cast<std::size_t>(h);
  // Row-filtered x, y, x^2, y^2, x y.
  std::vector<double> fx(plane), fy(plane), fxx(plane), fyy(plane), fxy(plane);
  double total = 0;
  for (int channel = 0; channel < 3; ++channel) {
    for (int y = 0; y < h; ++y) {
      const std::uint8_t* pa = a.pixel(0, y) + channel;
      const std::uint8_t* pb = b.pixel(0, y) + channel;
      const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(cols);
      for (int c = 0; c < cols; ++c) {
        double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
        for (int k = 0; k < ssim_window; ++k) {
          const double wk = taps[static_cast<std::size_t>(k)];
          const double xa = pa[4 * (c + k)], yb = pb[4 * (c + k)];
          sx += wk * xa, sy += wk * yb, sxx += wk * xa * xa, syy += wk * yb * yb, sxy += wk * xa * yb;
        }
        const std::size_t i = row + static_cast<std::size_t>(c);
        fx[i] = sx, fy[i] = sy, fxx[i] = sxx, fyy[i] = syy, fxy[i] = sxy;
      }
    }
    double channel_sum = 0;
    std::vector<double> mx(static_cast<std::size_t>(cols)), my(mx), mxx(mx), myy(mx), mxy(mx);
    for (int y = radius; y < h - radius; ++y) {
      std::fill(mx.begin(), mx.end(), 0.0), std::fill(my.begin(), my.end(), 0.0);
      std::fill(mxx.begin(), mxx.end(), 0.0), std::fill(myy.begin(), myy.end(), 0.0);
      std::fill(mxy.begin(), mxy.end(), 0.0);
      for (int k = 0; k < ssim_window; ++k) {
        const double wk = taps[static_cast<std::size_t>(k)];
        const std::size_t row = static_cast<std::size_t>(y - radius + k) * static_cast<std::size_t>(cols);
        for (std::size_t c = 0; c < mx.size(); ++c) {
          mx[c] += wk * fx[row + c], my[c] += wk * fy[row + c], mxx[c] += wk * fxx[row + c];
          myy[c] += wk * fyy[row + c], mxy[c] += wk * fxy[row + c];
        }
      }
      for (std::size_t c = 0; c < mx.size(); ++c) {
        const double ux = mx[c], uy = my[c];
        const double vx = mxx[c] - ux * ux, vy = myy[c] - uy * uy, vxy = mxy[c] - ux * uy;
        channel_sum += ((2 * ux * uy + C1) * (2 * vxy + C2)) / ((ux * ux + uy * uy + C1) * (vx + vy + C2));
      }
    }
    total += channel_sum / (static_cast<double>(cols) * (h - 2 * radius));
  }
  return total / 3;
}

}  // namespace granmovie::render
