// The looks of issue "movies and figures people want to watch" against
// arithmetic: each colour mode (a disk's centre pixel is the colormap's colour
// at the disk's value, computed here by hand), the colormaps' published end
// entries, the colour bar's ticks, region and tile geometry, the profiles
// panel's curves against the profile values, the caption margin and corner
// plates, a sequence's fixed colour range; and goldens of each new look.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "frames.hpp"
#include "golden.hpp"
#include "granmovie/render/frame_history.hpp"
#include "granmovie/render/image_compare.hpp"
#include "granmovie/render/look.hpp"
#include "granmovie/render/png_file.hpp"
#include "granmovie/render/renderer.hpp"
#include "disk_instances.hpp"
#include "disk_values.hpp"
#include "page.hpp"
#include "profiles.hpp"

using namespace granmovie;
using test::check_golden;
namespace fs = std::filesystem;
using render::ColorBy;
using render::Colormap;
using render::Rgb;

namespace {

render::Renderer& renderer() {
  static render::Renderer r;
  return r;
}

// A unit box, radii 0.04 and 0.06 m (10 and 15 px at 256 px), masses 1 and 2.
Frame looks_frame() {
  Frame f;
  f.box = {1.0, 1.0};
  f.species_radius = {0.04, 0.06};
  f.species_mass = {1.0, 2.0};
  return f;
}

void add(Frame& f, double x, double z, int species, double vx = 0, double vz = 0) {
  f.position.push_back({x, z});
  f.species.push_back(species);
  f.velocity.push_back({vx, vz});
}

render::RenderStyle style(int w, int h) {
  render::RenderStyle s;
  s.width = w;
  s.height = h;
  s.reservoir_width = 0;
  return s;
}

// The pixel at (x, z) m of a box drawn in the w x h px box area at the page's top left.
Rgb pixel_at(const render::Image& img, const Frame& f, int w, int h, double x, double z, int top = 0) {
  const int px = static_cast<int>(x / f.box[0] * w), py = top + static_cast<int>(h - z / f.box[1] * h);
  const std::uint8_t* p = img.pixel(px, py);
  return {p[0], p[1], p[2]};
}

int distance(Rgb a, Rgb b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

::testing::AssertionResult near_color(Rgb got, Rgb want, int levels = 2) {
  if (distance(got, want) <= levels) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << render::to_string(got) << ", expected " << render::to_string(want)
                                       << " within " << levels << " levels";
}

}  // namespace

// matplotlib's tables, exactly: the first and last entries as its bytes=True
// makes them (floor(255 v) of _cm_listed.py's values).
TEST(Colormaps, EndsArePublishedTables) {
  EXPECT_EQ(render::colormap_color(Colormap::Viridis, 0), (Rgb{68, 1, 84}));      // 0.267004, 0.004874, 0.329415
  EXPECT_EQ(render::colormap_color(Colormap::Viridis, 1), (Rgb{253, 231, 36}));   // 0.993248, 0.906157, 0.143936
  EXPECT_EQ(render::colormap_color(Colormap::Magma, 0), (Rgb{0, 0, 3}));          // 0.001462, 0.000466, 0.013866
  EXPECT_EQ(render::colormap_color(Colormap::Magma, 1), (Rgb{251, 252, 191}));    // 0.987053, 0.991438, 0.749504
  EXPECT_EQ(render::colormap_color(Colormap::Cividis, 0), (Rgb{0, 34, 77}));      // 0.000000, 0.135112, 0.304751
  EXPECT_EQ(render::colormap_color(Colormap::Cividis, 1), (Rgb{253, 231, 55}));   // 0.995737, 0.909344, 0.217772
  EXPECT_EQ(render::colormap_color(Colormap::Gray, 0), (Rgb{0, 0, 0}));
  EXPECT_EQ(render::colormap_color(Colormap::Gray, 1), (Rgb{255, 255, 255}));
  EXPECT_EQ(render::colormap_color(Colormap::Gray, 0.5), (Rgb{128, 128, 128}));   // entry floor(256 * 0.5)
  // Entry floor(256 t); outside [0, 1] and NaN the ends.
  EXPECT_EQ(render::colormap_color(Colormap::Viridis, -3), render::colormap_color(Colormap::Viridis, 0));
  EXPECT_EQ(render::colormap_color(Colormap::Viridis, 7), render::colormap_color(Colormap::Viridis, 1));
  EXPECT_EQ(render::colormap_color(Colormap::Viridis, std::nan("")), render::colormap_color(Colormap::Viridis, 0));
}

TEST(ColorBy, SpeedAndKineticEnergyInEveryColormap) {
  Frame f = looks_frame();
  add(f, 0.2, 0.2, 0, 0.3, 0.4);   // speed 0.5, energy 0.125
  add(f, 0.5, 0.5, 1, 1.2, -0.5);  // speed 1.3, energy 1.69
  add(f, 0.8, 0.8, 0, 0, -1.9);    // speed 1.9, energy 1.805
  add(f, 0.2, 0.8, 1, 3, 4);       // speed 5 (above the range: the top colour)
  const double speed[] = {0.5, 1.3, 1.9, 5}, energy[] = {0.125, 1.69, 1.805, 25};
  for (Colormap map : {Colormap::Viridis, Colormap::Magma, Colormap::Cividis, Colormap::Gray}) {
    auto s = style(256, 256);
    s.color_by = ColorBy::Speed;
    s.colormap = map;
    s.range = std::array<double, 2>{0, 2};
    s.colorbar = false;
    const auto img = renderer().render(f, s);
    ASSERT_EQ(img.width, 256);
    for (std::size_t i = 0; i < f.size(); ++i)
      EXPECT_TRUE(near_color(pixel_at(img, f, 256, 256, f.position[i][0], f.position[i][1]),
                             render::colormap_color(map, speed[i] / 2)))
          << "speed, colormap " << render::colormap_names()[static_cast<std::size_t>(map)] << ", disk " << i;
    s.color_by = ColorBy::KineticEnergy;
    const auto e = renderer().render(f, s);
    for (std::size_t i = 0; i < f.size(); ++i)
      EXPECT_TRUE(near_color(pixel_at(e, f, 256, 256, f.position[i][0], f.position[i][1]),
                             render::colormap_color(map, energy[i] / 2)))
          << "kinetic energy, disk " << i;
  }
}

TEST(ColorBy, LocalAreaFractionCountsDisksWithinTheNeighbourhoodAcrossEdges) {
  Frame f = looks_frame();
  add(f, 0.30, 0.50, 0);   // A: B at 0.12 m; with R = 0.15, A and B
  add(f, 0.42, 0.50, 1);   // B: A, and C at 0.11 m
  add(f, 0.53, 0.50, 0);   // C: B (A is 0.23 m away)
  add(f, 0.02, 0.90, 0);   // D: E across the left edge, 0.06 m away
  add(f, 0.96, 0.90, 1);   // E: D
  const double R = 0.15, a0 = 0.04 * 0.04, a1 = 0.06 * 0.06;
  const double expected[] = {(a0 + a1) / (R * R), (2 * a0 + a1) / (R * R), (a0 + a1) / (R * R), (a0 + a1) / (R * R),
                             (a0 + a1) / (R * R)};
  auto s = style(256, 256);
  s.color_by = ColorBy::LocalAreaFraction;
  s.neighbourhood = R;
  s.range = std::array<double, 2>{0, 0.3};
  s.colorbar = false;
  const auto img = renderer().render(f, s);
  for (std::size_t i = 0; i < f.size(); ++i)
    EXPECT_TRUE(near_color(pixel_at(img, f, 256, 256, f.position[i][0], f.position[i][1]),
                           render::colormap_color(Colormap::Viridis, expected[i] / 0.3)))
        << "disk " << i << ": area fraction " << expected[i];
}

// Frames large enough that the colours are picked on one thread while the
// instances are built on another, each disk's index standing in for its
// colour until both are done: every disk still gets its own colour, drawn by
// the grid pass (1024 px: 1.5 px disks) and by sprites (2048 px: 3 px).
TEST(ColorBy, LargeFramesGiveEveryDiskItsOwnColour) {
  constexpr int side = 256;  // disks a side, 4 px apart at 1024 px, at pixel centres
  static_assert(side * side >= render::detail::two_threads_from);
  Frame f;
  f.box = {1.0, 1.0};
  f.species_radius = {1.5 / 1024};
  f.species_mass = {1.0};
  std::vector<double> speed;
  for (int row = 0; row < side; ++row)
    for (int col = 0; col < side; ++col) {
      const double v = ((row * side + col) * 7919 % 256 + 0.5) / 256;  // scattered, one per colormap entry
      add(f, (4 * col + 2.5) / 1024, (4 * row + 2.5) / 1024, 0, v, 0);
      speed.push_back(v);
    }
  for (const int w : {1024, 2048}) {
    auto s = style(w, w);
    s.color_by = ColorBy::Speed;
    s.range = std::array<double, 2>{0, 1};
    s.colorbar = false;
    const auto img = renderer().render(f, s);
    int wrong = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (!near_color(pixel_at(img, f, w, w, f.position[i][0], f.position[i][1]),
                      render::colormap_color(Colormap::Viridis, speed[i])) && ++wrong <= 5)
        ADD_FAILURE() << w << " px: disk " << i << ": "
                      << near_color(pixel_at(img, f, w, w, f.position[i][0], f.position[i][1]),
                                    render::colormap_color(Colormap::Viridis, speed[i])).message();
    EXPECT_EQ(wrong, 0) << "of " << f.size() << " disks at " << w << " px";
  }
}

// Frames large enough for the colours' thread, coloured by cluster: rows of
// blocks of 1, 2, 3 and 5 disks, the disks of a block 3.2 px apart (their
// radii 1.5 px and the gap 0.4 px: in contact), the blocks 5 px apart and the
// rows 4 px (not). Every disk is drawn in its block's size, or, by label,
// grey alone and in one colour, not grey, with its block, through the
// renderer (the colours and the geometry on two threads) and through
// DiskInstances::build (the colours on two threads).
TEST(ColorBy, LargeFramesColourEveryClusterWhole) {
  Frame f;
  f.box = {1.0, 1.0};
  f.species_radius = {1.5 / 1024};
  f.species_mass = {1.0};
  std::vector<int> block_size, block_of;
  int blocks = 0;
  for (int row = 0; row < 256; ++row) {
    double x = 2.5;
    for (int rep = 0; rep < 24; ++rep)
      for (const int size : {1, 2, 3, 5}) {
        for (int k = 0; k < size; ++k) {
          add(f, (x + 3.2 * k) / 1024, (4 * row + 2.5) / 1024, 0);
          block_size.push_back(size);
          block_of.push_back(blocks);
        }
        x += 3.2 * (size - 1) + 5;
        ++blocks;
      }
    ASSERT_LT(x - 5, 1024 + 2.5 - 5);  // the row's last disk 5 px or more from its first, across the edge
  }
  ASSERT_GE(f.size(), render::detail::two_threads_from);
  auto s = style(1024, 1024);
  s.color_by = ColorBy::Cluster;
  s.cluster_gap = 0.4 / 1024;
  s.range = std::array<double, 2>{1, 10};
  s.colorbar = false;
  const auto size_color = [&](std::size_t i) { return render::colormap_color(Colormap::Viridis, std::log(block_size[i]) / std::log(10.0)); };
  const auto sizes = renderer().render(f, s);
  int wrong = 0;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (!near_color(pixel_at(sizes, f, 1024, 1024, f.position[i][0], f.position[i][1]), size_color(i)) && ++wrong <= 5)
      ADD_FAILURE() << "disk " << i << " in a block of " << block_size[i];
  EXPECT_EQ(wrong, 0) << "of " << f.size() << " disks coloured by size";
  render::detail::DiskInstances direct;
  direct.build(f, s, 64);
  wrong = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Rgb want = size_color(i);
    const auto got = direct.color_of(f, i);
    if ((got[0] != want.r || got[1] != want.g || got[2] != want.b) && ++wrong <= 5)
      ADD_FAILURE() << "built: disk " << i << " in a block of " << block_size[i];
  }
  EXPECT_EQ(wrong, 0) << "of " << f.size() << " disks built coloured by size";

