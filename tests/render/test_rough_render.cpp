// Rough disks in pictures: each disk's orientation mark points where its
// orientation says (read back from the pixels), the marks' colour contrasts
// with the disk's, colour by angular velocity uses matplotlib's RdBu with a
// symmetric range, rotational energy is I w^2 / 2, smooth frames and
// orientation_marks = false draw no marks; and a golden image of a small
// rough scene run by the engine.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "disk_instances.hpp"
#include "disk_values.hpp"
#include "frames.hpp"
#include "golden.hpp"
#include "granmovie/render/error.hpp"
#include "granmovie/render/renderer.hpp"
#include "granmovie/sim/simulation.hpp"

using namespace granmovie;

namespace {

render::Renderer& renderer() {
  static render::Renderer r;
  return r;
}

// One large grey disk in the middle of a 1 x 1 m box, drawn at 200 px
// (radius 40 px), oriented at phi.
Frame one_disk(double phi) {
  Frame f;
  f.box = {1.0, 1.0};
  f.species_radius = {0.2};
  f.species_mass = {1.0};
  f.species_inertia = {0.5};
  test::add_disk(f, 0.5, 0.5, 0);
  f.velocity = {{0.0, 0.0}};
  f.angular_velocity = {3.0};
  f.orientation = {phi};
  return f;
}

render::RenderStyle plain() {
  render::RenderStyle s;
  s.width = s.height = 200;
  s.species_color = {render::Rgb{255, 255, 255}};  // white disk on white: only the mark shows
  s.outline.reset();
  return s;
}

// The mean direction of the dark pixels, as an angle counter-clockwise from +x.
double dark_direction(const render::Image& img) {
  double sx = 0, sy = 0;
  int count = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto* p = &img.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) * 4];
      if (p[0] < 128) {
        sx += x + 0.5 - 100;
        sy += 100 - (y + 0.5);  // image rows run down
        ++count;
      }
    }
  EXPECT_GT(count, 40) << "no mark drawn";
  return std::atan2(sy, sx);
}

}  // namespace

TEST(RoughRender, MarksPointAlongTheOrientation) {
  for (const double phi : {0.0, 1.0, 2.5, 4.0, 5.5}) {
    const double got = dark_direction(renderer().render(one_disk(phi), plain()));
    EXPECT_NEAR(std::remainder(got - phi, 2 * std::numbers::pi), 0.0, 0.02) << "phi = " << phi;
  }
}

TEST(RoughRender, NoMarksWhenOffOrSmooth) {
  auto s = plain();
  s.orientation_marks = false;
  const auto off = renderer().render(one_disk(1.0), s);
  Frame smooth = one_disk(1.0);
  smooth.orientation.clear();
  smooth.angular_velocity.clear();
  const auto none = renderer().render(smooth, plain());
  for (const auto* img : {&off, &none})
    for (std::size_t i = 0; i < img->rgba.size(); i += 4) ASSERT_GT(img->rgba[i], 200) << "a dark pixel at " << i / 4;
}

TEST(RoughRender, MarkColourContrastsWithTheDisk) {
  render::detail::DiskInstances dark, light;
  auto s = plain();
  s.species_color = {render::Rgb{20, 20, 20}};
  dark.build(one_disk(0.0), s, 64.0f);
  s.species_color = {render::Rgb{230, 230, 230}};
  light.build(one_disk(0.0), s, 64.0f);
  const auto mark = [](const render::detail::DiskInstances& d) {
    for (const auto& i : d.instances)
      if (i.kind >= 1.5f) return i;
    ADD_FAILURE() << "no mark";
    return render::detail::Instance{};
  };
  EXPECT_EQ(mark(dark).rgba[0], 255);
  EXPECT_EQ(mark(light).rgba[0], 0);
  // The mark reaches from the centre (100, 100) px toward the rim along +x.
  EXPECT_FLOAT_EQ(mark(light).a, 100.0f);
  EXPECT_GT(mark(light).c, 130.0f);
  EXPECT_LE(mark(light).c, 140.0f);
}

TEST(RoughRender, AngularVelocityOnRdBuWithASymmetricRange) {
  Frame f = one_disk(0.0);
  test::add_disk(f, 0.1, 0.1, 0);
  test::add_disk(f, 0.9, 0.9, 0);
  f.velocity.resize(3, {0.0, 0.0});
  f.angular_velocity = {0.0, -4.0, 2.0};
  f.orientation = {0.0, 0.0, 0.0};
  render::RenderStyle s = plain();
  s.color_by = render::ColorBy::AngularVelocity;
  s.colormap = render::Colormap::RdBu;
  render::detail::DiskInstances d;
  d.build(f, s, 64.0f);
  EXPECT_EQ(d.range[0], -d.range[1]);  // symmetric: 0 in the middle (white)
  EXPECT_GT(d.range[1], 2.0);
  // matplotlib's RdBu: dark red at the low end, near white in the middle, dark blue at the top.
  const render::Rgb low = render::colormap_color(render::Colormap::RdBu, 0.0),
                    mid = render::colormap_color(render::Colormap::RdBu, 0.5),
                    high = render::colormap_color(render::Colormap::RdBu, 1.0);
  EXPECT_EQ(low, (render::Rgb{103, 0, 31}));
  EXPECT_EQ(high, (render::Rgb{5, 48, 97}));
  EXPECT_GT(mid.r, 240);
  EXPECT_GT(mid.b, 240);
}

TEST(RoughRender, RotationalEnergyIsHalfIOmegaSquared) {
  Frame f = one_disk(0.0);
  f.species_mass = {2.0};
  f.species_inertia = {0.4};
  std::vector<double> e;
  render::detail::rotational_energies(f, e);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_DOUBLE_EQ(e[0], 0.5 * 0.4 * 2.0 * 0.2 * 0.2 * 9.0);
  Frame smooth = f;
  smooth.angular_velocity.clear();
  EXPECT_THROW(render::detail::rotational_energies(smooth, e), render::RenderError);
}

TEST(Golden, RoughDisksCoolingWithMarks) {
  // A small rough gas run by the engine (its first frame and one after some
  // cooling), coloured by angular velocity with marks.
  sim::Scene scene;
  scene.width = scene.height = 0.01;
  scene.species.push_back({"disk", 4e-4, 60, {}, {}});
  scene.restitution = 0.9;
  scene.tangential_restitution = 0.4;
  scene.seed = 7;
  scene.duration = 1.0;
  sim::Simulation simulation(scene);
  simulation.run_until(0.002);
  const Frame f = simulation.frame();
  ASSERT_EQ(f.orientation.size(), 60u);
  render::RenderStyle s;
  s.width = s.height = 240;
  s.color_by = render::ColorBy::AngularVelocity;
  s.colormap = render::Colormap::RdBu;
  test::check_golden(renderer().render(f, s), "rough_marks_angular_velocity.png");
}
