// granmovie compare's verdicts: identical images pass; a disk moved by one
// pixel, resized by one pixel, or recoloured fails at the default tolerance.
#include <gtest/gtest.h>

#include "frames.hpp"
#include "granmovie/render/image_compare.hpp"
#include "granmovie/render/renderer.hpp"

using namespace granmovie;

namespace {
constexpr int threshold = 32;  // the default of granmovie compare

render::Image draw(double x_px, double r_px, render::Rgb color = {0, 0, 0}) {
  static render::Renderer renderer;
  Frame f = test::empty_frame(1.0, 1.0);
  f.species_radius = {r_px / 256.0, 0.1};
  for (int k = 0; k < 5; ++k) test::add_disk(f, (x_px + 40 * k) / 256.0, 0.5, 0);
  render::RenderStyle s;
  s.width = s.height = 256;
  s.species_color = {color};
  return renderer.render(f, s);
}
}  // namespace

TEST(Compare, IdenticalPasses) {
  const auto a = draw(30.3, 8), b = draw(30.3, 8);
  const auto c = render::compare_images(a, b, threshold);
  EXPECT_EQ(c.bad_pixels, 0);
  EXPECT_EQ(c.max_difference, 0);
  EXPECT_EQ(c.rms, 0);
}

TEST(Compare, MovedByOnePixelFails) {
  const auto c = render::compare_images(draw(30.3, 8), draw(31.3, 8), threshold);
  EXPECT_GT(c.bad_pixels, 20);
  EXPECT_LT(c.rms, 20);  // the RMS alone would hardly notice
}

TEST(Compare, ResizedByOnePixelFails) {
  EXPECT_GT(render::compare_images(draw(30.3, 8), draw(30.3, 9), threshold).bad_pixels, 20);
}

TEST(Compare, ColourChangeFails) {
  EXPECT_GT(render::compare_images(draw(30.3, 8), draw(30.3, 8, {60, 0, 0}), threshold).bad_pixels, 100);
}

TEST(Compare, SubPixelShiftPasses) {
  // Anti-aliasing: a shift of 0.05 px moves edge pixels by about 13 levels.
  EXPECT_EQ(render::compare_images(draw(30.3, 8), draw(30.35, 8), threshold).bad_pixels, 0);
}

TEST(Compare, DifferentSizesAreReported) {
  render::Image a(10, 10), b(10, 11);
  EXPECT_FALSE(render::compare_images(a, b, threshold).same_size);
}
