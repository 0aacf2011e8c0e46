// The run file's datasets for walls and gravity (docs/run-file.md): the
// per-disk radius and mass, /walls, /box/gravity, the wall and potential
// energy series, and frames that carry the walls where they are at the
// frame's time; a file written before these datasets still reads.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include "granmovie/io/run_reader.hpp"
#include "granmovie/io/run_writer.hpp"
#include "granmovie/scene/scene_file.hpp"
#include "temp_dir.hpp"

using namespace granmovie;
namespace fs = std::filesystem;

namespace {

// A vibrated bed under gravity: a moving floor, a thermal ceiling.
const char* bed_text = R"(title = "walls io"
[box]
width = 0.01
height = 0.02
boundary_z = "walls"
[walls]
restitution = 0.9
[walls.bottom]
amplitude = 1e-3
frequency = 25.0
phase = 0.3
[walls.top]
temperature = 2.0
[gravity]
acceleration = [0.0, -9.81]
[[species]]
name = "small"
radius = 2.5e-4
count = 3
[[species]]
name = "intruder"
radius = 1e-3
count = 1
[run]
duration = 0.1
[frames]
interval = 0.05
[series]
interval = 0.05
)";

template <class T>
std::vector<T> read_raw(const fs::path& file, const char* name, hid_t type, std::size_t count) {
  std::vector<T> out(count);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0);
  const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  EXPECT_GE(d, 0) << name;
  const hid_t space = H5Dget_space(d);
  EXPECT_EQ(H5Sget_simple_extent_npoints(space), static_cast<hssize_t>(count)) << name;
  EXPECT_GE(H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0) << name;
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  return out;
}

bool has(const fs::path& file, const char* name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const bool found = H5Lexists(f, name, H5P_DEFAULT) > 0;
  H5Fclose(f);
  return found;
}

// Frames and series written by hand (the engine's numbers are not what is
// tested here: the file's layout and its reading back are).
fs::path write_bed(const fs::path& path, const scene::SceneFile& file) {
  const std::vector<std::int32_t> species{0, 1, 0, 0};
  io::RunWriter writer(path, file, species);
  for (const double t : {0.0, 0.05, 0.1}) {
    Frame f;
    f.time = t;
    f.box = {0.01, 0.02};
    f.position = {{0.002, 0.004}, {0.005, 0.006}, {0.008, 0.004}, {0.005, 0.015}};
    f.velocity = {{0.1, 0}, {0, -0.2}, {0, 0}, {0.3, 0.1}};
    f.species = species;
    writer.write_frame(f);
  }
  sim::Series series;
  series.species = 2;
  series.time = {0.05, 0.1};
  series.temperature = {1, 2, 1.5, 2.5};
  series.collisions = {10, 20};
  series.pressure = {0.5, 0.6};
  series.wall_collisions = {3, 1, 0, 0, 7, 2, 0, 0};
  series.wall_work = {0.25, -0.5, 0, 0, 0.75, -1.25, 0, 0};
  series.potential_energy = {0.125, 0.0625};
  return writer.finish(sim::Profiles{}, series, sim::RunStats{}, true);
}

}  // namespace

TEST(RunFileWalls, WallsGravityAndPerDiskDatasets) {
  const auto file = scene::parse_scene(bed_text, "bed.toml");
  const test::TempDir dir("io-walls");
  const auto path = write_bed(dir / "run.h5", file);
  // Per disk, from its species: radius (m) and mass (m ~ a^3, the lightest 1).
  EXPECT_EQ(read_raw<double>(path, "particles/radius", H5T_NATIVE_DOUBLE, 4), (std::vector<double>{2.5e-4, 1e-3, 2.5e-4, 2.5e-4}));
  EXPECT_EQ(read_raw<double>(path, "particles/mass", H5T_NATIVE_DOUBLE, 4), (std::vector<double>{1, 64, 1, 1}));
  // /walls: bottom, top, left, right.
  EXPECT_EQ(read_raw<std::int32_t>(path, "walls/present", H5T_NATIVE_INT32, 4), (std::vector<std::int32_t>{1, 1, 0, 0}));
  EXPECT_EQ(read_raw<double>(path, "walls/restitution", H5T_NATIVE_DOUBLE, 4), (std::vector<double>{0.9, 1, 0, 0}));
  EXPECT_EQ(read_raw<double>(path, "walls/amplitude", H5T_NATIVE_DOUBLE, 4), (std::vector<double>{1e-3, 0, 0, 0}));
  EXPECT_EQ(read_raw<double>(path, "walls/frequency", H5T_NATIVE_DOUBLE, 4), (std::vector<double>{25, 0, 0, 0}));
  EXPECT_EQ(read_raw<double>(path, "walls/phase", H5T_NATIVE_DOUBLE, 4), (std::vector<double>{0.3, 0, 0, 0}));
  EXPECT_EQ(read_raw<double>(path, "walls/temperature", H5T_NATIVE_DOUBLE, 4), (std::vector<double>{0, 2, 0, 0}));
  EXPECT_EQ(read_raw<double>(path, "box/gravity", H5T_NATIVE_DOUBLE, 2), (std::vector<double>{0, -9.81}));
  EXPECT_EQ(read_raw<std::int64_t>(path, "series/wall_collisions", H5T_NATIVE_INT64, 8),
            (std::vector<std::int64_t>{3, 1, 0, 0, 7, 2, 0, 0}));

  io::RunReader run(path);
  for (std::size_t k = 0; k < 3; ++k) {
    const Frame f = run.frame(k);
    ASSERT_EQ(f.walls.size(), 4u);
    // The floor at A (1 + sin(2 pi f t + phase)), written here independently.
    const double expected = 1e-3 * (1 + std::sin(2 * std::numbers::pi * 25.0 * f.time + 0.3));
    EXPECT_TRUE(f.walls[0].present && f.walls[0].moving && !f.walls[0].thermal);
    EXPECT_NEAR(f.walls[0].offset, expected, 1e-15) << "frame " << k;
    EXPECT_TRUE(f.walls[1].present && f.walls[1].thermal && !f.walls[1].moving);
    EXPECT_EQ(f.walls[1].offset, 0.0);
    EXPECT_FALSE(f.walls[2].present || f.walls[3].present);
  }
  EXPECT_NE(run.frame(0).walls[0].offset, run.frame(1).walls[0].offset);  // the floor moved
  const auto s = run.series();
  EXPECT_EQ(s.wall_collisions, (std::vector<std::int64_t>{3, 1, 0, 0, 7, 2, 0, 0}));
  EXPECT_EQ(s.wall_work, (std::vector<double>{0.25, -0.5, 0, 0, 0.75, -1.25, 0, 0}));
  EXPECT_EQ(s.potential_energy, (std::vector<double>{0.125, 0.0625}));
}

