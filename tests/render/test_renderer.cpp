// The renderer against arithmetic (area, centroid, periodic copies), against
// golden images, and for determinism.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <thread>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "child_process.hpp"
#include "frames.hpp"
#include "golden.hpp"
#include "granmovie/io/run_reader.hpp"
#include "granmovie/render/image_compare.hpp"
#include "granmovie/render/png_file.hpp"
#include "granmovie/render/renderer.hpp"
#include "granmovie/scene/scene_file.hpp"
#include "granmovie/sim/simulation.hpp"
#include "temp_dir.hpp"

using namespace granmovie;
using test::check_golden;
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

const render::DiskPass both_passes[] = {render::DiskPass::Sprites, render::DiskPass::Grid};

const char* name(render::DiskPass pass) { return pass == render::DiskPass::Grid ? "grid pass" : "sprites"; }

TEST(Renderer, DiskAreaAndCentroidMatchPositionAndRadius) {
  // A box of 1 m on 200 px: scale 200 px/m. Disks at sub-pixel positions.
  for (const auto pass : both_passes)
    for (double r_px : {3.3, 10.0, 27.6}) {
      Frame f = test::empty_frame(1.0, 1.0);
      f.species_radius = {r_px / 200.0, 0.1};
      const double x = 0.4123, z = 0.5871;
      test::add_disk(f, x, z, 0);
      auto s = style(200, 200);
      s.disk_pass = pass;
      const auto img = renderer().render(f, s);
      const Blob b = measure(img, 0, 0, 200, 200);
      EXPECT_NEAR(b.area, std::numbers::pi * r_px * r_px, 0.01 * std::numbers::pi * r_px * r_px + 1.0) << r_px << name(pass);
      EXPECT_NEAR(b.cx, x * 200, 0.02) << r_px << name(pass);
      EXPECT_NEAR(b.cy, z * 200, 0.02) << r_px << name(pass);
    }
}

TEST(Renderer, SubPixelDisksKeepTheirArea) {
  // 400 isolated disks of radius 0.15 to 0.45 px at random sub-pixel offsets
  // on a 20 px grid: over the offsets, the mean ink of a disk is its area
  // (the ramp alone would give pi (r + 1/2)^3 / 3: 2.9 times too much at 0.2 px).
  for (const auto pass : both_passes)
    for (double r_px : {0.15, 0.25, 0.45}) {
      Frame f = test::empty_frame(1.0, 1.0);
      f.species_radius = {r_px / 400.0, 0.1};
      std::uint64_t state = 12345;
      auto uniform = [&] {  // a small LCG: reproducible offsets
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(state >> 11) / 9007199254740992.0;
      };
      for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 20; ++j) test::add_disk(f, (20.0 * i + 5 + uniform()) / 400.0, (20.0 * j + 5 + uniform()) / 400.0, 0);
      auto s = style(400, 400);
      s.disk_pass = pass;
      s.reservoir_width = 0;
      const Blob b = measure(renderer().render(f, s), 0, 0, 400, 400);
      const double area = 400 * std::numbers::pi * r_px * r_px;
      EXPECT_NEAR(b.area / area, 1.0, 0.03) << r_px << ' ' << name(pass);
    }
}

