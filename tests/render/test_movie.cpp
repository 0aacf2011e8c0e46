// The movie encoder, read back with libavformat: codec, pixel format, size,
// frame count, duration, and content against the rendered images (PSNR).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <tuple>

#include "frames.hpp"
#include "granmovie/render/movie_encoder.hpp"
#include "granmovie/render/renderer.hpp"
#include "granmovie/render/movie_reader.hpp"
#include "temp_dir.hpp"

using namespace granmovie;
namespace fs = std::filesystem;

namespace {


// Frame k: the edge-case frame with its disks moved k pixels to the right.
std::vector<render::Image> clip(int count, int width, int height) {
  render::Renderer renderer;
  render::RenderStyle style;
  style.width = width;
  style.height = height;
  std::vector<render::Image> images;
  for (int k = 0; k < count; ++k) {
    Frame f = test::edge_cases();
    for (auto& p : f.position) p[0] = std::fmod(p[0] + k * f.box[0] / width, f.box[0]);
    images.push_back(renderer.render(f, style));
  }
  return images;
}

}  // namespace

TEST(Movie, Mp4StreamIsWhatWasAskedFor) {
  const test::TempDir dir("movie");
  const auto path = dir / "clip.mp4";
  const auto images = clip(45, 320, 160);
  render::MovieEncoder movie(path, 320, 160, {.fps = 15, .crf = 18, .preset = "ultrafast"});  // the defaults
  for (const auto& img : images) movie.add(img);
  EXPECT_EQ(movie.finish(), path);
  EXPECT_FALSE(fs::exists(path.parent_path() / "clip.partial.mp4"));
  const auto facts = render::read_movie(path);
  EXPECT_EQ(facts.codec, "h264");
  EXPECT_EQ(facts.pixel_format, "yuv420p");
  EXPECT_EQ(facts.width, 320);
  EXPECT_EQ(facts.height, 160);
  EXPECT_DOUBLE_EQ(facts.fps, 15.0);
  ASSERT_EQ(facts.frames.size(), 45u);
  EXPECT_NEAR(facts.duration, 3.0, 1e-6);
  // Content: decoded frame k against the image that went in.
  double worst = 99;
  for (int k : {0, 10, 44}) worst = std::min(worst, render::psnr(images[static_cast<std::size_t>(k)], facts.frames[static_cast<std::size_t>(k)]));
  RecordProperty("psnr_db_default", std::to_string(worst));
  EXPECT_GE(worst, 35.0);
}

TEST(Movie, OddSizesArePaddedToEven) {
  const test::TempDir dir("movie");
  const auto path = dir / "odd.mp4";
  const auto images = clip(3, 201, 101);
  render::MovieEncoder movie(path, 201, 101);
  for (const auto& img : images) movie.add(img);
  EXPECT_TRUE(movie.padded());
  movie.finish();
  const auto facts = render::read_movie(path);
  EXPECT_EQ(facts.width, 202);
  EXPECT_EQ(facts.height, 102);
  EXPECT_EQ(facts.frames.size(), 3u);
}

TEST(Movie, AnimatedGif) {
  const test::TempDir dir("movie");
  const auto path = dir / "clip.gif";
  const auto images = clip(5, 120, 60);
  render::MovieEncoder movie(path, 120, 60, {.fps = 10, .crf = 23, .preset = "veryfast"});
  for (const auto& img : images) movie.add(img);
  movie.finish();
  const auto facts = render::read_movie(path);
  EXPECT_EQ(facts.codec, "gif");
  EXPECT_EQ(facts.width, 120);
  EXPECT_EQ(facts.frames.size(), 5u);
}

