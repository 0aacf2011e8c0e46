// The CPU half of the renderer, without GL: which instances a frame becomes
// (disks, their periodic copies, bands), where, in which colour, and which
// frames are refused.
#include <gtest/gtest.h>

#include <algorithm>

#include "disk_instances.hpp"
#include "frames.hpp"
#include "granmovie/render/error.hpp"

using namespace granmovie;
using render::detail::DiskInstances;
using render::detail::Instance;

namespace {

render::RenderStyle style(int w, int h) {
  render::RenderStyle s;
  s.width = w;
  s.height = h;
  s.species_color = {{10, 20, 30}, {40, 50, 60}};
  return s;
}

std::vector<Instance> disks_of(const DiskInstances& d) {
  std::vector<Instance> out;
  std::copy_if(d.instances.begin(), d.instances.end(), std::back_inserter(out), [](const Instance& i) { return i.kind == 0; });
  return out;
}

}  // namespace

TEST(Instances, OneDiskInsideIsOnePointAtItsPixel) {
  Frame f = test::empty_frame(2.0, 1.0);
  test::add_disk(f, 0.5, 0.25, 1);  // radius 0.05 m
  DiskInstances d;
  d.build(f, style(400, 200), 64.0f);
  ASSERT_EQ(d.point_count, 1u);
  const Instance& i = d.instances[0];
  EXPECT_FLOAT_EQ(i.a, 100.0f);              // x = 0.5 m * 200 px/m
  EXPECT_FLOAT_EQ(i.b, 200.0f - 50.0f);      // y from the top: 200 - 0.25 * 200
  EXPECT_FLOAT_EQ(i.c, 10.0f);               // 0.05 m * 200 px/m
  EXPECT_EQ(i.rgba[0], 40);
  EXPECT_EQ(i.rgba[2], 60);
  EXPECT_EQ(d.max_sprite_reach(), 11.0f);    // the radius and the 1 px edge
}

TEST(Instances, EdgeAndCornerDisksGetTheirPeriodicCopies) {
  Frame f = test::empty_frame(1.0, 1.0);
  test::add_disk(f, 0.01, 0.5, 0);   // across the left edge: 2 copies
  test::add_disk(f, 0.5, 0.99, 0);   // across the top: 2
  test::add_disk(f, 0.99, 0.01, 0);  // across the bottom-right corner: 4
  DiskInstances d;
  d.build(f, style(100, 100), 64.0f);
  const auto disks = disks_of(d);
  ASSERT_EQ(disks.size(), 8u);
  // The corner disk at (99, 99) px from the top-left is also drawn at
  // (-1, 99), (99, -1) and (-1, -1): off-image centres, so as quads.
  int corner_copies = 0;
  for (const auto& i : disks)
    if ((i.a == 99.0f || i.a == -1.0f) && (i.b == 99.0f || i.b == -1.0f)) ++corner_copies;
  EXPECT_EQ(corner_copies, 4);
  EXPECT_EQ(d.point_count, 3u);  // one centred in the image per disk
}

TEST(Instances, ReservoirLinesAndOutlineAreBands) {
  Frame f = test::edge_cases();
  auto s = style(400, 200);
  s.outline = render::Rgb{255, 0, 0};
  DiskInstances d;
  d.build(f, s, 64.0f);
  const auto bands = std::count_if(d.instances.begin(), d.instances.end(), [](const Instance& i) { return i.kind == 1; });
  EXPECT_EQ(bands, 2 + 4);  // two lines, four sides of the outline
  s.reservoir_width = 0;
  s.outline.reset();
  d.build(f, s, 64.0f);
  EXPECT_TRUE(std::none_of(d.instances.begin(), d.instances.end(), [](const Instance& i) { return i.kind == 1; }));
}

TEST(Instances, FramesThatCannotBeDrawnAreRefused) {
  DiskInstances d;
  Frame f = test::empty_frame(1.0, 1.0);
  test::add_disk(f, 0.5, 0.5, 2);  // only species 0 and 1 exist
  EXPECT_THROW(d.build(f, style(64, 64), 64.0f), render::RenderError);
  f.species = {-1};
  EXPECT_THROW(d.build(f, style(64, 64), 64.0f), render::RenderError);
  f.species = {0, 0};  // more indices than disks
  EXPECT_THROW(d.build(f, style(64, 64), 64.0f), render::RenderError);
  f = test::empty_frame(0.0, 1.0);
  EXPECT_THROW(d.build(f, style(64, 64), 64.0f), render::RenderError);
}

TEST(Instances, SpeciesWithoutAColourGetTheDefault) {
  Frame f = test::empty_frame(1.0, 1.0);
  test::add_disk(f, 0.5, 0.5, 1);
  auto s = style(64, 64);
  s.species_color.resize(1);
  DiskInstances d;
  d.build(f, s, 64.0f);
  EXPECT_EQ(d.instances[0].rgba[0], render::RenderStyle::default_species_color(1).r);
}
