// io::run_file_status against what can stand at a run file's path: nothing,
// files that are not run files, a stopped run's file, complete runs, and
// complete runs with a dataset removed or the file cut short.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>

#include "granmovie/io/run_file_status.hpp"
#include "granmovie/io/run_writer.hpp"
#include "granmovie/scene/scene_file.hpp"
#include "granmovie/sim/simulation.hpp"
#include "temp_dir.hpp"

using namespace granmovie;
namespace fs = std::filesystem;
using Kind = io::RunFileKind;

namespace {

const char* scene_text = R"([box]
width = 0.01
height = 0.01
[[species]]
name = "small"
radius = 2.5e-4
count = 60
[[reservoir]]
z = 0.002
temperature = 1
[[reservoir]]
z = 0.007
temperature = 2
[run]
warmup = 0.005
duration = 0.02
[frames]
interval = 0.01
[profiles]
bins = 5
interval = 0.002
[series]
interval = 0.005
)";

// A run of the scene into `path`: complete, or stopped halfway (its ".partial" file).
fs::path write_run(const fs::path& path, const scene::SceneFile& scene, bool complete) {
  sim::Simulation simulation(scene.physics);
  io::RunWriter writer(path, scene, simulation.frame().species);
  sim::RunCallbacks callbacks;
  callbacks.frame = [&](const Frame& f) { writer.write_frame(f); };
  if (complete) simulation.run(callbacks);
  else simulation.run_until(0.01, callbacks);
  return writer.finish(simulation.profiles(), simulation.series(), simulation.stats(), complete);
}

// Removes one link (a group or dataset) from an HDF5 file, as damage would.
void remove_link(const fs::path& file, const char* name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_GE(H5Ldelete(f, name, H5P_DEFAULT), 0) << name;
  H5Fclose(f);
}

}  // namespace

TEST(RunFileStatus, TellsCompleteRunsOfTheirSceneFromEverythingElse) {
  const test::TempDir dir("run-file-status");
  const scene::SceneFile scene = scene::parse_scene(scene_text, "status.toml");
  const scene::SceneFile other = scene::parse_scene(scene_text, "status.toml", {"initial.seed=7"});
  const fs::path complete = write_run(dir / "run.h5", scene, true);
  ASSERT_EQ(complete, dir / "run.h5");

  const io::RunFileStatus done = io::run_file_status(complete);
  EXPECT_EQ(done.kind, Kind::Complete) << done.reason;
  EXPECT_EQ(done.scene, scene.text);
  EXPECT_TRUE(done.complete_run_of(scene.text));
  EXPECT_FALSE(done.complete_run_of(other.text));  // another seed is another run

  const fs::path stopped = write_run(dir / "stopped.h5", scene, false);
  const io::RunFileStatus partial = io::run_file_status(stopped);
  EXPECT_EQ(partial.kind, Kind::Incomplete);
  EXPECT_EQ(partial.scene, scene.text);
  EXPECT_FALSE(partial.complete_run_of(scene.text));

  EXPECT_EQ(io::run_file_status(dir / "none.h5").kind, Kind::Missing);
  { std::ofstream(dir / "notes.h5") << "my notes"; }
  EXPECT_EQ(io::run_file_status(dir / "notes.h5").kind, Kind::NotRunFile);
  EXPECT_EQ(io::run_file_status(dir / "notes.h5").reason, "not an HDF5 file");
  const hid_t foreign = H5Fcreate((dir / "foreign.h5").c_str(), H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(foreign, 0);
  H5Fclose(foreign);
  EXPECT_EQ(io::run_file_status(dir / "foreign.h5").kind, Kind::NotRunFile);
  fs::create_directory(dir / "folder.h5");
  EXPECT_EQ(io::run_file_status(dir / "folder.h5").kind, Kind::NotRunFile);
  EXPECT_EQ(io::run_file_status(dir / "folder.h5").reason, "not a regular file");
  fs::create_symlink(dir / "nowhere.h5", dir / "dangling.h5");
  EXPECT_EQ(io::run_file_status(dir / "dangling.h5").kind, Kind::NotRunFile);
  fs::create_symlink(complete, dir / "link.h5");  // a link to a complete run is that run
  EXPECT_TRUE(io::run_file_status(dir / "link.h5").complete_run_of(scene.text));
}

TEST(RunFileStatus, ACompleteRunMissingWhatItsSceneAsksForIsDamaged) {
  const test::TempDir dir("run-file-damaged");
  const scene::SceneFile scene = scene::parse_scene(scene_text, "status.toml");
  const fs::path good = write_run(dir / "good.h5", scene, true);
  const std::pair<const char*, const char*> cases[] = {
      {"stats", "no /stats"},
      {"profiles", "no /profiles"},
      {"series", "no /series"},
      {"frames", "no /frames"},
      {"profiles/density_error", "profiles/density_error"},
      {"series/pressure", "series/pressure"},
  };
  for (const auto& [link, reason] : cases) {
    const fs::path damaged = dir / "damaged.h5";
    fs::copy_file(good, damaged, fs::copy_options::overwrite_existing);
    remove_link(damaged, link);
    const io::RunFileStatus status = io::run_file_status(damaged);
    EXPECT_EQ(status.kind, Kind::Damaged) << link;
    EXPECT_NE(status.reason.find(reason), std::string::npos) << link << ": " << status.reason;
    EXPECT_EQ(status.scene, scene.text) << link;  // still says whose run it was
  }
  // Cut short: HDF5's signature is there, the rest is not.
  fs::copy_file(good, dir / "short.h5");
  fs::resize_file(dir / "short.h5", fs::file_size(good) / 2);
  EXPECT_EQ(io::run_file_status(dir / "short.h5").kind, Kind::Damaged);
}
