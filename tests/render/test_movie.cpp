// The movie encoder, read back with libavformat: codec, pixel format, size,
// frame count, duration, and content against the rendered images (PSNR).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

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
  EXPECT_NE(message("a.mp4", {.fps = -1, .crf = 23, .preset = "veryfast"}).find("fps must be in (0, 240], got -1"), std::string::npos);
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