  s.cluster_colors = render::ClusterColors::Label;
  const auto labels = renderer().render(f, s);
  direct.build(f, s, 64);
  std::vector<Rgb> block_color(static_cast<std::size_t>(blocks));
  std::vector<char> seen(static_cast<std::size_t>(blocks), 0);
  wrong = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Rgb drawn = pixel_at(labels, f, 1024, 1024, f.position[i][0], f.position[i][1]);
    const auto built = direct.color_of(f, i);
    const Rgb b{built[0], built[1], built[2]};
    const auto k = static_cast<std::size_t>(block_of[i]);
    if (!seen[k]) block_color[k] = b, seen[k] = 1;
    const auto same = [](Rgb x, Rgb y) { return x.r == y.r && x.g == y.g && x.b == y.b; };
    const bool right = near_color(drawn, b) && (block_size[i] == 1 ? same(b, render::unclustered_color)
                                                                   : !same(b, render::unclustered_color) && same(b, block_color[k]));
    if (!right && ++wrong <= 5) ADD_FAILURE() << "disk " << i << " in a block of " << block_size[i];
  }
  EXPECT_EQ(wrong, 0) << "of " << f.size() << " disks coloured by label";
}

TEST(ColorBy, ClusterSizeAndLabelsAcrossTheEdge) {
  Frame f = looks_frame();
  // A chain of three (gaps 0.005 m < cluster_gap 0.01 m), a pair across the
  // top edge, and one alone (0.05 m from the chain's end: beyond the gap).
  add(f, 0.30, 0.50, 0);
  add(f, 0.385, 0.50, 0);   // 0.085 = 0.04 + 0.04 + 0.005
  add(f, 0.49, 0.50, 1);    // 0.105 = 0.04 + 0.06 + 0.005
  add(f, 0.70, 0.97, 0);
  add(f, 0.70, 0.075, 1);   // 0.105 across the top edge
  add(f, 0.645, 0.50, 0);   // 0.155 from the chain's last: 0.1 + 0.055
  auto s = style(256, 256);
  s.color_by = ColorBy::Cluster;
  s.cluster_gap = 0.01;
  s.range = std::array<double, 2>{1, 10};  // the log scale, cluster sizes' default
  s.colorbar = false;
  const double size[] = {3, 3, 3, 2, 2, 1};
  const auto img = renderer().render(f, s);
  for (std::size_t i = 0; i < f.size(); ++i)
    EXPECT_TRUE(near_color(pixel_at(img, f, 256, 256, f.position[i][0], f.position[i][1]),
                           render::colormap_color(Colormap::Viridis, std::log(size[i]) / std::log(10.0))))
        << "disk " << i << " in a cluster of " << size[i];
  // Labels: new clusters are numbered in the order of their groups (by first
  // disk in the cell grid's order; these 6 disks make a grid of one cell, so
  // disk order), the lone disk grey.
  s.cluster_colors = render::ClusterColors::Label;
  const auto labels = renderer().render(f, s);
  EXPECT_EQ(labels.width, 256);  // no colour bar for labels
  const Rgb expected[] = {render::label_color(0), render::label_color(0), render::label_color(0), render::label_color(1),
                          render::label_color(1), render::unclustered_color};
  for (std::size_t i = 0; i < f.size(); ++i)
    EXPECT_TRUE(near_color(pixel_at(labels, f, 256, 256, f.position[i][0], f.position[i][1]), expected[i])) << "disk " << i;
  // Through a sequence a cluster keeps its label: the chain breaks up, and
  // the pair, now the only cluster (which a fresh frame would label 0), is
  // still label 1.
  render::FrameHistory history;
  render::Image a, b;
  renderer().render(f, s, a, &history);
  Frame g = f;
  g.time = 1;
  g.position[0] = {0.1, 0.1};
  g.position[1] = {0.3, 0.3};
  g.position[2] = {0.5, 0.3};
  renderer().render(g, s, b, &history);
  for (std::size_t i : {3u, 4u})
    EXPECT_TRUE(near_color(pixel_at(b, g, 256, 256, g.position[i][0], g.position[i][1]), render::label_color(1))) << i;
  for (std::size_t i : {0u, 1u, 2u})
    EXPECT_TRUE(near_color(pixel_at(b, g, 256, 256, g.position[i][0], g.position[i][1]), render::unclustered_color)) << i;
  // Alone, the same frame numbers the pair afresh.
  const auto fresh = renderer().render(g, s);
  EXPECT_TRUE(near_color(pixel_at(fresh, g, 256, 256, g.position[3][0], g.position[3][1]), render::label_color(0)));
}