TEST(Renderer, GridPassAgreesWithSpritesExceptWhereDisksShareAPixel) {
  // A frame of the paper's r = 0.9 run with 1,296 disks at 256 px (radii of
  // 1.6 and 3.2 px, touching pairs in its clusters): where one disk covers a
  // pixel the two passes compute the same coverage; where two do, sprites
  // composite them in drawing order and the grid pass adds their coverages.
  auto scene = scene::load_scene_file("assets/scenes/paper/r0.90_T1.toml", {"run.warmup=0", "run.duration=1.0"});
  sim::Simulation simulation(scene.physics);
  simulation.run();
  const Frame f = simulation.frame();
  auto s = style(256, 256);
  s.reservoir_width = 0;
  s.disk_pass = render::DiskPass::Sprites;
  const auto sprites = renderer().render(f, s);
  s.disk_pass = render::DiskPass::Grid;
  const auto grid = renderer().render(f, s);
  // Pixels within reach (radius + 1 px) of each disk, counting periodic copies.
  std::vector<int> reached(256 * 256, 0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double cx = f.position[i][0] / f.box[0] * 256, cy = 256 - f.position[i][1] / f.box[1] * 256;
    const double reach = f.radius(i) / f.box[0] * 256 + 1;
    for (int y = static_cast<int>(cy - reach) - 1; y <= static_cast<int>(cy + reach) + 1; ++y)
      for (int x = static_cast<int>(cx - reach) - 1; x <= static_cast<int>(cx + reach) + 1; ++x)
        if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) < reach) ++reached[static_cast<std::size_t>(((y + 256) % 256) * 256 + (x + 256) % 256)];
  }
  int shared = 0, differing = 0;
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int{sprites.pixel(x, y)[c]} - int{grid.pixel(x, y)[c]}));
      const int n = reached[static_cast<std::size_t>(y * 256 + x)];
      shared += n >= 2;
      if (n < 2) {
        EXPECT_LE(d, 1) << "pixel " << x << ", " << y;
      } else {
        differing += d > 1;
      }
    }
  EXPECT_GT(shared, 100);  // the test sees touching disks
  RecordProperty("pixels_shared_by_two_disks", shared);
  RecordProperty("of_which_differing", differing);
}

class PeriodicCopies : public ::testing::TestWithParam<render::DiskPass> {};

TEST_P(PeriodicCopies, AppearWhereTheyMust) {
  // A disk of 12 px radius centred 5 px from the left and 4 px from the
  // bottom edge: a quarter-ish in each corner, the whole area in all.
  Frame f = test::empty_frame(1.0, 1.0);
  f.species_radius = {12.0 / 200.0, 0.1};
  test::add_disk(f, 5.0 / 200.0, 4.0 / 200.0, 0);
  auto s = style(200, 200);
  s.disk_pass = GetParam();
  const auto img = renderer().render(f, s);
  const Blob all = measure(img, 0, 0, 200, 200);
  EXPECT_NEAR(all.area, std::numbers::pi * 144, 0.01 * std::numbers::pi * 144);
  // Each corner holds a piece; the middle is empty.
  EXPECT_GT(measure(img, 0, 180, 20, 200).area, 50);     // bottom-left
  EXPECT_GT(measure(img, 180, 180, 200, 200).area, 20);  // bottom-right
  EXPECT_GT(measure(img, 0, 0, 20, 20).area, 10);        // top-left
  EXPECT_GT(measure(img, 180, 0, 200, 20).area, 5);      // top-right
  EXPECT_EQ(measure(img, 40, 40, 160, 160).area, 0);
}
INSTANTIATE_TEST_SUITE_P(BothPasses, PeriodicCopies, ::testing::ValuesIn(both_passes),
                         [](const auto& test) { return std::string(test.param == render::DiskPass::Grid ? "Grid" : "Sprites"); });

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

// Golden images (golden.hpp: compared at granmovie compare's default tolerance).
TEST(Golden, HandBuiltFrameWithEdgesCornerLinesNonSquareBox) {
  auto s = style(400, 200);
  s.outline = render::Rgb{255, 0, 0};
  check_golden(renderer().render(test::edge_cases(), s), "edge_cases.png");
}

// Walls: a static bed (a wall_width line at each edge), a vibrating floor
// caught 0.08 m up (a band from the edge to its surface), and a thermal floor
// (its own colour) in a box closed on all four sides.
TEST(Golden, WallsStaticOffsetAndThermal) {
  auto s = style(400, 200);
  s.wall_width = 3;
  check_golden(renderer().render(test::walled_bed(0.0, false, false), s), "walls_static.png");
  check_golden(renderer().render(test::walled_bed(0.08, false, false), s), "walls_offset.png");
  check_golden(renderer().render(test::walled_bed(0.0, true, true), s), "walls_thermal.png");
}

