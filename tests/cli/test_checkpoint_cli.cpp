// granmovie run --resume: a run stopped by SIGTERM or SIGINT, or killed by
// SIGKILL between checkpoints or while writing one, and resumed (any number
// of times) ends with a run.h5 whose every dataset and counter is the one of
// the run never stopped, and a movie with every frame; checkpoints that do not
// belong to the run are refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "granmovie/io/run_reader.hpp"
#include "granmovie/render/movie_reader.hpp"
#include "shell.hpp"
#include "temp_dir.hpp"

using namespace granmovie;
namespace fs = std::filesystem;
using test::shell;

namespace {

const std::string bin = GRANMOVIE_BIN;
const std::string scene = "assets/scenes/tests/small_mixture.toml";
// 3 s of wall time or more on this machine, frames, profiles, series and a
// movie; a checkpoint every 0.2 s of wall time. The signals below stop it in
// its first 2 s, also on a day the machine runs fast (2 s of simulated time,
// which this was, took 1.2 s on one: it ended before a signal came).
const std::string sets = " --set run.duration=6 --set output.movie=m.mp4 --set output.checkpoint_interval=0.2 ";
constexpr int frames = 301;  // every 0.02 s of the 6 s

std::string run(const fs::path& dir, const std::string& more = "") {
  return bin + " run " + scene + " -o " + dir.string() + " --quiet" + sets + more;
}

// Starts `command` in the background, sends `signal` `seconds` after the program
// has installed its stop handlers (tests/support/signal_when_ready.sh: a fixed
// sleep alone can signal it before, on a busy machine), waits; returns the exit code.
int interrupt(const std::string& command, const std::string& signal, double seconds) {
  return shell("( " + command + " & pid=$!; tests/support/signal_when_ready.sh $pid " + signal + " " +
               std::to_string(seconds) + " || kill -KILL $pid; wait $pid )");
}

// Starts `command` in the background, kills it (SIGKILL) once `file` exists
// (at most 120 s), waits; returns the exit code.
int kill_when_exists(const std::string& command, const fs::path& file) {
  return shell("( " + command + " & pid=$!; i=0; while [ ! -e '" + file.string() +
               "' ] && [ $i -lt 2400 ]; do sleep 0.05; i=$((i + 1)); done; kill -KILL $pid; wait $pid )");
}

void expect_same_run(const fs::path& a, const fs::path& b) {
  const io::RunReader x(a), y(b);
  ASSERT_TRUE(x.complete());
  ASSERT_TRUE(y.complete());
  ASSERT_EQ(x.frame_times(), y.frame_times());
  for (std::size_t k = 0; k < x.frame_times().size(); ++k) {
    const Frame f = x.frame(k), g = y.frame(k);
    ASSERT_EQ(f.position, g.position) << "frame " << k;
    ASSERT_EQ(f.velocity, g.velocity) << "frame " << k;
  }
  const auto p = x.profiles(), q = y.profiles();
  EXPECT_EQ(p.density, q.density);
  EXPECT_EQ(p.density_error, q.density_error);
  EXPECT_EQ(p.temperature, q.temperature);
  EXPECT_EQ(p.temperature_error, q.temperature_error);
  EXPECT_EQ(p.density_blocks, q.density_blocks);
  EXPECT_EQ(p.samples, q.samples);
  const auto s = x.series(), t = y.series();
  EXPECT_EQ(s.time, t.time);
  EXPECT_EQ(s.temperature, t.temperature);
  EXPECT_EQ(s.collisions, t.collisions);
  EXPECT_EQ(s.pressure, t.pressure);
  const auto u = x.stats(), v = y.stats();
  EXPECT_EQ(u.collisions, v.collisions);
  EXPECT_EQ(u.events, v.events);
  EXPECT_EQ(u.cell_crossings, v.cell_crossings);
  EXPECT_EQ(u.reservoir_crossings, v.reservoir_crossings);
  EXPECT_EQ(u.band_kicks, v.band_kicks);
  EXPECT_EQ(u.stale_events, v.stale_events);
  EXPECT_EQ(u.overlaps, v.overlaps);
  EXPECT_EQ(u.tc_elastic, v.tc_elastic);
}

class CheckpointCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_ = new test::TempDir("checkpoint-reference");
    ASSERT_EQ(shell(run(reference_->path())), 0);
  }
  static void TearDownTestSuite() { delete reference_; }
  static fs::path reference() { return reference_->path(); }
  static test::TempDir* reference_;
};
test::TempDir* CheckpointCli::reference_ = nullptr;

}  // namespace

TEST_F(CheckpointCli, StoppedBySignalsAndResumedIsBitIdentical) {
  const test::TempDir tmp("checkpoint-signals");
  const fs::path dir = tmp.path();
  std::string out;
  ASSERT_EQ(interrupt(run(dir), "TERM", 0.6), 143);
  ASSERT_TRUE(fs::exists(dir / "run.h5.checkpoint"));
  EXPECT_FALSE(fs::exists(dir / "run.h5"));
  ASSERT_EQ(interrupt(run(dir, "--resume"), "INT", 0.6), 130);
  ASSERT_EQ(interrupt(run(dir, "--resume"), "TERM", 0.4), 143);
  ASSERT_EQ(shell(run(dir, "--resume"), &out), 0) << out;
  EXPECT_FALSE(fs::exists(dir / "run.h5.checkpoint"));  // a complete run needs none
  expect_same_run(reference() / "run.h5", dir / "run.h5");
  const auto movie = render::read_movie(dir / "m.mp4", false);
  EXPECT_EQ(movie.frame_count, render::read_movie(reference() / "m.mp4", false).frame_count);
  EXPECT_EQ(movie.frame_count, frames);
  // Done: the same command again has nothing to do.
  ASSERT_EQ(shell(run(dir, "--resume").replace(run(dir).find(" --quiet"), 8, ""), &out), 0) << out;
  EXPECT_NE(out.find("complete already"), std::string::npos) << out;
}

