// scene::read_text_file: regular files, FIFOs that deliver late or never,
// and the stop flag that ends a wait for a writer that never comes.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <thread>

#include "granmovie/scene/text_file.hpp"
#include "temp_dir.hpp"

using namespace granmovie;
namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;

TEST(TextFile, ReadsRegularFilesAndRefusesLargeOnes) {
  const test::TempDir dir("text-file");
  { std::ofstream(dir / "a.toml") << "title = \"a\"\n"; }
  EXPECT_EQ(scene::read_text_file(dir / "a.toml", 100, "scene file"), "title = \"a\"\n");
  { std::ofstream(dir / "big.toml") << std::string(3 << 20, 'x'); }
  try {
    scene::read_text_file(dir / "big.toml", 1 << 20, "scene file");
    FAIL();
  } catch (const scene::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than 1 MB, which no scene file is"), std::string::npos) << e.what();
  }
  EXPECT_THROW(scene::read_text_file(dir / "none.toml", 100, "scene file"), scene::SceneError);
}

TEST(TextFile, WaitsForAFifosWriter) {
  const test::TempDir dir("text-fifo");
  const fs::path fifo = dir / "scene.toml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    std::ofstream(fifo) << "title = \"late\"\n";
  });
  EXPECT_EQ(scene::read_text_file(fifo, 100, "scene file"), "title = \"late\"\n");
  writer.join();
}

TEST(TextFile, AStopEndsTheWaitForAWriterThatNeverComes) {
  const test::TempDir dir("text-stop");
  const fs::path fifo = dir / "never.toml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::atomic<bool> stop{false};
  scene::stop_reads_when(&stop);
  std::thread signal([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    stop = true;
  });
  const auto start = clock_type::now();
  EXPECT_THROW(scene::read_text_file(fifo, 100, "scene file"), scene::ReadStopped);
  const double waited = std::chrono::duration<double>(clock_type::now() - start).count();
  signal.join();
  scene::stop_reads_when(nullptr);
  EXPECT_GE(waited, 0.3);
  EXPECT_LT(waited, 1.0);  // the flag is seen within a tenth of a second
}
