#include "disk_instances.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "granmovie/render/error.hpp"

namespace granmovie::render::detail {
namespace {

Instance band(double x0, double y0, double x1, double y1, Rgb c) {
  return {static_cast<float>(x0), static_cast<float>(y0), static_cast<float>(x1), static_cast<float>(y1),
          {c.r, c.g, c.b, 255}, 1.0f};
}

}  // namespace

void check_frame(const Frame& frame) {
  if (!(frame.box[0] > 0 && frame.box[1] > 0 && std::isfinite(frame.box[0]) && std::isfinite(frame.box[1])))
    throw RenderError("renderer: the frame has no box");
  if (frame.species.size() != frame.position.size())
    throw RenderError("renderer: the frame has " + std::to_string(frame.position.size()) + " positions but " +
                      std::to_string(frame.species.size()) + " species indices");
  for (double a : frame.species_radius)
    if (!(a > 0 && std::isfinite(a))) throw RenderError("renderer: a species radius is not a positive number");
  const auto species = static_cast<std::int64_t>(frame.species_radius.size());
  for (const std::int32_t k : frame.species)
    if (k < 0 || k >= species)
      throw RenderError("renderer: species index " + std::to_string(k) + " out of range (the frame has " +
                        std::to_string(species) + " species)");
}

void DiskInstances::build(const Frame& frame, const RenderStyle& style, float max_point_size) {
  check_frame(frame);
  instances.clear();
  instances.reserve(frame.size() + frame.size() / 8 + 16);
  const double w = style.width, h = style.height;
  const double sx = w / frame.box[0], sy = h / frame.box[1];
  // One radius scale for both axes (the geometric mean): disks stay round
  // when the image aspect matches the box, as it should.
  const double sr = std::sqrt(sx * sy);
  std::vector<std::array<std::uint8_t, 4>> colors;
  for (std::size_t k = 0; k < frame.species_radius.size(); ++k) {
    const Rgb c = style.color_of(k);
    colors.push_back({c.r, c.g, c.b, 255});
  }
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const double x = frame.position[i][0] * sx, y = h - frame.position[i][1] * sy;
    if (!std::isfinite(x) || !std::isfinite(y)) continue;  // nothing to draw (a damaged file)
    const double r = frame.radius(i) * sr;
    const auto& c = colors[static_cast<std::size_t>(frame.species[i])];
    const double reach = r + 1.0;  // the anti-aliased edge reaches one pixel further
    // Periodic copies on every side the disk (or its edge) touches.
    const int x_shifts[2] = {0, x - reach < 0 ? 1 : (x + reach > w ? -1 : 0)};
    const int y_shifts[2] = {0, y - reach < 0 ? 1 : (y + reach > h ? -1 : 0)};
    const bool sprite = 2.0 * reach <= max_point_size;
    for (int a = 0; a < (x_shifts[1] ? 2 : 1); ++a)
      for (int b = 0; b < (y_shifts[1] ? 2 : 1); ++b) {
        const double cx = x + x_shifts[a] * w, cy = y + y_shifts[b] * h;
        // GL drops a point whose centre lies outside the image: such copies are quads.
        const bool inside = cx >= 0 && cx < w && cy >= 0 && cy < h;
        (sprite && inside ? instances : large_)
            .push_back({static_cast<float>(cx), static_cast<float>(cy), static_cast<float>(r), 0.0f,
                        {c[0], c[1], c[2], c[3]}, 0.0f});
      }
  }
  // Disks that fit a point sprite are drawn as points (one vertex each, the
  // cheapest primitive for llvmpipe at large N); larger ones, and the bands,
  // as instanced quads after them.
  point_count = instances.size();
  instances.insert(instances.end(), large_.begin(), large_.end());
  large_.clear();
  if (style.reservoir_width > 0) {
    const double half = 0.5 * style.reservoir_width;
    for (double z : frame.reservoir_z) {
      const double y = h - z * sy;
      for (double shift : {0.0, h, -h})
        if (y + shift + half + 1 > 0 && y + shift - half - 1 < h)
          instances.push_back(band(-1, y + shift - half, w + 1, y + shift + half, style.reservoir_color));
    }
  }
  if (style.outline && style.outline_width > 0) {
    const double t = style.outline_width;
    const Rgb c = *style.outline;
    instances.push_back(band(0, 0, w, t, c));
    instances.push_back(band(0, h - t, w, h, c));
    instances.push_back(band(0, 0, t, h, c));
    instances.push_back(band(w - t, 0, w, h, c));
  }
}

float DiskInstances::max_sprite_reach() const {
  float reach = 0;
  for (std::size_t i = 0; i < point_count; ++i) reach = std::max(reach, instances[i].c + 1.0f);
  return reach;
}

}  // namespace granmovie::render::detail