TEST(ColorBy, SequenceKeepsTheFirstFramesRange) {
  Frame f = looks_frame();
  add(f, 0.25, 0.5, 0, 0.5, 0);
  add(f, 0.75, 0.5, 0, 2, 0);
  for (int k = 0; k < 200; ++k) add(f, 0.05 + 0.0045 * k, 0.1, 0, 0, 0.01 * k / 199.0 * 200);  // speeds 0 .. 2
  auto s = style(256, 256);
  s.color_by = ColorBy::Speed;
  s.colorbar = false;
  render::FrameHistory history;
  render::Image a, b;
  renderer().render(f, s, a, &history);
  ASSERT_TRUE(history.color_range());
  const auto range = *history.color_range();
  EXPECT_EQ(range[0], 0.0);  // automatic: from 0 to the 99th percentile
  EXPECT_GT(range[1], 1.9);
  EXPECT_LE(range[1], 2.0);
  // The next frame twice as fast: the same range, so its disks are brighter.
  Frame g = f;
  g.time = 0.02;
  for (auto& v : g.velocity) v[0] *= 2, v[1] *= 2;
  renderer().render(g, s, b, &history);
  EXPECT_EQ(*history.color_range(), range);
  EXPECT_TRUE(near_color(pixel_at(b, g, 256, 256, 0.25, 0.5), render::colormap_color(Colormap::Viridis, 1 / range[1])));
  // Alone, that frame has a range of its own, twice as wide.
  const auto alone = renderer().render(g, s);
  EXPECT_TRUE(near_color(pixel_at(alone, g, 256, 256, 0.25, 0.5), render::colormap_color(Colormap::Viridis, 1 / (2 * range[1]))));
}