TEST(RunFileWalls, NothingOfWallsWithoutThem) {
  // A periodic box without gravity: no /walls, no /box/gravity, no wall series; frames without walls.
  std::string text = bed_text;
  const auto cut = [&](const std::string& from, const std::string& to) {
    const auto a = text.find(from);
    text.erase(a, text.find(to, a) - a);
  };
  cut("boundary_z", "[[species]]");
  const auto file = scene::parse_scene(text, "periodic.toml");
  const test::TempDir dir("io-no-walls");
  const std::vector<std::int32_t> species{0, 1, 0, 0};
  io::RunWriter writer(dir / "run.h5", file, species);
  Frame f;
  f.box = {0.01, 0.02};
  f.position = {{0.002, 0.004}, {0.005, 0.006}, {0.008, 0.004}, {0.005, 0.015}};
  f.species = species;
  writer.write_frame(f);
  sim::Series series;
  series.species = 2;
  series.time = {0.05};
  series.temperature = {1, 2};
  series.collisions = {10};
  series.pressure = {0.5};
  const auto path = writer.finish(sim::Profiles{}, series, sim::RunStats{}, true);
  EXPECT_TRUE(has(path, "particles/radius"));
  EXPECT_FALSE(has(path, "walls"));
  EXPECT_FALSE(has(path, "box/gravity"));
  EXPECT_FALSE(has(path, "series/wall_collisions"));
  EXPECT_FALSE(has(path, "series/potential_energy"));
  io::RunReader run(path);
  EXPECT_TRUE(run.frame(0).walls.empty());
  EXPECT_TRUE(run.series().wall_collisions.empty());
  EXPECT_TRUE(run.series().potential_energy.empty());
}

TEST(RunFileWalls, FileWrittenBeforeTheseDatasetsStillReads) {
  // tests/io/data/run_before_walls.h5: written from run_before_walls.toml by the
  // program before per-disk radii, walls and gravity were stored.
  const fs::path old = "tests/io/data/run_before_walls.h5";
  ASSERT_FALSE(has(old, "particles/radius"));
  io::RunReader run(old);
  EXPECT_TRUE(run.complete());
  EXPECT_EQ(run.particle_count(), 12u);
  ASSERT_EQ(run.frame_times().size(), 3u);
  const Frame f = run.frame(2);
  EXPECT_EQ(f.size(), 12u);
  EXPECT_TRUE(f.walls.empty());
  const auto s = run.series();
  EXPECT_EQ(s.time.size(), 2u);
  EXPECT_TRUE(s.wall_collisions.empty());
  EXPECT_TRUE(s.wall_work.empty());
  EXPECT_TRUE(s.potential_energy.empty());
  EXPECT_EQ(run.profiles().bins, 4);
}

TEST(RunFileWalls, RunFileFrameAsInitialState) {
  // [initial] state = a run file: frame K (default the last) continues it
  // under another scene, its species matched by name.
  scene::set_run_state_reader(io::read_run_state);
  const test::TempDir dir("io-state");
  const auto run_path = write_bed(dir / "bed.h5", scene::parse_scene(bed_text, "bed.toml"));
  std::string next = bed_text;
  for (const char* count : {"count = 3\n", "count = 1\n"}) next.erase(next.find(count), std::string(count).size());
  next += "[initial]\nstate = \"bed.h5\"\nstate_frame = 1\n";
  { std::ofstream(dir / "next.toml") << next; }
  const auto loaded = scene::load_scene_file(dir / "next.toml").physics;
  ASSERT_TRUE(loaded.initial_state);
  EXPECT_EQ(loaded.species[0].count, 3);
  EXPECT_EQ(loaded.species[1].count, 1);
  const io::RunReader run(run_path);
  EXPECT_EQ(loaded.initial_state->position, run.frame(1).position);
  EXPECT_EQ(loaded.initial_state->velocity, run.frame(1).velocity);
  EXPECT_EQ(loaded.initial_state->species, (std::vector<std::int32_t>{0, 1, 0, 0}));
  // A frame beyond the last: refused naming the key, the file and the frames it has.
  next.replace(next.find("state_frame = 1"), 15, "state_frame = 3");
  { std::ofstream(dir / "next.toml") << next; }
  try {
    scene::load_scene_file(dir / "next.toml");
    ADD_FAILURE() << "no error";
  } catch (const scene::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("next.toml:29: initial.state: " + (dir / "bed.h5").string() + ": frame 3 does not exist (the run has 3 frames, 0 to 2)"),
              std::string::npos) << e.what();
  }
}