// A GIF's palette built from its own frames (palettegen, paletteuse) holds
// their colours: frames coloured by speed through viridis come back at 35 dB
// or more, where the fixed 3-3-2 palette (the --fixed comparison) cannot
// hold viridis' blues and greens.
TEST(Movie, GifPaletteFromTheMoviesOwnColours) {
  const test::TempDir dir("movie");
  render::Renderer renderer;
  render::RenderStyle style;
  style.width = 160;
  style.height = 80;
  style.color_by = render::ColorBy::Speed;
  style.range = std::array<double, 2>{0, 1};
  std::vector<render::Image> images;
  for (int k = 0; k < 4; ++k) {
    Frame f = test::edge_cases();
    for (std::size_t i = 0; i < f.size(); ++i) f.velocity.push_back({0.1 * static_cast<double>((i + k) % 10), 0});
    f.time = 0.1 * k;
    images.push_back(renderer.render(f, style));
  }
  double least[2] = {99, 99};
  for (const bool fixed : {false, true}) {
    const auto path = dir / (fixed ? "fixed.gif" : "palette.gif");
    render::MovieOptions options;
    options.fps = 10;
    options.gif_fixed_palette = fixed;
    render::MovieEncoder movie(path, images[0].width, images[0].height, options);
    for (const auto& img : images) movie.add(img);
    movie.finish();
    const auto facts = render::read_movie(path);
    EXPECT_EQ(facts.codec, "gif");
    ASSERT_EQ(facts.frames.size(), images.size());
    for (std::size_t k = 0; k < images.size(); ++k) least[fixed] = std::min(least[fixed], render::psnr(images[k], facts.frames[k]));
  }
  RecordProperty("psnr_db_palette", std::to_string(least[0]));
  RecordProperty("psnr_db_fixed", std::to_string(least[1]));
  EXPECT_GE(least[0], 35.0);
  EXPECT_LT(least[1], least[0] - 5) << "the fixed palette did as well: the palette test shows nothing";
}

TEST(Movie, UnfinishedEncoderLeavesAPlayablePartialFileNeverTheFinalName) {
  // As when a run fails: the encoder is destroyed without finish(), here
  // while an exception unwinds.
  const test::TempDir dir("movie");
  const auto path = dir / "stopped.mp4";
  try {
    render::MovieEncoder movie(path, 160, 80);
    for (const auto& img : clip(7, 160, 80)) movie.add(img);
    throw std::runtime_error("a failure while the movie is open");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(render::read_movie(dir / "stopped.partial.mp4", false).frame_count, 7);
  // A stop: finish_partial() says where the playable movie is.
  render::MovieEncoder movie(dir / "b.mp4", 160, 80);
  for (const auto& img : clip(3, 160, 80)) movie.add(img);
  EXPECT_EQ(movie.finish_partial(), dir / "b.partial.mp4");
  EXPECT_FALSE(fs::exists(dir / "b.mp4"));
  EXPECT_EQ(render::read_movie(dir / "b.partial.mp4", false).frame_count, 3);
}

TEST(Movie, BadOptionsAreClearErrors) {
  auto message = [](const fs::path& p, render::MovieOptions o) {
    try {
      render::check_movie_options(p, o);
    } catch (const render::RenderError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("a.mp4", {.fps = -1, .crf = 23, .preset = "veryfast"}).find("fps must be in (0, 240] for MP4, got -1"), std::string::npos);
  // Every container's limit, at it and just beyond: a GIF's delays are whole
  // hundredths of a second (100 fps at most); the others hold max_fps.
  for (const auto& [name, container, most] : {std::tuple{"a.gif", "GIF", 100.0}, std::tuple{"a.mp4", "MP4", 240.0},
                                              std::tuple{"a.mkv", "Matroska (.mkv)", 240.0},
                                              std::tuple{"a.mov", "QuickTime (.mov)", 240.0}}) {
    EXPECT_EQ(message(name, {.fps = most}), "") << name;
    const std::string beyond = message(name, {.fps = most + 0.5});
    EXPECT_NE(beyond.find(std::string("for ") + container + ", got "), std::string::npos) << beyond;
    EXPECT_EQ(render::movie_container_of(name).max_fps, most) << name;
  }
  EXPECT_NE(message("a.GIF", {.fps = 120}).find("whole hundredths of a second"), std::string::npos);
  EXPECT_NE(message("a.mp4", {.fps = 30, .crf = 60, .preset = "veryfast"}).find("crf must be in [0, 51], got 60"), std::string::npos);
  EXPECT_NE(message("a.mp4", {.fps = 30, .crf = 23, .preset = "warp"}).find("unknown preset \"warp\""), std::string::npos);
  EXPECT_NE(message("a.avi", {}).find("unknown movie container \".avi\""), std::string::npos);
  try {
    render::MovieEncoder movie("/no/such/folder/a.mp4", 64, 64);
    FAIL();
  } catch (const render::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create"), std::string::npos) << e.what();
  }
}