TEST(ColorBar, WidensTheImageAndItsTicksAreWhereTheirValuesAre) {
  Frame f = looks_frame();
  add(f, 0.5, 0.5, 0, 1, 0);
  auto s = style(256, 256);
  s.color_by = ColorBy::Speed;
  s.range = std::array<double, 2>{0, 2.5};
  render::detail::Fonts fonts;
  const auto layout = render::detail::page_layout(s, fonts);
  const auto img = renderer().render(f, s);
  ASSERT_EQ(img.width, 256 + layout.colorbar.width);
  ASSERT_EQ(img.height, 256);
  EXPECT_EQ(layout.colorbar.x, 256);
  // Ticks: 0, 0.5, ..., 2.5 (a step of 0.5 over [0, 2.5]).
  const auto ticks = render::detail::axis_ticks({0, 2.5}, render::ColorScale::Linear);
  ASSERT_EQ(ticks.size(), 6u);
  const char* labels[] = {"0", "0.5", "1.0", "1.5", "2.0", "2.5"};
  for (std::size_t k = 0; k < ticks.size(); ++k) {
    EXPECT_DOUBLE_EQ(ticks[k].value, 0.5 * static_cast<double>(k));
    EXPECT_DOUBLE_EQ(ticks[k].position, 0.2 * static_cast<double>(k));
    EXPECT_EQ(ticks[k].label, labels[k]);
  }
  const auto& bar = layout.bar;
  for (const auto& t : ticks) {
    // The tick's mark, black, just right of the gradient at the value's row.
    const int row = std::min(static_cast<int>(std::floor(bar.y + bar.height * (1 - t.position))), bar.y + bar.height - 1);
    const std::uint8_t* mark = img.pixel(bar.x + bar.width + 1, row);
    EXPECT_LE(mark[0] + mark[1] + mark[2], 3 * 40) << "no tick mark at " << t.label;
    // The gradient's colour in that row is the value's.
    const int inside = std::clamp(row, bar.y, bar.y + bar.height - 1);
    const std::uint8_t* g = img.pixel(bar.x + bar.width / 2, inside);
    EXPECT_TRUE(near_color({g[0], g[1], g[2]}, render::colormap_color(Colormap::Viridis, t.value / 2.5), 3)) << t.label;
  }
  // Between ticks, no mark.
  const int between = static_cast<int>(std::floor(bar.y + bar.height * (1 - 0.1)));
  const std::uint8_t* blank = img.pixel(bar.x + bar.width + 1, between);
  EXPECT_GT(blank[0], 200);
  // Off: no margin.
  s.colorbar = false;
  EXPECT_EQ(renderer().render(f, s).width, 256);
  // Log ticks: the powers of ten and 2 and 5 times them over two decades.
  const auto log_ticks = render::detail::axis_ticks({1, 100}, render::ColorScale::Log);
  std::vector<double> values;
  for (const auto& t : log_ticks) values.push_back(t.value);
  EXPECT_EQ(values, (std::vector<double>{1, 2, 5, 10, 20, 50, 100}));
  EXPECT_DOUBLE_EQ(log_ticks[3].position, 0.5);
}

