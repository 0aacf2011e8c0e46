// granmovie run and granmovie movie write what the scene asks for: read back
// with libavformat, compared with the PNG of the same frame, interrupted runs
// still playable, bad options refused with exit 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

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
  EXPECT_NE(out.find("fps must be in (0, 240], got -3"), std::string::npos) << out;
  EXPECT_EQ(shell(movie + " -o " + (dir / "a.mp4").string() + " --preset warp", &out), 2);
  EXPECT_NE(out.find("unknown preset \"warp\""), std::string::npos) << out;
  EXPECT_EQ(shell(movie + " -o /no/such/folder/a.mp4", &out), 2);
  EXPECT_NE(out.find("cannot create"), std::string::npos) << out;
  EXPECT_EQ(shell(bin + " run " + scene + " -o " + dir.string() + " --set output.preset=warp", &out), 2);
  EXPECT_NE(out.find("output.preset: expected a libx264 preset"), std::string::npos) << out;
}
