// The profiles panel's options (render.panel_temperature, panel_mean_from):
// its temperature axis in tau = T / T1, and a running mean that leaves out
// the frames before a time, checked through the panel's axes and sums
// (render/src/page.hpp) on frames whose profiles are known.
#include <gtest/gtest.h>

#include "granmovie/render/renderer.hpp"
#include "history_state.hpp"
#include "page.hpp"
#include "profiles.hpp"

using namespace granmovie;

namespace {

// Two disks of mass 1 in one bin, speed v each: T = m v^2 / 2 per disk.
Frame frame_at(double time, double v) {
  Frame f;
  f.time = time;
  f.box = {1, 1};
  f.species_radius = {0.01};
  f.species_mass = {1};
  f.position = {{0.25, 0.5}, {0.75, 0.5}};
  f.velocity = {{v, 0}, {0, v}};
  f.species = {0, 0};
  return f;
}

}  // namespace

TEST(PanelUnits, TauDividesTheTemperatureByTheColdestReservoir) {
  render::RenderStyle style;
  style.layout = render::Layout::FrameAndProfiles;
  style.panel = render::Panel::DensityAndTemperature;
  style.profile_bins = 1;
  render::detail::ProfileSums one, mean;
  const auto t = render::detail::take_in_profiles(frame_at(0, 2), style, nullptr, one, mean);  // T = 2
  style.panel_temperature_unit = 4.0;
  const auto tau = render::detail::take_in_profiles(frame_at(0, 2), style, nullptr, one, mean);  // tau = 0.5
  EXPECT_DOUBLE_EQ(mean.temperature(0, 0), 2.0);
  EXPECT_GE(t.temperature, 2.0 * 1.05);  // a nice ceiling above 1.05 of the largest
  EXPECT_GE(tau.temperature, 0.5 * 1.05);
  EXPECT_LT(tau.temperature, t.temperature / 2);
}

TEST(PanelUnits, TheRunningMeanStartsAtPanelMeanFrom) {
  render::RenderStyle style;
  style.layout = render::Layout::FrameAndProfiles;
  style.profile_bins = 1;
  style.panel_mean_from = 1.0;
  render::detail::HistoryState history;
  render::detail::ProfileSums one, mean;
  // Before 1 s each frame is its own mean; from 1 s on, only those frames are pooled.
  render::detail::take_in_profiles(frame_at(0.5, 10), style, &history, one, mean);
  history.done(frame_at(0.5, 10));
  EXPECT_EQ(mean.frames, 1);
  EXPECT_DOUBLE_EQ(mean.temperature(0, 0), 50.0);
  for (const double time : {1.0, 1.5}) {
    render::detail::take_in_profiles(frame_at(time, 2), style, &history, one, mean);
    history.done(frame_at(time, 2));
  }
  EXPECT_EQ(mean.frames, 2);
  EXPECT_DOUBLE_EQ(mean.temperature(0, 0), 2.0);  // the frame at 0.5 s (T = 50) left out
}