TEST(View, RegionAcrossTheEdgesPlacesDisksByArithmetic) {
  Frame f = looks_frame();
  f.species_radius = {0.02, 0.03};
  add(f, 0.9, 0.9, 0);   // in the region's lower-left part
  add(f, 0.1, 0.1, 0);   // across both edges: the upper right
  add(f, 0.5, 0.5, 1);   // outside the region
  auto s = style(200, 200);
  for (const auto& region : {std::array<double, 4>{0.8, 0.8, 0.2, 0.2}, std::array<double, 4>{-0.2, -0.2, 0.2, 0.2}}) {
    s.region = region;
    const auto img = renderer().render(f, s);
    ASSERT_EQ(img.width, 200);
    // 0.4 m over 200 px: 500 px/m; x = (x - x0 mod 1) * 500, y = 200 - (z - z0 mod 1) * 500.
    const auto dark = [&](double px, double py) { return img.pixel(static_cast<int>(px), static_cast<int>(py))[0] < 40; };
    EXPECT_TRUE(dark(50, 150));   // (0.9, 0.9)
    EXPECT_TRUE(dark(150, 50));   // (0.1, 0.1)
    // A disk's extent: radius 0.02 m = 10 px.
    EXPECT_TRUE(dark(50 + 8.5, 150));
    EXPECT_FALSE(dark(50 + 11.5, 150));
    EXPECT_TRUE(dark(150, 50 - 8.5));
    EXPECT_FALSE(dark(150, 50 - 11.5));
    // Nothing else.
    double ink = 0;
    for (int y = 0; y < 200; ++y)
      for (int x = 0; x < 200; ++x) ink += 255 - img.pixel(x, y)[0];
    EXPECT_NEAR(ink / 255.0, 2 * std::numbers::pi * 100, 0.02 * 2 * std::numbers::pi * 100);
  }
  // A reservoir line in the region: z = 0.95 at y = 200 - 0.15 * 500 = 125.
  f.reservoir_z = {0.95};
  s.reservoir_width = 2;
  s.region = std::array<double, 4>{0.8, 0.8, 0.2, 0.2};
  const auto img = renderer().render(f, s);
  EXPECT_LT(img.pixel(100, 124)[0], 40);
  EXPECT_LT(img.pixel(100, 125)[0], 40);
  EXPECT_GT(img.pixel(100, 122)[0], 200);
  EXPECT_GT(img.pixel(100, 127)[0], 200);
}

