// granmovie compare's verdicts: identical images pass; a disk moved by one
// pixel, resized by one pixel, or recoloured fails at the default tolerance.
#include <gtest/gtest.h>

#include "frames.hpp"
#include "granmovie/render/antialiased_pixel.hpp"
#include "granmovie/render/error.hpp"
#include "granmovie/render/image_compare.hpp"
#include "granmovie/render/structural_similarity.hpp"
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

// The tolerances beyond the threshold (docs/image-regression.md).
namespace {
render::Tolerance at(int levels) {
  render::Tolerance t;
  t.threshold = levels;
  return t;
}
}  // namespace

TEST(Compare, PixelBudget) {
  const auto e = draw(30.3, 8), a = draw(31.3, 8);
  const long long bad = render::compare_images(e, a, threshold).bad_pixels;
  ASSERT_GT(bad, 0);
  auto t = at(threshold);
  t.max_bad_pixels = bad;
  EXPECT_TRUE(render::compare_images(e, a, t).match);
  t.max_bad_pixels = bad - 1;
  EXPECT_FALSE(render::compare_images(e, a, t).match);
}

TEST(Compare, ThresholdIsTheLargestAllowedDifference) {
  render::Image e(4, 4), a(4, 4);
  a.pixel(1, 2)[1] = static_cast<std::uint8_t>(255 - 20);
  EXPECT_EQ(render::compare_images(e, a, 20).bad_pixels, 0);
  EXPECT_EQ(render::compare_images(e, a, 19).bad_pixels, 1);
  EXPECT_EQ(render::compare_images(e, a, 19).max_difference, 20);
}

// An edge moved by a fraction of a pixel changes only its blended pixels:
// forgiven as anti-aliasing, counted without it.
TEST(Compare, AntialiasForgivesASubPixelShift) {
  const auto e = draw(30.3, 8), a = draw(30.7, 8);
  const auto plain = render::compare_images(e, a, at(8));
  ASSERT_GT(plain.bad_pixels, 10);
  auto t = at(8);
  t.antialias = true;
  const auto forgiving = render::compare_images(e, a, t);
  EXPECT_EQ(forgiving.bad_pixels, 0);
  EXPECT_EQ(forgiving.antialiased_pixels, plain.bad_pixels);
  EXPECT_TRUE(forgiving.match);
}

// Pixels uncovered by a disk moved by 3 px are flat background in one image
// and flat disk in the other: no edge, so antialias does not forgive them.
TEST(Compare, AntialiasDoesNotForgiveAMovedDisk) {
  auto t = at(threshold);
  t.antialias = true;
  const auto c = render::compare_images(draw(30.3, 8), draw(33.3, 8), t);
  EXPECT_GT(c.bad_pixels, 5 * 20);  // 5 disks, each about 2 x 3 px x 2 r
  EXPECT_FALSE(c.match);
}

// The rule itself on a hand-made picture: a grey pixel between a black and
// a white flat region is anti-aliased; one inside a flat region, or one with
// no darker neighbour, is not.
TEST(Compare, AntialiasedPixelRule) {
  render::Image img(7, 7, {255, 255, 255});
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 3; ++x) img.pixel(x, y)[0] = img.pixel(x, y)[1] = img.pixel(x, y)[2] = 0;
  for (int y = 0; y < 7; ++y) img.pixel(3, y)[0] = img.pixel(3, y)[1] = img.pixel(3, y)[2] = 128;  // the edge
  EXPECT_TRUE(render::antialiased_pixel(img, img, 3, 3));
  EXPECT_FALSE(render::antialiased_pixel(img, img, 1, 3));  // inside the black
  EXPECT_FALSE(render::antialiased_pixel(img, img, 5, 3));  // inside the white
  // A lone grey dot on white: brighter neighbours only.
  render::Image dot(5, 5, {255, 255, 255});
  dot.pixel(2, 2)[0] = dot.pixel(2, 2)[1] = dot.pixel(2, 2)[2] = 100;
  EXPECT_FALSE(render::antialiased_pixel(dot, dot, 2, 2));
  // The black region not flat in the other image: its darkest neighbour's
  // area must be flat in both.
  render::Image noisy = img;
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 3; ++x) noisy.pixel(x, y)[0] = static_cast<std::uint8_t>((x + 2 * y) % 7);
  for (int y = 0; y < 7; ++y)
    for (int x = 4; x < 7; ++x) noisy.pixel(x, y)[1] = static_cast<std::uint8_t>(250 - (x + 2 * y) % 5);
  EXPECT_FALSE(render::antialiased_pixel(img, noisy, 3, 3));
}

