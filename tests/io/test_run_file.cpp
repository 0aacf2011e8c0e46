// The run file against docs/run-file.md: written, read back, identical for
// the same seed, and never complete-looking when the run did not finish.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "granmovie/io/run_reader.hpp"
#include "granmovie/io/run_writer.hpp"
#include "granmovie/scene/scene_file.hpp"
#include "granmovie/sim/simulation.hpp"
#include "temp_dir.hpp"

using namespace granmovie;
namespace fs = std::filesystem;

namespace {

const char* scene_text = R"(title = "io test"
[box]
width = 0.02
height = 0.01
[[species]]
name = "small"
radius = 2.5e-4
count = 200
color = "#102030"
[[species]]
name = "large"
radius = 5e-4
count = 20
[[reservoir]]
z = 0.002
temperature = 3
[[reservoir]]
z = 0.007
[collisions]
restitution = 0.95
[run]
warmup = 0.01
duration = 0.05
[frames]
interval = 0.01
[profiles]
bins = 10
interval = 0.001
blocks = 4
[series]
interval = 0.01
)";


fs::path write_run(const fs::path& path, const scene::SceneFile& scene, double stop_at = -1) {
  sim::Simulation simulation(scene.physics);
  io::RunWriter writer(path, scene, simulation.frame().species);
  sim::RunCallbacks callbacks;
  callbacks.frame = [&](const Frame& f) { writer.write_frame(f); };
  const bool complete = stop_at < 0;
  if (complete) simulation.run(callbacks);
  else simulation.run_until(stop_at, callbacks);
  return writer.finish(simulation.profiles(), simulation.series(), simulation.stats(), complete);
}

}  // namespace

TEST(RunFile, RoundTripFollowsTheLayout) {
  const auto scene = scene::parse_scene(scene_text, "io.toml");
  const test::TempDir dir("io-roundtrip");
  const auto path = write_run(dir / "run.h5", scene);
  EXPECT_EQ(path, dir / "run.h5");
  EXPECT_FALSE(fs::exists(dir / "run.h5.partial"));
  io::RunReader run(path);
  EXPECT_TRUE(run.complete());
  EXPECT_EQ(run.particle_count(), 220u);
  EXPECT_EQ(run.scene().title, "io test");
  EXPECT_EQ(run.scene().style.species_color.at(0), (render::Rgb{0x10, 0x20, 0x30}));
  ASSERT_EQ(run.frame_times().size(), 6u);
  EXPECT_NEAR(run.frame_times()[5], 0.06, 1e-15);
  const Frame f = run.frame(5);
  EXPECT_EQ(f.size(), 220u);
  EXPECT_EQ(f.species_radius[1], 5e-4);
  // Masses from the stored scene, as the simulation's frames carry them.
  ASSERT_EQ(f.species_mass.size(), 2u);
  EXPECT_DOUBLE_EQ(f.species_mass[1], run.scene().physics.species_mass(1));
  EXPECT_EQ(f.reservoir_z.size(), 2u);
  for (const auto& r : f.position) {
    EXPECT_GE(r[0], 0);
    EXPECT_LT(r[0], 0.02);
    EXPECT_GE(r[1], 0);
    EXPECT_LT(r[1], 0.01);
  }
  const auto p = run.profiles();
  EXPECT_EQ(p.species, 2);
  EXPECT_EQ(p.bins, 10);
  EXPECT_EQ(p.samples, 51);
  EXPECT_EQ(p.density.size(), 20u);
  const auto s = run.series();
  EXPECT_EQ(s.time.size(), 5u);
  EXPECT_EQ(s.temperature.size(), 10u);
  EXPECT_THROW(run.frame(6), io::IoError);
}

TEST(RunFile, SameSeedSameDatasets) {
  const auto scene = scene::parse_scene(scene_text, "io.toml");
  const test::TempDir dir("io-determinism");
  io::RunReader a(write_run(dir / "a.h5", scene)), b(write_run(dir / "b.h5", scene));
  for (std::size_t k = 0; k < a.frame_times().size(); ++k) {
    EXPECT_EQ(a.frame(k).position, b.frame(k).position);
    EXPECT_EQ(a.frame(k).velocity, b.frame(k).velocity);
  }
  EXPECT_EQ(a.profiles().density, b.profiles().density);
  EXPECT_EQ(a.profiles().temperature_error, b.profiles().temperature_error);
  EXPECT_EQ(a.series().pressure, b.series().pressure);
}

TEST(RunFile, StoppedRunNeverLooksComplete) {
  const auto scene = scene::parse_scene(scene_text, "io.toml");
  const test::TempDir dir("io-stopped");
  const auto path = write_run(dir / "run.h5", scene, 0.035);
  EXPECT_EQ(path, dir / "run.h5.partial");
  EXPECT_FALSE(fs::exists(dir / "run.h5"));
  io::RunReader run(path);  // still readable
  EXPECT_FALSE(run.complete());
  EXPECT_EQ(run.frame_times().size(), 3u);
}

TEST(RunFile, BadFilesAreClearErrors) {
  const test::TempDir dir("io-bad");
  try {
    io::RunReader run(dir / "missing.h5");
    FAIL();
  } catch (const io::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.h5: no such file"), std::string::npos);
  }
  { std::ofstream(dir / "text.h5") << "not hdf5"; }
  try {
    io::RunReader run(dir / "text.h5");
    FAIL();
  } catch (const io::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("text.h5: not an HDF5 file"), std::string::npos);
  }
  const auto scene = scene::parse_scene(scene_text, "io.toml");
  EXPECT_THROW(io::RunWriter(dir / "no" / "such" / "dir" / "run.h5", scene, std::vector<std::int32_t>{}), io::IoError);
}
