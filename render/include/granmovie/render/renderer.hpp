#pragma once
// Renderer: draws a Frame off screen with OSMesa (llvmpipe, OpenGL core
// profile) into an Image.
//
// Geometry (docs/run-file.md, "Image geometry"): the box fills the image, x left to right, z
// bottom to top; a disk at (x, z) of radius a covers the pixels whose centres
// lie within a * scale of its centre, with an anti-aliased edge one pixel wide
// (coverage = clamp(a*scale - d + 1/2, 0, 1) at distance d; below a radius of
// half a pixel scaled so that the disk's ink is its area). Disks that cross an
// edge are drawn on every side they touch, corners included. Reservoir lines
// span the full width at their heights.
//
// Two ways to reach the pixels, chosen by the number of disks per pixel
// (tools/bench/bench_render measures both): one point sprite per disk (or,
// when larger than the largest point or centred outside the image, one
// instanced quad), cheapest for a few thousand disks; or the grid pass, a
// per-pixel gather over a grid of disks, about 5x cheaper at 10^6 disks, where
// llvmpipe's per-vertex cost dominates the sprites. They give the same pixels
// wherever one disk covers a pixel; where two do (touching disks), sprites
// composite in drawing order and the grid pass adds the coverages.

#include <memory>
#include <optional>
#include <vector>

#include "granmovie/frame.hpp"
#include "granmovie/render/error.hpp"
#include "granmovie/render/image.hpp"
#include "granmovie/render/rgb.hpp"

namespace granmovie::render {

// How disks reach the pixels (the image is the same either way, to a level
// where disks overlap): one point sprite per disk, or the grid pass (a
// per-pixel gather over a grid of disks), cheaper when there are many small
// disks per pixel. `automatic` picks by the number of disks per pixel.
enum class DiskPass { Automatic, Sprites, Grid };

// The largest image side the renderer makes (px).
inline constexpr int max_image_side = 16384;

struct RenderStyle {
  int width = 1024, height = 1024;   // px, each in [1, max_image_side]
  // Per species; a species beyond the list is drawn in default_species_color().
  std::vector<Rgb> species_color;
  Rgb background{255, 255, 255};
  Rgb reservoir_color{0, 0, 0};
  double reservoir_width = 1.5;      // px; 0 = no lines
  std::optional<Rgb> outline;        // box outline, none by default
  double outline_width = 1.0;        // px
  bool antialias = true;             // false: a pixel is covered or not (disks only)
  DiskPass disk_pass = DiskPass::Automatic;

  Rgb color_of(std::size_t species) const {
    return species < species_color.size() ? species_color[species] : default_species_color(species);
  }
  // Black for the first species, light grey for the others (the paper's Figure 1).
  static Rgb default_species_color(std::size_t species) {
    return species == 0 ? Rgb{0, 0, 0} : Rgb{200, 200, 200};
  }
};

// One renderer per thread: it makes its OSMesa context current on the
// calling thread at every render.
class Renderer {
 public:
  Renderer();  // throws RenderError if no OSMesa context can be made
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Image render(const Frame& frame, const RenderStyle& style);
  // The same into `image`, reusing its pixel buffer: for frame after frame.
  // (A fresh 4 MB image per frame can cost more than the drawing: when the
  // allocator returns it to the system, each frame page-faults it back in.)
  void render(const Frame& frame, const RenderStyle& style, Image& image);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace granmovie::render
