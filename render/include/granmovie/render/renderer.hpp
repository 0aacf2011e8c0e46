#pragma once
// Renderer: draws a Frame off screen with OSMesa (llvmpipe, OpenGL core
// profile) into an Image.
//
// Geometry (docs/figures-and-movies.md, "Image geometry"): the box fills the image, x left to right, z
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

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "granmovie/frame.hpp"
#include "granmovie/render/error.hpp"
#include "granmovie/render/image.hpp"
#include "granmovie/render/look.hpp"
#include "granmovie/render/overlay.hpp"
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
  // Walls (Frame::walls): each a band from its box edge to its surface where
  // the frame has it (a vibrating floor moves), at least wall_width thick.
  Rgb wall_color{70, 90, 115};
  Rgb thermal_wall_color{200, 60, 40};  // thermal walls, told apart
  double wall_width = 2.0;           // px; 0 = walls not drawn
  std::optional<Rgb> outline;        // box outline, none by default
  double outline_width = 1.0;        // px
  bool antialias = true;             // false: a pixel is covered or not (disks only)
  // Rough disks (frames with orientations): a radius drawn from each disk's
  // centre to its rim at its orientation, so that spin shows in movies.
  bool orientation_marks = true;
  DiskPass disk_pass = DiskPass::Automatic;

  // Colour by a property (look.hpp): the colormap's colour at each disk's
  // value, between range[0] and range[1] (in the quantity's unit); without
  // a range, from 0 to the first frame's 99th percentile (cluster sizes:
  // from 1 to the number of disks), then fixed for a FrameHistory's frames.
  ColorBy color_by = ColorBy::Species;
  Colormap colormap = Colormap::Viridis;
  std::optional<std::array<double, 2>> range;  // lo < hi; lo > 0 on a log scale
  std::optional<ColorScale> scale;             // default: log for cluster sizes, else linear
  std::optional<bool> colorbar;                // default: on when colouring by a property (not by label)
  std::optional<double> neighbourhood;         // m, > 0; local area fraction within it; default 4 x the largest radius
  std::optional<double> cluster_gap;           // m, > 0; contact: distance < a_i + a_j + gap; default the smallest radius / 10
  ClusterColors cluster_colors = ClusterColors::Size;

  // The part of the periodic plane drawn (docs/figures-and-movies.md, "Image
  // geometry"): the box, or the region {x0, z0, x1, z1} (m; x1 < x0 or a
  // negative x0 crosses the edge), or tile[0] x tile[1] periodic images of
  // the box side by side. The view fills the width x height px box area.
  std::optional<std::array<double, 4>> region;
  std::array<int, 2> tile{1, 1};

  // Beside the box: the profiles panel (density, and temperature, of each
  // species against Z = z / a_L, this frame's and the running mean over a
  // FrameHistory's frames) in profile_bins bins over the box height.
  Layout layout = Layout::Frame;
  Panel panel = Panel::Density;
  int profile_bins = 40;
  // The panel's temperatures over this unit (mass-unit (m/s)^2): with the
  // coldest reservoir's temperature T1, tau = T / T1 as `granmovie profiles`
  // draws it; none: T itself.
  std::optional<double> panel_temperature_unit;
  // The running mean takes only the frames at this simulated time (s) or
  // later: a transient left out; before it the panel shows each frame alone.
  double panel_mean_from = 0;
  std::vector<std::string> species_name;  // the panel's legend; "species K" beyond the list

  // The simulated time and title (movie frames): none by default; in a
  // margin above the box, or over a corner of it on a white plate of
  // `overlay_opacity` (0 transparent .. 1 opaque).
  Overlay overlay = Overlay::None;
  std::string title;
  OverlayPosition overlay_position = OverlayPosition::Margin;
  double overlay_opacity = 1.0;

  bool by_property() const { return color_by != ColorBy::Species; }
  bool by_label() const { return color_by == ColorBy::Cluster && cluster_colors == ClusterColors::Label; }
  ColorScale color_scale() const {
    return scale.value_or(color_by == ColorBy::Cluster ? ColorScale::Log : ColorScale::Linear);
  }
  bool shows_colorbar() const { return colorbar.value_or(by_property() && !by_label()); }

  Rgb color_of(std::size_t species) const {
    return species < species_color.size() ? species_color[species] : default_species_color(species);
  }
  // Black for the first species, light grey for the others (the paper's Figure 1).
  static Rgb default_species_color(std::size_t species) {
    return species == 0 ? Rgb{0, 0, 0} : Rgb{200, 200, 200};
  }
};

// The size of the images a style makes: the box area (width x height) and
// the margins beside it (colour bar, profiles panel, the time and title).
// Known before any frame is drawn, so that a movie can be opened first.
struct PageSize {
  int width = 0, height = 0;
  friend bool operator==(const PageSize&, const PageSize&) = default;
};
PageSize page_size(const RenderStyle& style);

class FrameHistory;

// One renderer per thread: it makes its OSMesa context current on the
// calling thread at every render.
//
// The first renderer of a process tunes glibc's allocator for the whole
// process: freed memory up to 64 MB stays in the heap, and blocks up to 32 MB
// come from it (mallopt M_TRIM_THRESHOLD and M_MMAP_THRESHOLD), so that each
// frame reuses the last one's buffers instead of mapping them afresh (1.3 to
// 2 ms of a 3 ms frame of 1,296 disks). Any GLIBC_TUNABLES in the
// environment, whatever it sets, turns this off (the program's own tuning
// stands); a program that calls mallopt itself should do so after making its
// first renderer.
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
  // One frame of a sequence (a movie, `render --all`): the colour range
  // fixed at the first, clusters keeping their labels, the profiles' running
  // mean (frame_history.hpp). Without a history each frame stands alone.
  void render(const Frame& frame, const RenderStyle& style, Image& image, FrameHistory* history);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace granmovie::render
