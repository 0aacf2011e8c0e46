// granmovie run and granmovie movie write what the scene asks for: read back
// with libavformat, compared with the PNG of the same frame, interrupted runs
// still playable, bad options refused with exit 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "granmovie/render/movie_reader.hpp"
#include "granmovie/render/png_file.hpp"
#include "shell.hpp"
#include "temp_dir.hpp"

using namespace granmovie;
namespace fs = std::filesystem;

namespace {

const std::string bin = GRANMOVIE_BIN;
const std::string scene = "assets/scenes/tests/small_mixture.toml";

using test::shell;

}  // namespace

TEST(MovieCli, RunWritesTheMovieTheSceneAsksFor) {
  const test::TempDir tmp("movie-cli-run");
  const fs::path& dir = tmp.path();
  // 0.2 s at frames every 0.02 s from the warm-up on: 11 frames at 10 fps.
  ASSERT_EQ(shell(bin + " run " + scene + " -o " + dir.string() +
                  " --quiet --set output.movie=clip.mp4 --set output.fps=10 --set output.overlay=none"),
            0);
  const auto facts = render::read_movie((dir / "clip.mp4").string());
  EXPECT_EQ(facts.codec, "h264");
  EXPECT_EQ(facts.pixel_format, "yuv420p");
  EXPECT_EQ(facts.width, 1024);
  EXPECT_EQ(facts.height, 1024);
  ASSERT_EQ(facts.frames.size(), 11u);
  EXPECT_NEAR(facts.duration, 1.1, 1e-6);
  // Frame 7 of the movie against the PNG of stored frame 7.
  ASSERT_EQ(shell(bin + " render " + (dir / "run.h5").string() + " --frame 7 -o " + (dir / "f7.png").string()), 0);
  const double psnr = render::psnr(render::read_png(dir / "f7.png"), facts.frames[7]);
  RecordProperty("psnr_db", std::to_string(psnr));
  EXPECT_GE(psnr, 35.0);
}

// PSNR of the luma (Rec. 601 weights) of b against a, dB.
static double luma_psnr(const render::Image& a, const render::Image& b) {
  double sum = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const auto* p = a.pixel(x, y);
      const auto* q = b.pixel(x, y);
      const double d = 0.299 * (p[0] - q[0]) + 0.587 * (p[1] - q[1]) + 0.114 * (p[2] - q[2]);
      sum += d * d;
    }
  const double mse = sum / (static_cast<double>(a.width) * a.height);
  return mse == 0 ? 99 : 10 * std::log10(255.0 * 255.0 / mse);
}

// A look that carries from frame to frame (the colour range of the first
// frame, the panel's running mean) is the same in the movie `run` makes, the
// PNG `render --frame K` makes and the movie `movie` makes again. Compared in
// luma: viridis' lightness rises with the value, so a colour range other than
// the PNG's shows there, while yuv420p's halved chroma, which small coloured
// disks at 256 px suffer (30 dB in RGB), does not.
TEST(MovieCli, LooksAreTheSameInRunRenderAndMovie) {
  const test::TempDir tmp("movie-cli-looks");
  const fs::path& dir = tmp.path();
  const std::string look = " --set render.width=256 --set render.height=256 --set render.color_by=\"speed\""
                           " --set output.layout=\"frame+profiles\"";
  ASSERT_EQ(shell(bin + " run " + scene + " -o " + dir.string() + " --quiet --set output.movie=clip.mp4 --set output.overlay=none" + look), 0);
  ASSERT_EQ(shell(bin + " render " + (dir / "run.h5").string() + " --frame 7 -o " + (dir / "f7.png").string() +
                  " --set render.color_by=\"speed\" --set output.layout=\"frame+profiles\" --set render.width=256 --set render.height=256"), 0);
  ASSERT_EQ(shell(bin + " movie " + (dir / "run.h5").string() + " -o " + (dir / "again.mp4").string() + " --overlay none" + look), 0);
  const auto png = render::read_png(dir / "f7.png");
  EXPECT_GT(png.width, 256 + 256 / 2);  // the colour bar and the panel beside the box
  EXPECT_GT(png.height, 256);           // the panel's labels below
  for (const char* name : {"clip.mp4", "again.mp4"}) {
    const auto facts = render::read_movie((dir / name).string());
    ASSERT_EQ(facts.frames.size(), 11u) << name;
    // yuv420p pads odd sizes by one: compare the PNG's own pixels.
    EXPECT_EQ(facts.width, png.width + (png.width & 1)) << name;
    EXPECT_EQ(facts.height, png.height + (png.height & 1)) << name;
    render::Image frame(png.width, png.height);
    for (int y = 0; y < png.height; ++y)
      for (int x = 0; x < png.width; ++x)
        for (int c = 0; c < 4; ++c) frame.pixel(x, y)[c] = facts.frames[7].pixel(x, y)[c];
    EXPECT_GE(luma_psnr(png, frame), 35.0) << name;
    EXPECT_GE(render::psnr(png, frame), 25.0) << name;
  }
}

