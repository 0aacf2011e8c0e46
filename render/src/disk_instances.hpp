#pragma once
// DiskInstances: a Frame turned into what the GPU draws, on the CPU (no GL
// here, so it is tested alone): one instance per disk and per periodic copy
// of it in the view (the box, a region of it, or tiled images of it), and
// per band (reservoir line, box outline), in pixel coordinates of the box
// area with y counted from its top (y = h - (z - z0) * scale), so that GL's
// row 0 is the image's top row and glReadPixels fills the image in order.
//
// Each disk's colour is picked here, and only here (pick_colors): its
// species' colour, or the colormap's at its value of the property the style
// colours by; both disk passes draw what this gives them.

#include <array>
#include <cassert>
#include <cstdint>
#include <cstring>
#include <vector>

#include "disk_values.hpp"
#include "granmovie/frame.hpp"
#include "granmovie/render/renderer.hpp"

namespace granmovie::render::detail {

struct HistoryState;

// A disk (kind 0: centre a, b and radius c, px), an axis-aligned band
// (kind 1: [a, c] x [b, d], px) or a segment from (a, b) to (c, d) of
// half-width kind - 2 px (kind >= 2: a rough disk's orientation mark), with
// its colour. 24 bytes.
struct Instance {
  float a, b, c, d;
  std::uint8_t rgba[4];
  float kind;
};

// The part of the periodic plane drawn, in m: [x0, x0 + width) x [z0, z0 + height).
struct View {
  double x0 = 0, z0 = 0, width = 0, height = 0;
};
// The box; the region (x1 < x0 wraps: the width is x1 + box width - x0); or
// tile[0] x tile[1] images of the box. Throws RenderError for a region that
// is empty, larger than the box or outside [-box, box].
View view_of(const Frame& frame, const RenderStyle& style);

// The value a colour-by-property mode maps to colour t in [0, 1].
double color_position(double value, std::array<double, 2> range, ColorScale scale);

struct DiskInstances {
  // [0, point_count): disks small enough for a point sprite and centred in
  // the image; then larger disks and off-image copies (quads), then bands.
  std::vector<Instance> instances;
  std::size_t point_count = 0;
  // Colour by a property: each disk's value (its quantity's unit; NaN where
  // it has none; empty for clusters, coloured per group) and the range that
  // mapped values to colours.
  std::vector<double> values;
  std::array<double, 2> range{0, 1};

  // Throws RenderError for a frame that cannot be drawn (no box, species
  // indices or radii that do not fit). max_point_size: GL's largest point
  // (px). With a history: its colour range and cluster labels are used and
  // kept (the frame is taken in by the caller, HistoryState::done).
  void build(const Frame& frame, const RenderStyle& style, float max_point_size, HistoryState* history = nullptr);
  // Only each disk's colour (into colors_), as build picks it; with
  // two_threads, large frames' values take two threads.
  void pick_colors(const Frame& frame, const RenderStyle& style, HistoryState* history, bool two_threads = true);
  // Only the instances (of a checked frame), as build makes them: each
  // disk's colour as pick_colors gave it, or with owners its index in the
  // frame in place of its colour (owner_of reads it back), for paint.
  void build_geometry(const Frame& frame, const RenderStyle& style, float max_point_size, bool owners);
  // Whether build's two steps are worth taking apart, on two threads (the
  // geometry and what is made of it alongside the colours): frames large
  // enough for two threads, coloured by a property, whose values of 10^6
  // disks take about as long on one thread as the geometry and its sort.
  static bool colors_alongside(const Frame& frame, const RenderStyle& style);
  // The disk instances from index `from` on take their owners' colours:
  // once, after build_geometry with owners and pick_colors. With the grid
  // pass, GridPass::sort has copied the points before, with their owners,
  // and the points [0, point_count) are left holding owners, not colours.
  void paint(std::size_t from);
  static std::uint32_t owner_of(const std::uint8_t (&rgba)[4]) {
    std::uint32_t owner;
    std::memcpy(&owner, rgba, 4);
    return owner;
  }
  // The colour pick_colors gave disk `owner` of a frame coloured by a property.
  const std::array<std::uint8_t, 4>& color_of_owner(std::uint32_t owner) const {
    assert(owner < colors_.size());
    return colors_[owner];
  }
  // The farthest any point-sprite disk reaches (radius + the 1 px edge), px.
  float max_sprite_reach() const;
  // The colour build gave disk i (RGBA).
  std::array<std::uint8_t, 4> color_of(const Frame& frame, std::size_t i) const {
    return by_disk_ ? colors_[i] : species_colors_[static_cast<std::size_t>(frame.species[i])];
  }

 private:
  // The walls as bands, after the reservoir lines (build_geometry).
  void add_walls(const Frame& frame, const RenderStyle& style, const View& view, double sx, double sy);
  void add_marks(const Frame& frame, const View& view, double sx, double sy, double width, double height, bool owners);
  std::vector<Instance> large_;  // scratch, kept between frames
  std::size_t disk_count_ = 0;   // instances of disks (the marks, then the bands follow)
  std::size_t marks_end_ = 0;    // one past the last orientation mark
  // colors_ per disk: its cluster's group's, color_of_group(g), taken once
  // for a disk alone and once for each group of two or more.
  template <class ColorOfGroup>
  void color_by_group(bool two, ColorOfGroup color_of_group);
  bool by_disk_ = false;
  std::vector<std::array<std::uint8_t, 4>> species_colors_, colors_;
  Clusters clusters_;
  std::vector<std::int64_t> labels_;  // without a history
  std::vector<std::int64_t> group_labels_;
  std::vector<double> scratch_;
};

// Throws RenderError unless the frame can be drawn.
void check_frame(const Frame& frame);

}  // namespace granmovie::render::detail