TEST(View, TileRepeatsThePeriodicImages) {
  Frame f = looks_frame();
  f.box = {2.0, 1.0};
  f.species_radius = {0.05, 0.06};
  add(f, 0.5, 0.25, 0);
  add(f, 1.98, 0.5, 0);  // across the right edge
  auto s = style(300, 300);
  s.tile = {3, 2};
  const auto img = renderer().render(f, s);
  ASSERT_EQ(img.width, 300);
  ASSERT_EQ(img.height, 300);
  // 6 m x 2 m over 300 x 300 px: 50 px/m across, 150 px/m up (disks drawn
  // with the geometric mean, as for a box of another aspect).
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) {
      const double x = (0.5 + 2 * i) * 50, y = 300 - (0.25 + j) * 150;
      EXPECT_LT(img.pixel(static_cast<int>(x), static_cast<int>(y))[0], 40) << i << ", " << j;
      // The disk across the edge: whole at each seam between images.
      const int xe = static_cast<int>((1.98 + 2 * i) * 50), ye = static_cast<int>(300 - (0.5 + j) * 150);
      EXPECT_LT(img.pixel(xe, ye)[0], 40) << "seam " << i << ", " << j;
      if (xe + 2 < 300) {
        EXPECT_LT(img.pixel(xe + 2, ye)[0], 40) << "across the seam " << i << ", " << j;
      }
    }
  // At the image's left edge the copy from the right edge shows too.
  EXPECT_LT(img.pixel(0, 300 - 75)[0], 40);
}