TEST(MovieCli, MovieFromAStoredRun) {
  const test::TempDir tmp("movie-cli-stored");
  const fs::path& dir = tmp.path();
  ASSERT_EQ(shell(bin + " run " + scene + " -o " + dir.string() + " --quiet"), 0);
  ASSERT_EQ(shell(bin + " movie " + (dir / "run.h5").string() + " -o " + (dir / "m.mp4").string() +
                  " --fps 5 --crf 30 --preset ultrafast --set render.width=301 --set render.height=301"),
            0);
  const auto facts = render::read_movie((dir / "m.mp4").string(), false);
  EXPECT_EQ(facts.width, 302);  // padded to even
  EXPECT_EQ(facts.frame_count, 11);
  EXPECT_NEAR(facts.duration, 11 / 5.0, 1e-6);
  ASSERT_EQ(shell(bin + " movie " + (dir / "run.h5").string() + " -o " + (dir / "m.gif").string()), 0);
  EXPECT_EQ(render::read_movie((dir / "m.gif").string(), false).codec, "gif");
}

TEST(MovieCli, InterruptedRunLeavesAPlayableMovie) {
  const test::TempDir tmp("movie-cli-interrupted");
  const fs::path& dir = tmp.path();
  const std::string run = bin + " run " + scene + " -o " + dir.string() +
                          " --quiet --set run.duration=1000 --set frames.interval=0.01 --set output.movie=clip.mp4"
                          " --set limits.frames=1e6";
  std::string out;
  const int code = shell("( " + run + " & pid=$!; tests/support/signal_when_ready.sh $pid INT 2 || kill -KILL $pid; wait $pid )", &out);
  EXPECT_EQ(code, 130) << out;
  EXPECT_FALSE(fs::exists(dir / "run.h5"));
  EXPECT_TRUE(fs::exists(dir / "run.h5.partial"));
  // The movie plays up to the stop, under its .partial name: never the final one.
  EXPECT_FALSE(fs::exists(dir / "clip.mp4"));
  const auto facts = render::read_movie((dir / "clip.partial.mp4").string(), false);
  EXPECT_GT(facts.frame_count, 3) << out;
  EXPECT_NE(out.find("holds the " + std::to_string(facts.frame_count) + " frames made"), std::string::npos) << out;
}

TEST(MovieCli, BadOptionsExitTwoWithAMessage) {
  const test::TempDir tmp("movie-cli-bad");
  const fs::path& dir = tmp.path();
  ASSERT_EQ(shell(bin + " run " + scene + " -o " + dir.string() + " --quiet"), 0);
  const std::string movie = bin + " movie " + (dir / "run.h5").string();
  std::string out;
  EXPECT_EQ(shell(movie + " -o " + (dir / "a.mp4").string() + " --fps -3", &out), 2);
  EXPECT_NE(out.find("fps must be in (0, 240] for MP4, got -3"), std::string::npos) << out;
  EXPECT_EQ(shell(movie + " -o " + (dir / "a.mp4").string() + " --preset warp", &out), 2);
  EXPECT_NE(out.find("unknown preset \"warp\""), std::string::npos) << out;
  EXPECT_EQ(shell(movie + " -o /no/such/folder/a.mp4", &out), 2);
  EXPECT_NE(out.find("cannot create"), std::string::npos) << out;
  EXPECT_EQ(shell(bin + " run " + scene + " -o " + dir.string() + " --set output.preset=warp", &out), 2);
  EXPECT_NE(out.find("output.preset: expected a libx264 preset"), std::string::npos) << out;
}