// SSIM of flat images has a closed form: no variance, so only the luminance
// term (2 mu_x mu_y + C1) / (mu_x^2 + mu_y^2 + C1) is left, on each channel.
TEST(Compare, SsimOfFlatImages) {
  const render::Image a(32, 20, {100, 100, 100}), b(32, 20, {120, 100, 100});
  const double C1 = (0.01 * 255) * (0.01 * 255);
  const double red = (2.0 * 100 * 120 + C1) / (100.0 * 100 + 120.0 * 120 + C1);
  EXPECT_NEAR(render::structural_similarity(a, b), (red + 1 + 1) / 3, 1e-12);
  EXPECT_EQ(render::structural_similarity(a, a), 1.0);
}

TEST(Compare, SsimFallsWithStructure) {
  const auto e = draw(30.3, 8);
  const double near = render::structural_similarity(e, draw(30.35, 8));
  const double far = render::structural_similarity(e, draw(33.3, 8));
  EXPECT_GT(near, 0.99);
  EXPECT_LT(far, near);
  // The disks and their rims cover about 4 % of the picture; where a disk
  // moved by 3 px the local SSIM is near 0, elsewhere (flat white) it is 1.
  EXPECT_LT(far, 0.975);
  auto t = at(255);
  t.min_ssim = (near + far) / 2;
  EXPECT_TRUE(render::compare_images(e, draw(30.35, 8), t).match);
  const auto c = render::compare_images(e, draw(33.3, 8), t);
  EXPECT_EQ(c.bad_pixels, 0);  // the threshold of 255 lets every pixel through: SSIM alone fails it
  EXPECT_FALSE(c.match);
  ASSERT_TRUE(c.ssim);
  EXPECT_DOUBLE_EQ(*c.ssim, far);
}

TEST(Compare, SsimNeedsAWindowsWorth) {
  const render::Image a(10, 40);
  EXPECT_THROW(render::structural_similarity(a, a), render::RenderError);
}

TEST(Compare, AnyOfSeveralGoldens) {
  const auto a = draw(30.3, 8);
  const std::vector<render::Image> goldens = {draw(33.3, 8), render::Image(10, 10), a, draw(31.3, 8)};
  const auto v = render::compare_with_goldens(goldens, a, at(threshold));
  ASSERT_EQ(v.comparisons.size(), 4u);
  ASSERT_TRUE(v.match());
  EXPECT_EQ(*v.matched, 2u);
  EXPECT_EQ(v.closest, 2u);
  EXPECT_FALSE(v.comparisons[1].same_size);
  const std::vector<render::Image> wrong = {render::Image(10, 10), draw(33.3, 8), draw(31.3, 8)};
  const auto w = render::compare_with_goldens(wrong, a, at(threshold));
  EXPECT_FALSE(w.match());
  EXPECT_EQ(w.closest, 2u);  // the fewest bad pixels among those of its size
}

// compare_images asks AntialiasedPixels (luma and flatness computed once per
// pixel); it answers as the rule written pixel by pixel, everywhere.
TEST(Compare, AntialiasedPixelsAgreesWithTheRule) {
  const auto e = draw(30.3, 8), a = draw(30.7, 8), far = draw(33.3, 8, {90, 20, 200});
  for (const auto* other : {&a, &far}) {
    render::AntialiasedPixels planes(e, *other);
    long long yes = 0;
    for (int y = 0; y < e.height; ++y)
      for (int x = 0; x < e.width; ++x) {
        const bool rule = render::antialiased_pixel(e, *other, x, y) || render::antialiased_pixel(*other, e, x, y);
        ASSERT_EQ(planes.in_either(x, y), rule) << x << ", " << y;
        yes += rule;
      }
    EXPECT_GT(yes, 100);  // the disks' rims
  }
}
