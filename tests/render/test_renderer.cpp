// The renderer against arithmetic (area, centroid, periodic copies), against
// golden images, and for determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "frames.hpp"
#include "granmovie/io/run_reader.hpp"
#include "granmovie/render/image_compare.hpp"
#include "granmovie/render/png_file.hpp"
#include "granmovie/render/renderer.hpp"
#include "granmovie/scene/scene_file.hpp"
#include "granmovie/sim/simulation.hpp"

using namespace granmovie;
namespace fs = std::filesystem;

namespace {

render::Renderer& renderer() {
  static render::Renderer r;
  return r;
}

struct Blob {
  double area = 0, cx = 0, cy = 0;  // px; cy counted from the bottom (z up)
};

// Coverage of a black disk on white: (255 - red) / 255 per pixel.
Blob measure(const render::Image& img, int x0, int y0, int x1, int y1) {
  Blob b;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const double c = (255.0 - img.pixel(x, y)[0]) / 255.0;
      b.area += c;
      b.cx += c * (x + 0.5);
      b.cy += c * (img.height - y - 0.5);
    }
  b.cx /= b.area;
  b.cy /= b.area;
  return b;
}

render::RenderStyle style(int w, int h) {
  render::RenderStyle s;
  s.width = w;
  s.height = h;
  return s;
}

}  // namespace

TEST(Renderer, DiskAreaAndCentroidMatchPositionAndRadius) {
  // A box of 1 m on 200 px: scale 200 px/m. Disks at sub-pixel positions.
  for (double r_px : {3.3, 10.0, 27.6}) {
    Frame f = test::empty_frame(1.0, 1.0);
    f.species_radius = {r_px / 200.0, 0.1};
    const double x = 0.4123, z = 0.5871;
    test::add_disk(f, x, z, 0);
    const auto img = renderer().render(f, style(200, 200));
    const Blob b = measure(img, 0, 0, 200, 200);
    EXPECT_NEAR(b.area, std::numbers::pi * r_px * r_px, 0.01 * std::numbers::pi * r_px * r_px + 1.0) << r_px;
    EXPECT_NEAR(b.cx, x * 200, 0.02) << r_px;
    EXPECT_NEAR(b.cy, z * 200, 0.02) << r_px;
  }
}

TEST(Renderer, PeriodicCopiesAppearWhereTheyMust) {
  // A disk of 12 px radius centred 5 px from the left and 4 px from the
  // bottom edge: a quarter-ish in each corner, the whole area in all.
  Frame f = test::empty_frame(1.0, 1.0);
  f.species_radius = {12.0 / 200.0, 0.1};
  test::add_disk(f, 5.0 / 200.0, 4.0 / 200.0, 0);
  const auto img = renderer().render(f, style(200, 200));
  const Blob all = measure(img, 0, 0, 200, 200);
  EXPECT_NEAR(all.area, std::numbers::pi * 144, 0.01 * std::numbers::pi * 144);
  // Each corner holds a piece; the middle is empty.
  EXPECT_GT(measure(img, 0, 180, 20, 200).area, 50);     // bottom-left
  EXPECT_GT(measure(img, 180, 180, 200, 200).area, 20);  // bottom-right
  EXPECT_GT(measure(img, 0, 0, 20, 20).area, 10);        // top-left
  EXPECT_GT(measure(img, 180, 0, 200, 20).area, 5);      // top-right
  EXPECT_EQ(measure(img, 40, 40, 160, 160).area, 0);
}

TEST(Renderer, ReservoirLinesAcrossTheFullWidth) {
  Frame f = test::empty_frame(1.0, 1.0);
  f.reservoir_z = {0.25};
  auto s = style(100, 100);
  s.reservoir_width = 2.0;
  const auto img = renderer().render(f, s);
  // z = 0.25 is 25 px from the bottom: rows 74 and 75 from the top are covered.
  for (int x = 0; x < 100; ++x) {
    EXPECT_EQ(img.pixel(x, 74)[0], 0);
    EXPECT_EQ(img.pixel(x, 75)[0], 0);
    EXPECT_EQ(img.pixel(x, 72)[0], 255);
    EXPECT_EQ(img.pixel(x, 77)[0], 255);
  }
}

TEST(Renderer, SameFrameSameBytes) {
  const Frame f = test::edge_cases();
  EXPECT_EQ(renderer().render(f, style(400, 200)), renderer().render(f, style(400, 200)));
}

// Golden images: compared with granmovie compare's code at its default
// tolerance. GRANMOVIE_UPDATE_GOLDENS=1 rewrites them (a deliberate act).
void check_golden(const render::Image& img, const std::string& name) {
  const fs::path golden = fs::path("tests/render/golden") / name;
  if (const char* update = std::getenv("GRANMOVIE_UPDATE_GOLDENS"); update && std::string(update) == "1") {
    render::write_png(golden, img);
    GTEST_SKIP() << "golden rewritten: " << golden;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " missing; GRANMOVIE_UPDATE_GOLDENS=1 writes it";
  const auto expected = render::read_png(golden);
  const auto c = render::compare_images(expected, img, 32);
  ASSERT_TRUE(c.same_size);
  EXPECT_EQ(c.bad_pixels, 0) << name << ": rms " << c.rms << ", max " << c.max_difference;
}

TEST(Golden, HandBuiltFrameWithEdgesCornerLinesNonSquareBox) {
  auto s = style(400, 200);
  s.outline = Rgb{255, 0, 0};
  check_golden(renderer().render(test::edge_cases(), s), "edge_cases.png");
}

TEST(Golden, FixedSeedPaperScene) {
  auto scene = scene::load_scene_file("assets/scenes/paper/r0.90_T1.toml", {"run.warmup=0", "run.duration=0.05"});
  sim::Simulation simulation(scene);
  simulation.run();
  Frame f = simulation.frame();
  check_golden(renderer().render(f, style(512, 512)), "paper_r0.90_t0.05.png");
}
