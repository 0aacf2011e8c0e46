#include "granmovie/render/image.hpp"

#include <algorithm>
#include <cstring>

namespace granmovie::render {

void blit(Image& dst, const Image& src, int x, int y) {
  // The rows and columns of src that land inside dst, copied a row at a time.
  const int x0 = std::max(0, -x), x1 = std::min(src.width, dst.width - x);
  if (x0 >= x1) return;
  for (int row = std::max(0, -y); row < std::min(src.height, dst.height - y); ++row)
    std::memcpy(dst.pixel(x + x0, y + row), src.pixel(x0, row), static_cast<std::size_t>(x1 - x0) * 4);
}

}  // namespace granmovie::render
