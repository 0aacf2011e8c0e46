#include "granmovie/render/antialiased_pixel.hpp"

#include <algorithm>

namespace granmovie::render {
namespace {

// Luma Y of YIQ (the weights pixelmatch uses), in levels.
double luma(const std::uint8_t* p) { return 0.29889531 * p[0] + 0.58662247 * p[1] + 0.11448223 * p[2]; }

bool same_color(const std::uint8_t* a, const std::uint8_t* b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; }

// Three or more of the 8 neighbours of (x, y) have its exact colour (a pixel
// on the border counts one already, as in rule 1).
bool in_flat_area(const Image& image, int x, int y) {
  const int x0 = std::max(x - 1, 0), x1 = std::min(x + 1, image.width - 1);
  const int y0 = std::max(y - 1, 0), y1 = std::min(y + 1, image.height - 1);
  const std::uint8_t* centre = image.pixel(x, y);
  int same = (x == 0 || x == image.width - 1 || y == 0 || y == image.height - 1) ? 1 : 0;
  for (int v = y0; v <= y1; ++v)
    for (int u = x0; u <= x1; ++u) {
      if (u == x && v == y) continue;
      if (same_color(image.pixel(u, v), centre) && ++same > 2) return true;
    }
  return false;
}

}  // namespace

bool antialiased_pixel(const Image& image, const Image& other, int x, int y) {
  const int x0 = std::max(x - 1, 0), x1 = std::min(x + 1, image.width - 1);
  const int y0 = std::max(y - 1, 0), y1 = std::min(y + 1, image.height - 1);
  const double centre = luma(image.pixel(x, y));
  int equal = (x == 0 || x == image.width - 1 || y == 0 || y == image.height - 1) ? 1 : 0;
  double darkest = 0, brightest = 0;  // luma differences from the centre
  int dark_x = 0, dark_y = 0, bright_x = 0, bright_y = 0;
  for (int v = y0; v <= y1; ++v)
    for (int u = x0; u <= x1; ++u) {
      if (u == x && v == y) continue;
      const double delta = luma(image.pixel(u, v)) - centre;
      if (delta == 0) {
        if (++equal > 2) return false;  // rule 1: a flat area
      } else if (delta < darkest) {
        darkest = delta, dark_x = u, dark_y = v;
      } else if (delta > brightest) {
        brightest = delta, bright_x = u, bright_y = v;
      }
    }
  if (darkest == 0 || brightest == 0) return false;  // rule 2
  // Rule 3.
  return (in_flat_area(image, dark_x, dark_y) && in_flat_area(other, dark_x, dark_y)) ||
         (in_flat_area(image, bright_x, bright_y) && in_flat_area(other, bright_x, bright_y));
}

void AntialiasedPixels::prepare() {
  const int w = images_[0]->width, h = images_[0]->height;
  for (int side = 0; side < 2; ++side) {
    luma_[side].resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    flat_[side].resize(luma_[side].size());
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
        luma_[side][i] = luma(images_[side]->pixel(x, y));
        flat_[side][i] = in_flat_area(*images_[side], x, y) ? 1 : 0;
      }
  }
  prepared_ = true;
}

// antialiased_pixel(image `side`, the other, x, y), from the planes.
bool AntialiasedPixels::in(int side, int x, int y) const {
  const int w = images_[0]->width, h = images_[0]->height;
  const auto at = [w](int u, int v) { return static_cast<std::size_t>(v) * static_cast<std::size_t>(w) + static_cast<std::size_t>(u); };
  const int x0 = std::max(x - 1, 0), x1 = std::min(x + 1, w - 1);
  const int y0 = std::max(y - 1, 0), y1 = std::min(y + 1, h - 1);
  const std::vector<double>& luma_plane = luma_[side];
  const double centre = luma_plane[at(x, y)];
  int equal = (x == 0 || x == w - 1 || y == 0 || y == h - 1) ? 1 : 0;
  double darkest = 0, brightest = 0;
  std::size_t dark = 0, bright = 0;
  for (int v = y0; v <= y1; ++v)
    for (int u = x0; u <= x1; ++u) {
      if (u == x && v == y) continue;
      const double delta = luma_plane[at(u, v)] - centre;
      if (delta == 0) {
        if (++equal > 2) return false;
      } else if (delta < darkest) {
        darkest = delta, dark = at(u, v);
      } else if (delta > brightest) {
        brightest = delta, bright = at(u, v);
      }
    }
  if (darkest == 0 || brightest == 0) return false;
  return (flat_[0][dark] && flat_[1][dark]) || (flat_[0][bright] && flat_[1][bright]);
}

bool AntialiasedPixels::in_either(int x, int y) {
  if (!prepared_) prepare();
  return in(0, x, y) || in(1, x, y);
}

}  // namespace granmovie::render