TEST(ProfilesPanel, CurvesAreAtTheProfileValues) {
  Frame f = looks_frame();
  f.species_radius = {0.01, 0.02};
  // Species 0: 30 disks in bin 0 of 4, 10 in bin 2; species 1: 8 in bin 3.
  for (int k = 0; k < 30; ++k) add(f, 0.02 + 0.03 * k, 0.1, 0);
  for (int k = 0; k < 10; ++k) add(f, 0.05 + 0.09 * k, 0.6, 0);
  for (int k = 0; k < 8; ++k) add(f, 0.05 + 0.12 * k, 0.9, 1);
  auto s = style(256, 256);
  s.layout = render::Layout::FrameAndProfiles;
  s.profile_bins = 4;
  s.species_name = {"small", "large"};
  render::detail::Fonts fonts;
  const auto layout = render::detail::page_layout(s, fonts);
  const auto img = renderer().render(f, s);
  ASSERT_EQ(img.width, layout.width);
  ASSERT_EQ(img.height, layout.height);
  ASSERT_EQ(layout.plots.size(), 1u);
  // Densities (n / N * bins): species 0: 3, 0, 1, 0; species 1: 0, 0, 0, 4.
  render::detail::ProfileSums sums;
  render::detail::frame_profiles(f, 4, sums);
  const double density[2][4] = {{3, 0, 1, 0}, {0, 0, 0, 4}};
  for (int k = 0; k < 2; ++k)
    for (int b = 0; b < 4; ++b) EXPECT_DOUBLE_EQ(sums.density(k, b), density[k][b]);
  // The axis: the nice ceiling of 1.05 x the largest value, 4.2 -> 5.
  const double axis = 5;
  const auto& plot = layout.plots[0];
  const double z_max = 1.0 / 0.02;
  for (int k = 0; k < 2; ++k) {
    const Rgb c = render::detail::species_curve_color(static_cast<std::size_t>(k));
    for (int b = 0; b < 4; ++b) {
      if (k == 0 && b == 1) continue;  // both at 0 there: species 1's curve, drawn later, covers it
      // The row of the bin's centre (for the lowest bin the row above: the
      // curve ends at that centre); the curve's pixels in full colour there.
      const int row = static_cast<int>(render::detail::plot_y(plot, (b + 0.5) / 4 * z_max, z_max)) - (b == 0 ? 1 : 0);
      double sum = 0, n = 0;
      for (int x = plot.x; x < plot.x + plot.width; ++x) {
        const std::uint8_t* p = img.pixel(x, row);
        if (distance({p[0], p[1], p[2]}, c) <= 24) sum += x + 0.5, n += 1;
      }
      ASSERT_GT(n, 0) << "species " << k << ", bin " << b << ": no curve in row " << row;
      EXPECT_NEAR(sum / n, render::detail::plot_x(plot, density[k][b], axis), 2.0) << "species " << k << ", bin " << b;
    }
  }
}

