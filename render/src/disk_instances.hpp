#pragma once
// DiskInstances: a Frame turned into what the GPU draws, on the CPU (no GL
// here, so it is tested alone): one instance per disk and per periodic copy
// of it, and per band (reservoir line, box outline), in pixel coordinates with
// y counted from the image's top (y = h - z * scale), so that GL's row 0 is
// the image's top row and glReadPixels fills the image in order.

#include <cstdint>
#include <vector>

#include "granmovie/frame.hpp"
#include "granmovie/render/renderer.hpp"

namespace granmovie::render::detail {

// A disk (kind 0: centre a, b and radius c, px) or an axis-aligned band
// (kind 1: [a, c] x [b, d], px), with its colour. 24 bytes.
struct Instance {
  float a, b, c, d;
  std::uint8_t rgba[4];
  float kind;
};

struct DiskInstances {
  // [0, point_count): disks small enough for a point sprite and centred in
  // the image; then larger disks and off-image copies (quads), then bands.
  std::vector<Instance> instances;
  std::size_t point_count = 0;

  // Throws RenderError for a frame that cannot be drawn (no box, species
  // indices or radii that do not fit). max_point_size: GL's largest point (px).
  void build(const Frame& frame, const RenderStyle& style, float max_point_size);
  // The farthest any point-sprite disk reaches (radius + the 1 px edge), px.
  float max_sprite_reach() const;

 private:
  std::vector<Instance> large_;  // scratch, kept between frames
};

// Throws RenderError unless the frame can be drawn.
void check_frame(const Frame& frame);

}  // namespace granmovie::render::detail
