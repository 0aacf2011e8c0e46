#pragma once
// Image: RGBA8 pixels, rows from the top (as in PNG files).

#include <cstdint>
#include <vector>

#include "granmovie/render/rgb.hpp"

namespace granmovie::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, row 0 at the top

  Image() = default;
  Image(int w, int h, Rgb fill = {255, 255, 255})
      : width(w), height(h), rgba(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 255) {
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
      rgba[i] = fill.r;
      rgba[i + 1] = fill.g;
      rgba[i + 2] = fill.b;
    }
  }
  std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4]; }
  const std::uint8_t* pixel(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4];
  }
  friend bool operator==(const Image&, const Image&) = default;
};

// Copies src into dst with its top-left corner at (x, y), clipped.
void blit(Image& dst, const Image& src, int x, int y);

}  // namespace granmovie::render