TEST(Caption, InTheMarginOrOnAPlateOfTheGivenOpacity) {
  Frame f = looks_frame();
  f.time = 1.25;
  auto s = style(256, 256);
  s.background = {0, 0, 0};
  s.overlay = render::Overlay::Time;
  render::detail::Fonts fonts;
  const auto layout = render::detail::page_layout(s, fonts);
  const auto img = renderer().render(f, s);
  // The margin above the box: the box (black) starts below it.
  ASSERT_GT(layout.box.y, 0);
  EXPECT_EQ(img.height, 256 + layout.box.y);
  EXPECT_EQ(img.pixel(128, layout.box.y)[0], 0);
  EXPECT_EQ(img.pixel(250, layout.box.y - 1)[0], 255);  // white, right of the text
  // Inside the box, top right, half opaque: white over black is 128 off the text.
  s.overlay_position = render::OverlayPosition::TopRight;
  s.overlay_opacity = 0.5;
  const auto plate = renderer().render(f, s);
  ASSERT_EQ(plate.height, 256);
  EXPECT_NEAR(plate.pixel(255, 0)[0], 128, 1);
  EXPECT_EQ(plate.pixel(0, 0)[0], 0);
  EXPECT_EQ(plate.pixel(255, 255)[0], 0);
  s.overlay_position = render::OverlayPosition::BottomLeft;
  s.overlay_opacity = 1;
  const auto opaque = renderer().render(f, s);
  EXPECT_EQ(opaque.pixel(0, 255)[0], 255);
  EXPECT_EQ(opaque.pixel(255, 0)[0], 0);
}

// Goldens of each look, on the fixed hand-built frame with velocities
// (golden.hpp: compared at granmovie compare's default tolerance).
namespace {

// The edge-case frame with a velocity and mass per disk, and a clump.
Frame golden_frame() {
  Frame f = test::edge_cases();
  f.species_mass = {1.0, 8.0};
  for (std::size_t i = 0; i < f.size(); ++i)
    f.velocity.push_back({0.3 * static_cast<double>(i) - 1, 0.1 * static_cast<double>(i % 3)});
  for (int k = 0; k < 6; ++k) {
    test::add_disk(f, 0.3 + 0.052 * k, 0.8, 0);
    f.velocity.push_back({0.05 * k, 0});
  }
  f.time = 0.5;
  return f;
}

render::RenderStyle golden_style() {
  render::RenderStyle s;
  s.width = 400;
  s.height = 200;
  return s;
}

}  // namespace

TEST(Golden, ColorBySpeedWithColorBar) {
  auto s = golden_style();
  s.color_by = ColorBy::Speed;
  check_golden(renderer().render(golden_frame(), s), "speed_colorbar.png");
}

TEST(Golden, ColorByKineticEnergyMagma) {
  auto s = golden_style();
  s.color_by = ColorBy::KineticEnergy;
  s.colormap = Colormap::Magma;
  check_golden(renderer().render(golden_frame(), s), "kinetic_energy_magma.png");
}

TEST(Golden, ColorByLocalAreaFractionCividis) {
  auto s = golden_style();
  s.color_by = ColorBy::LocalAreaFraction;
  s.colormap = Colormap::Cividis;
  s.neighbourhood = 0.2;
  check_golden(renderer().render(golden_frame(), s), "local_area_fraction_cividis.png");
}

TEST(Golden, ColorByClusterSizeAndLabel) {
  auto s = golden_style();
  s.color_by = ColorBy::Cluster;
  s.cluster_gap = 0.01;
  check_golden(renderer().render(golden_frame(), s), "cluster_size.png");
  s.cluster_colors = render::ClusterColors::Label;
  check_golden(renderer().render(golden_frame(), s), "cluster_label.png");
}

TEST(Golden, RegionAndTileGray) {
  auto s = golden_style();
  s.color_by = ColorBy::Speed;
  s.colormap = Colormap::Gray;
  s.colorbar = false;
  s.region = std::array<double, 4>{1.5, 0.5, 0.5, 0.0};  // across the right edge
  s.outline = Rgb{255, 0, 0};
  check_golden(renderer().render(golden_frame(), s), "region.png");
  s.region.reset();
  s.tile = {2, 2};
  check_golden(renderer().render(golden_frame(), s), "tile.png");
}

TEST(Golden, ProfilesPanelAndCaption) {
  auto s = golden_style();
  s.layout = render::Layout::FrameAndProfiles;
  s.panel = render::Panel::DensityAndTemperature;
  s.profile_bins = 10;
  s.species_name = {"small", "large"};
  s.overlay = render::Overlay::Both;
  s.title = "Golden: the panel";
  check_golden(renderer().render(golden_frame(), s), "profiles_caption.png");
  s.layout = render::Layout::Frame;
  s.overlay_position = render::OverlayPosition::BottomRight;
  s.overlay_opacity = 0.6;
  check_golden(renderer().render(golden_frame(), s), "overlay_corner.png");
}
