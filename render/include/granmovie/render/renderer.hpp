#pragma once
// Renderer: draws a Frame off screen with OSMesa (llvmpipe, OpenGL core
// profile) into an Image.
//
// Geometry (DESIGN.md section 3): the box fills the image, x left to right, z
// bottom to top; a disk at (x, z) of radius a covers the pixels whose centres
// lie within a * scale of its centre, with an anti-aliased edge one pixel wide
// (coverage = clamp(a*scale - d + 1/2, 0, 1) at distance d). Disks that cross
// an edge are drawn on every side they touch, corners included. Reservoir
// lines span the full width at their heights. A disk is one point sprite (or,
// when larger than the largest point or centred outside the image, one
// instanced quad) whose fragment shader computes the coverage from the pixel
// centre: sprites and quads give identical pixels, sprites cost a third less
// at 10^6 disks (tools/bench/bench_render).

#include <memory>
#include <optional>

#include "granmovie/frame.hpp"
#include "granmovie/render/image.hpp"

namespace granmovie::render {

struct RenderStyle {
  int width = 1024, height = 1024;   // px
  Rgb background{255, 255, 255};
  Rgb reservoir_color{0, 0, 0};
  double reservoir_width = 1.5;      // px; 0 = no lines
  std::optional<Rgb> outline;        // box outline, none by default
  double outline_width = 1.0;        // px
  bool antialias = true;             // false: a pixel is covered or not (disks only)
};

// One renderer per thread: it makes its OSMesa context current on the
// calling thread at every render.
class Renderer {
 public:
  Renderer();  // throws std::runtime_error if no OSMesa context can be made
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Image render(const Frame& frame, const RenderStyle& style);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace granmovie::render