TEST_F(CheckpointCli, KilledBetweenAndDuringCheckpointsAndResumedIsBitIdentical) {
  const test::TempDir tmp("checkpoint-kill");
  const fs::path dir = tmp.path();
  std::string out;
  ASSERT_EQ(kill_when_exists(run(dir), dir / "run.h5.checkpoint"), 137);
  ASSERT_TRUE(fs::exists(dir / "run.h5.checkpoint")) << "no periodic checkpoint in 120 s";
  ASSERT_EQ(interrupt(run(dir, "--resume"), "KILL", 0.9), 137);
  // Killed while writing the next checkpoint (a test hook): the previous one is whole.
  const auto before = fs::last_write_time(dir / "run.h5.checkpoint");
  EXPECT_EQ(shell("GRANMOVIE_TEST_KILL_IN_CHECKPOINT=1 " + run(dir, "--resume")), 137);
  EXPECT_EQ(fs::last_write_time(dir / "run.h5.checkpoint"), before);
  ASSERT_EQ(shell(run(dir, "--resume"), &out), 0) << out;
  expect_same_run(reference() / "run.h5", dir / "run.h5");
  EXPECT_EQ(render::read_movie(dir / "m.mp4", false).frame_count, frames);
}

TEST_F(CheckpointCli, CheckpointsThatAreNotTheRunsAreRefused) {
  const test::TempDir tmp("checkpoint-refused");
  const fs::path dir = tmp.path();
  std::string out;
  ASSERT_EQ(interrupt(run(dir), "TERM", 0.5), 143);
  // Without --resume, the stopped run's files are refused.
  EXPECT_EQ(shell(run(dir), &out), 2);
  EXPECT_NE(out.find("already holds"), std::string::npos) << out;
  // The scene changed since the checkpoint.
  EXPECT_EQ(shell(run(dir, "--resume --set collisions.restitution=0.9"), &out), 2);
  EXPECT_NE(out.find("is of another scene"), std::string::npos) << out;
  // A checkpoint from another scene's folder.
  const test::TempDir other("checkpoint-other");
  ASSERT_EQ(interrupt(run(other.path(), "--set run.warmup=0.1"), "TERM", 0.5), 143);
  fs::copy_file(other / "run.h5.checkpoint", dir / "run.h5.checkpoint", fs::copy_options::overwrite_existing);
  EXPECT_EQ(shell(run(dir, "--resume"), &out), 2);
  EXPECT_NE(out.find("is of another scene"), std::string::npos) << out;
  // A corrupt checkpoint: bytes changed in the middle (the checksum), and a truncated one.
  ASSERT_EQ(interrupt(run(dir, "--force"), "TERM", 0.5), 143);
  const auto size = fs::file_size(dir / "run.h5.checkpoint");
  {
    std::fstream f(dir / "run.h5.checkpoint", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size - 64));
    f.write("granmovie", 9);
  }
  EXPECT_EQ(shell(run(dir, "--resume"), &out), 2);
  EXPECT_NE(out.find("damaged checkpoint"), std::string::npos) << out;
  fs::resize_file(dir / "run.h5.checkpoint", size / 2);
  EXPECT_EQ(shell(run(dir, "--resume"), &out), 2);
  EXPECT_NE(out.find("damaged"), std::string::npos) << out;
  // Another program version: its attribute, and its copy under the checksum,
  // as that version would have written them (the attribute alone is damage).
  EXPECT_EQ(shell("/usr/bin/python3 -c \"import h5py, numpy as np; f = h5py.File('" + (other / "run.h5.checkpoint").string() +
                  "', 'r+'); old = f.attrs['program_version']; old = old.decode() if isinstance(old, bytes) else old; "
                  "f.attrs['program_version'] = '0.0.1'; "
                  "text = f['attributes'][()].tobytes().replace(('program_version ' + old).encode(), b'program_version 0.0.1'); "
                  "del f['attributes']; "
                  "f.create_dataset('attributes', data=np.frombuffer(text, dtype=np.uint8), chunks=(len(text),), fletcher32=True)\""),
            0);
  fs::copy_file(other / "run.h5.checkpoint", dir / "run.h5.checkpoint", fs::copy_options::overwrite_existing);
  EXPECT_EQ(shell(run(dir, "--resume --set run.warmup=0.1"), &out), 2);
  EXPECT_NE(out.find("was written by granmovie 0.0.1"), std::string::npos) << out;
  // --resume with nothing to go on from starts afresh; --force starts over.
  const test::TempDir fresh("checkpoint-fresh");
  ASSERT_EQ(shell(run(fresh.path(), "--resume --set run.duration=0.1")), 0);
  EXPECT_TRUE(fs::exists(fresh / "run.h5"));
}