TEST(Golden, FixedSeedPaperScene) {
  auto scene = scene::load_scene_file("assets/scenes/paper/r0.90_T1.toml", {"run.warmup=0", "run.duration=0.05"});
  sim::Simulation simulation(scene.physics);
  simulation.run();
  Frame f = simulation.frame();
  check_golden(renderer().render(f, style(512, 512)), "paper_r0.90_t0.05.png");
}

// Each thread that writes PNGs has a helper thread of its own, kept from
// image to image; a forked child (a run of a local sweep) makes its own
// rather than wait for its parent's, which it does not have.
TEST(Png, WritersOnSeveralThreadsAndInAForkedChild) {
  const test::TempDir dir("png-threads");
  render::Image image(301, 257, render::Rgb{10, 20, 30});
  for (int k = 0; k < 5000; ++k) image.pixel((k * 37) % 301, (k * 11) % 257)[k % 3] = static_cast<std::uint8_t>(k);
  auto round_trip = [&](const std::string& name) {
    const fs::path path = dir / name;
    render::write_png(path, image, {});
    return render::read_png(path) == image;
  };
  ASSERT_TRUE(round_trip("parent.png"));  // the parent's helper now exists
  std::vector<std::thread> writers;
  std::vector<int> good(3, 0);
  for (int t = 0; t < 3; ++t)
    writers.emplace_back([&, t] {
      for (int k = 0; k < 5; ++k) good[static_cast<std::size_t>(t)] += round_trip("thread" + std::to_string(t) + ".png");
    });
  for (auto& w : writers) w.join();
  EXPECT_EQ(good, std::vector<int>(3, 5));
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(round_trip("child.png") ? 0 : 1);
  int status = 0;
  ASSERT_TRUE(test::finished_within(child, 20, status)) << "the forked child did not finish writing its PNG";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the forked child's PNG did not read back";
}

TEST(Png, WrittenFilesReadBackExactlyWithEveryOption) {
  // Unfiltered images are deflated on two cores and joined into one stream;
  // filtered ones go through libpng's row writer. Either way libpng reads back
  // the same pixels (and checks the stream's Adler-32 and chunk CRCs), for odd
  // sizes, one-row images and a rendered frame.
  const test::TempDir dir("png");
  const fs::path path = dir / "round_trip.png";
  std::vector<render::Image> images{render::Image(1, 1, render::Rgb{1, 2, 3}),
                                    render::Image(7, 5, render::Rgb{9, 8, 7}),
                                    render::Image(3, 1, render::Rgb{0, 0, 0})};
  for (int k = 0; k < 35; ++k) images[1].pixel(k % 7, k / 7)[k % 3] = static_cast<std::uint8_t>(37 * k);
  images.push_back(renderer().render(test::edge_cases(), style(401, 203)));
  for (auto& img : images)
    for (std::uint8_t* p = img.rgba.data() + 3; p < img.rgba.data() + img.rgba.size(); p += 4) *p = 255;  // RGB8 files
  for (const auto& img : images)
    for (int level : {0, 1, 9})
      for (bool filters : {false, true})
        for (bool run_length : {false, true}) {
          render::PngOptions options;
          options.compression = level;
          options.filters = filters;
          options.run_length = run_length;
          options.text = {{"Title", "round trip"}};
          render::write_png(path, img, options);
          EXPECT_EQ(render::read_png(path), img) << img.width << "x" << img.height << " level " << level
                                                 << (filters ? " filters" : "") << (run_length ? " rle" : "");
          EXPECT_EQ(render::read_png_text(path).at(0).second, "round trip");
        }
}
