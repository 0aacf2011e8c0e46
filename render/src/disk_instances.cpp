#include "disk_instances.hpp"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "granmovie/render/error.hpp"
#include "history_state.hpp"

namespace granmovie::render::detail {
namespace {

// A mark's colour: black over a light disk, white over a dark one (by the
// colour's luminance, Rec. 709 weights on the 8-bit levels).
std::array<std::uint8_t, 4> mark_color(const std::uint8_t (&disk)[4]) {
  const double luminance = 0.2126 * disk[0] + 0.7152 * disk[1] + 0.0722 * disk[2];
  return luminance > 140 ? std::array<std::uint8_t, 4>{0, 0, 0, 255} : std::array<std::uint8_t, 4>{255, 255, 255, 255};
}

Instance band(double x0, double y0, double x1, double y1, Rgb c) {
  return {static_cast<float>(x0), static_cast<float>(y0), static_cast<float>(x1), static_cast<float>(y1),
          {c.r, c.g, c.b, 255}, 1.0f};
}

// The shifts k (in box sizes, 0 first when it is one of them) for which an
// extent [p + k period - reach, p + k period + reach] (px) meets [0, size).
// Fills `out` and returns how many.
int shifts(double p, double period, double reach, double size, int (&out)[18]) {
  const double lo = std::floor((-reach - p) / period) + 1, hi = std::ceil((size + reach - p) / period) - 1;
  int count = 0;
  if (lo <= 0 && hi >= 0) out[count++] = 0;
  for (double k = lo; k <= hi && count < 18; ++k)
    if (k != 0) out[count++] = static_cast<int>(k);
  return count;
}

// The value below which `fraction` of the finite values lie (at most 65,536
// of them, taken evenly through the frame: the first frame of 10^6 disks is
// not held up by a full selection).
double percentile(const std::vector<double>& values, double fraction, std::vector<double>& scratch) {
  scratch.clear();
  const std::size_t stride = std::max<std::size_t>(1, values.size() / 65536);
  for (std::size_t i = 0; i < values.size(); i += stride)
    if (std::isfinite(values[i])) scratch.push_back(values[i]);
  if (scratch.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto k = static_cast<std::size_t>(std::min<double>(static_cast<double>(scratch.size() - 1),
                                                           std::floor(fraction * static_cast<double>(scratch.size()))));
  std::nth_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(k), scratch.end());
  return scratch[k];
}

// The range of a frame's values when the style gives none: from 0 to the
// 99th percentile, so that a few fast disks do not darken all the others
// (on a log scale from the 1st percentile of the positive values). Cluster
// sizes: from 1 to the number of disks, since the first frame of a movie (a
// gas, often) says nothing of the clusters to come.
std::array<double, 2> automatic_range(const std::vector<double>& values, std::size_t disks, const RenderStyle& style,
                                      std::vector<double>& scratch) {
  const bool sizes = style.color_by == ColorBy::Cluster;
  if (style.color_by == ColorBy::AngularVelocity && style.color_scale() == ColorScale::Linear) {
    // A signed quantity on a diverging map: symmetric about 0, to the 99th
    // percentile of |w|, so that white is no spin.
    std::vector<double> magnitude(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) magnitude[i] = std::abs(values[i]);
    double hi = percentile(magnitude, 0.99, scratch);
    if (!(hi > 0)) hi = 1;
    return {-hi, hi};
  }
  double lo = sizes ? 1.0 : 0.0;
  double hi = sizes ? static_cast<double>(disks) : percentile(values, 0.99, scratch);
  if (style.color_scale() == ColorScale::Log && !sizes) {
    std::vector<double> positive;
    for (double v : values)
      if (v > 0) positive.push_back(v);
    lo = percentile(positive, 0.01, scratch);
    if (!(lo > 0)) lo = 1e-300;
  }
  if (!(hi > lo)) hi = style.color_scale() == ColorScale::Log ? lo * 10 : lo + 1;  // all values alike
  return {lo, hi};
}

}  // namespace

double color_position(double value, std::array<double, 2> range, ColorScale scale) {
  if (scale == ColorScale::Log) {
    if (!(value > 0)) return std::isnan(value) ? value : 0.0;
    return (std::log(value) - std::log(range[0])) / (std::log(range[1]) - std::log(range[0]));
  }
  return (value - range[0]) / (range[1] - range[0]);
}

View view_of(const Frame& f, const RenderStyle& style) {
  const double w = f.box[0], h = f.box[1];
  if (!style.region) {
    const int nx = std::max(1, style.tile[0]), nz = std::max(1, style.tile[1]);
    return {0, 0, nx * w, nz * h};
  }
  const auto& r = *style.region;
  const auto side = [](double a, double b, double period, const char* axis) {
    if (!(a >= -period && a <= period && b >= -period && b <= period))
      throw RenderError(std::string("renderer: the region's ") + axis + " bounds must lie within [-" +
                        std::to_string(period) + ", " + std::to_string(period) + "] m (the box and its images beside it)");
    const double extent = b > a ? b - a : b + period - a;
    if (!(extent > 0) || extent > period)
      throw RenderError(std::string("renderer: the region's ") + axis + " extent must be in (0, " +
                        std::to_string(period) + "] m (empty, or larger than the box)");
    return extent;
  };
  const double width = side(r[0], r[2], w, "x"), height = side(r[1], r[3], h, "z");
  return {r[0], r[1], width, height};
}

void check_frame(const Frame& frame) {
  if (!(frame.box[0] > 0 && frame.box[1] > 0 && std::isfinite(frame.box[0]) && std::isfinite(frame.box[1])))
    throw RenderError("renderer: the frame has no box");
  if (frame.species.size() != frame.position.size())
    throw RenderError("renderer: the frame has " + std::to_string(frame.position.size()) + " positions but " +
                      std::to_string(frame.species.size()) + " species indices");
  for (double a : frame.species_radius)
    if (!(a > 0 && std::isfinite(a))) throw RenderError("renderer: a species radius is not a positive number");
  if (!frame.disk_radius.empty() && frame.disk_radius.size() != frame.position.size())
    throw RenderError("renderer: the frame has " + std::to_string(frame.position.size()) + " positions but " +
                      std::to_string(frame.disk_radius.size()) + " disk radii");
  for (double a : frame.disk_radius)
    if (!(a > 0 && std::isfinite(a))) throw RenderError("renderer: a disk radius is not a positive number");
  const auto species = static_cast<std::int64_t>(frame.species_radius.size());
  for (const std::int32_t k : frame.species)
    if (k < 0 || k >= species)
      throw RenderError("renderer: species index " + std::to_string(k) + " out of range (the frame has " +
                        std::to_string(species) + " species)");
}

void DiskInstances::pick_colors(const Frame& frame, const RenderStyle& style, HistoryState* history, bool two_threads) {
  species_colors_.clear();
  for (std::size_t k = 0; k < frame.species_radius.size(); ++k) {
    const Rgb c = style.color_of(k);
    species_colors_.push_back({c.r, c.g, c.b, 255});
  }
  by_disk_ = style.by_property();
  if (!by_disk_) return;
  // Over the disks drawn (each its own radius in a scene with a spread).
  const double smallest = frame.smallest_radius(), largest = frame.largest_radius();
  const std::size_t n = frame.size();
  colors_.resize(n);
  // Two threads for large frames, when the caller has no use for the other.
  const std::size_t two_from = two_threads ? two_threads_from : std::numeric_limits<std::size_t>::max();
  const bool two = n >= two_from;
  switch (style.color_by) {
    case ColorBy::Species: break;
    case ColorBy::Speed: speeds(frame, values); break;
    case ColorBy::KineticEnergy: kinetic_energies(frame, values); break;
    case ColorBy::AngularVelocity: angular_velocities(frame, values); break;
    case ColorBy::RotationalEnergy: rotational_energies(frame, values); break;
    case ColorBy::LocalAreaFraction:
      local_area_fractions(frame, style.neighbourhood.value_or(4.0 * largest), values, two_from);
      break;
    case ColorBy::Cluster: {
      values.clear();  // colours per group: no value per disk is needed
      // The members listed: the colours are given group by group (below).
      find_clusters(frame, style.cluster_gap.value_or(0.1 * smallest), clusters_, two_from, true);
      if (style.by_label()) {
        // Labels carried from the history's last frame (none: numbered afresh).
        std::vector<std::int64_t>& labels = history ? history->labels : labels_;
        std::int64_t fresh = 0;
        std::int64_t& next = history ? history->next_label : fresh;
        if (!history) labels.clear();
        match_labels(clusters_, labels, next, group_labels_);
        color_by_group(two, [this](std::size_t g) -> std::array<std::uint8_t, 4> {
          const Rgb c = group_labels_[g] < 0 ? unclustered_color : label_color(group_labels_[g]);
          return {c.r, c.g, c.b, 255};
        });
        return;
      }
      break;
    }
  }
  if (history && history->range) range = *history->range;
  else range = style.range ? *style.range : automatic_range(values, n, style, scratch_);
  if (history && !history->range) history->range = range;
  // A 256-entry lookup of the colormap: one multiply per disk.
  std::array<std::array<std::uint8_t, 4>, 256> lut;
  for (int k = 0; k < 256; ++k) {
    const Rgb c = colormap_color(style.colormap, (k + 0.5) / 256.0);
    lut[static_cast<std::size_t>(k)] = {c.r, c.g, c.b, 255};
  }
  const ColorScale scale = style.color_scale();
  const auto color_at = [&lut, this, scale](double value) {
    const double t = color_position(value, range, scale);
    const double clamped = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
    return lut[static_cast<std::size_t>(std::min(255.0, std::floor(256.0 * clamped)))];
  };
  if (style.color_by == ColorBy::Cluster) {
    // Cluster sizes: a colour per group, not per disk (the log scale's
    // logarithm was most of the colouring), and per size for the sizes most
    // groups have (no more of them than the frame has disks: a small frame
    // is not charged 4,096 logarithms).
    std::array<std::array<std::uint8_t, 4>, 4096> by_size;
    const std::size_t tabled = std::min(by_size.size(), n + 1);
    for (std::size_t size = 0; size < tabled; ++size) by_size[size] = color_at(static_cast<double>(size));
    color_by_group(two, [&](std::size_t g) {
      const auto size = static_cast<std::size_t>(clusters_.size[g]);
      return size < tabled ? by_size[size] : color_at(static_cast<double>(size));
    });
    return;
  }
  in_two_parts(two, [&](int part) {
    const auto [from, to] = part_of(part, n, two);
    for (std::size_t i = from; i < to; ++i) colors_[i] = color_at(values[i]);
  });
}

template <class ColorOfGroup>
void DiskInstances::color_by_group(bool two, ColorOfGroup color_of_group) {
  const std::size_t n = clusters_.group.size(), groups = clusters_.size.size();
  assert(clusters_.first.size() == groups + 1);  // find_clusters listed the members
  // Most disks of a frame are alone: they are given a lone disk's colour in
  // one fill, and then the members of each group of two or more theirs.
  // (Read per disk, its group's colour was a random read each.)
  std::size_t lone = 0;
  while (lone < groups && clusters_.size[lone] != 1) ++lone;
  if (lone < groups) {
    const std::array<std::uint8_t, 4> lone_color = color_of_group(lone);
    in_two_parts(two, [&](int part) {
      const auto [from, to] = part_of(part, n, two);
      std::fill(colors_.begin() + static_cast<std::ptrdiff_t>(from), colors_.begin() + static_cast<std::ptrdiff_t>(to), lone_color);
    });
  }
  const std::vector<std::uint32_t>& clustered = clusters_.clustered;
  in_two_parts(two, [&](int part) {
    const auto [from, to] = part_of(part, clustered.size(), two);
    for (std::size_t c = from; c < to; ++c) {
      const std::uint32_t g = clustered[c];
      const std::array<std::uint8_t, 4> color = color_of_group(g);
      for (std::uint32_t k = clusters_.first[g]; k < clusters_.first[g + 1]; ++k) colors_[clusters_.members[k]] = color;
    }
  });
}

void DiskInstances::build(const Frame& frame, const RenderStyle& style, float max_point_size, HistoryState* history) {
  check_frame(frame);
  pick_colors(frame, style, history);
  build_geometry(frame, style, max_point_size, false);
}

bool DiskInstances::colors_alongside(const Frame& frame, const RenderStyle& style) {
  // (An owner is 4 bytes.)
  return style.by_property() && frame.size() >= two_threads_from && frame.size() <= UINT32_MAX;
}

void DiskInstances::paint(std::size_t from) {
  const std::size_t count = disk_count_ > from ? disk_count_ - from : 0;
  const bool two = count >= two_threads_from;
  in_two_parts(two, [&](int part) {
    const auto [first, last] = part_of(part, count, two);
    for (std::size_t k = from + first; k < from + last; ++k) {
      const std::uint32_t owner = owner_of(instances[k].rgba);
      assert(owner < colors_.size());  // built with owners, not painted yet
      std::memcpy(instances[k].rgba, colors_[owner].data(), 4);
    }
  });
  for (std::size_t k = disk_count_; k < marks_end_; ++k) {  // marks over their disks' colours
    const std::uint32_t owner = owner_of(instances[k].rgba);
    assert(owner < colors_.size());
    const std::uint8_t d[4] = {colors_[owner][0], colors_[owner][1], colors_[owner][2], colors_[owner][3]};
    std::memcpy(instances[k].rgba, mark_color(d).data(), 4);
  }
}

void DiskInstances::build_geometry(const Frame& frame, const RenderStyle& style, float max_point_size, bool owners) {
  instances.clear();
  instances.reserve(frame.size() + frame.size() / 8 + 16);
  const double w = style.width, h = style.height;
  const View view = view_of(frame, style);
  const double sx = w / view.width, sy = h / view.height;
  // One radius scale for both axes (the geometric mean): disks stay round
  // when the image aspect matches the view, as it should.
  const double sr = std::sqrt(sx * sy);
  // The box's size in px (the period of the copies) and the view's origin.
  const double px_w = frame.box[0] * sx, px_h = frame.box[1] * sy;
  int xs[18], zs[18];
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const double x = (frame.position[i][0] - view.x0) * sx, z = (frame.position[i][1] - view.z0) * sy;
    if (!std::isfinite(x) || !std::isfinite(z)) continue;  // nothing to draw (a damaged file)
    const double r = frame.radius(i) * sr;
    std::array<std::uint8_t, 4> c;
    if (owners) {
      const auto owner = static_cast<std::uint32_t>(i);
      std::memcpy(c.data(), &owner, 4);
    } else {
      c = color_of(frame, i);
    }
    const double reach = r + 1.0;  // the anti-aliased edge reaches one pixel further
    // Periodic copies on every side the disk (or its edge) touches, and in
    // every image of the box the view holds.
    const int nx = shifts(x, px_w, reach, w, xs), nz = shifts(z, px_h, reach, h, zs);
    const bool sprite = 2.0 * reach <= max_point_size;
    for (int a = 0; a < nx; ++a)
      for (int b = 0; b < nz; ++b) {
        const double cx = x + xs[a] * px_w, cy = h - (z + zs[b] * px_h);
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
  disk_count_ = instances.size();
  if (style.orientation_marks && frame.orientation.size() == frame.size()) add_marks(frame, view, sx, sy, w, h, owners);
  marks_end_ = instances.size();
  if (style.reservoir_width > 0) {
    const double half = 0.5 * style.reservoir_width;
    for (double z_line : frame.reservoir_z) {
      const double z = (z_line - view.z0) * sy;
      const int count = shifts(z, px_h, half + 1, h, zs);
      for (int b = 0; b < count; ++b) {
        const double y = h - (z + zs[b] * px_h);
        instances.push_back(band(-1, y - half, w + 1, y + half, style.reservoir_color));
      }
    }
  }
  if (style.wall_width > 0) add_walls(frame, style, view, sx, sy);
  if (style.outline && style.outline_width > 0) {
    // The box's edges in the view; at the image's border, inside it.
    const double t = style.outline_width;
    const Rgb c = *style.outline;
    const auto edges = [&](double origin, double period, double size, auto emit) {
      for (double k = std::ceil((origin - t) / period); k * period - origin <= size + t; ++k) {
        const double at = k * period - origin;  // px
        const double lo = std::clamp(at - 0.5 * t, 0.0, std::max(0.0, size - t));
        emit(lo, lo + t);
      }
    };
    edges(view.z0 * sy, px_h, h, [&](double lo, double hi) { instances.push_back(band(0, h - hi, w, h - lo, c)); });
    edges(view.x0 * sx, px_w, w, [&](double lo, double hi) { instances.push_back(band(lo, 0, hi, h, c)); });
  }
}

// Rough disks: a radius from each disk's centre to its rim at its
// orientation phi (counter-clockwise from +x; the image's y runs down), on
// every copy of the disk the view holds; only on disks of 2 px radius or
// more, where a line can be seen. Its half-width is a tenth of the radius
// (at least half a pixel), in the kind it is drawn with (2 + half-width).
void DiskInstances::add_marks(const Frame& frame, const View& view, double sx, double sy, double width, double height,
                              bool owners) {
  const double sr = std::sqrt(sx * sy);
  const double px_w = frame.box[0] * sx, px_h = frame.box[1] * sy;
  int xs[18], zs[18];
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const double x = (frame.position[i][0] - view.x0) * sx, z = (frame.position[i][1] - view.z0) * sy;
    const double r = frame.radius(i) * sr, phi = frame.orientation[i];
    if (!std::isfinite(x) || !std::isfinite(z) || !std::isfinite(phi) || r < 2.0) continue;
    const double half = std::max(0.5, 0.1 * r), reach = r + 1.0;
    const double dx = (r - half) * std::cos(phi), dy = -(r - half) * std::sin(phi);
    std::uint8_t c[4];
    if (owners) {
      const auto owner = static_cast<std::uint32_t>(i);
      std::memcpy(c, &owner, 4);
    } else {
      const auto disk = color_of(frame, i);
      const std::uint8_t d[4] = {disk[0], disk[1], disk[2], disk[3]};
      std::memcpy(c, mark_color(d).data(), 4);
    }
    const int nx = shifts(x, px_w, reach, width, xs), nz = shifts(z, px_h, reach, height, zs);
    for (int a = 0; a < nx; ++a)
      for (int b = 0; b < nz; ++b) {
        const double cx = x + xs[a] * px_w, cy = height - (z + zs[b] * px_h);
        instances.push_back({static_cast<float>(cx), static_cast<float>(cy), static_cast<float>(cx + dx),
                             static_cast<float>(cy + dy), {c[0], c[1], c[2], c[3]}, static_cast<float>(2.0 + half)});
      }
  }
}

// Each wall as a band from its box edge to its surface (the edge + the
// frame's offset, inward), at least wall_width thick, in every image of the
// box the view holds, clipped to the image: a vibrating floor's band grows
// and shrinks frame by frame; a static wall is a line of wall_width at the
// edge, inside the image (over the edges of the disks that touch it).
void DiskInstances::add_walls(const Frame& frame, const RenderStyle& style, const View& view, double sx, double sy) {
  const double w = style.width, h = style.height, t = style.wall_width;
  const double px_w = frame.box[0] * sx, px_h = frame.box[1] * sy;
  for (std::size_t side = 0; side < std::min<std::size_t>(frame.walls.size(), 4); ++side) {
    const Frame::Wall& wall = frame.walls[side];
    if (!wall.present) continue;
    const Rgb c = wall.thermal ? style.thermal_wall_color : style.wall_color;
    const bool along_z = side < 2;  // bottom, top: across z; left, right: across x
    const bool far = side == 1 || side == 3;  // top, right: the edge at the box's far side
    const double period = along_z ? px_h : px_w, size = along_z ? h : w;
    const double origin = (along_z ? view.z0 : view.x0) * (along_z ? sy : sx);
    const double depth = std::max(wall.offset * (along_z ? sy : sx), t);  // px, edge to surface
    // The wall's edge in image k of the box, px from the view's low side.
    for (double k = std::floor((origin - depth) / period); k * period - origin <= size + depth; ++k) {
      const double edge = k * period - origin + (far ? period : 0);
      const double lo = std::max(0.0, far ? edge - depth : edge), hi = std::min(size, far ? edge : edge + depth);
      if (!(hi > lo)) continue;
      if (along_z) instances.push_back(band(0, h - hi, w, h - lo, c));
      else instances.push_back(band(lo, 0, hi, h, c));
    }
  }
}

float DiskInstances::max_sprite_reach() const {
  float reach = 0;
  for (std::size_t i = 0; i < point_count; ++i) reach = std::max(reach, instances[i].c + 1.0f);
  return reach;
}

}  // namespace granmovie::render::detail
