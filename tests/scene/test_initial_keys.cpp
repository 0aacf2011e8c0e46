// Chosen initial states in scene files: [initial] state (a CSV file read
// relative to the scene file) and [[species]] region; every bad state names
// the state file and its row.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "granmovie/scene/scene_file.hpp"
#include "temp_dir.hpp"

using granmovie::scene::load_scene_file;
using granmovie::scene::parse_scene;
using granmovie::scene::SceneError;

namespace {

// A bed with walls at z = 0 and 0.04 m, periodic in x (0.02 m); no counts:
// the state gives them.
const std::string bed = R"(title = "bed"
[box]
width = 0.02
height = 0.04
boundary_z = "walls"
[[species]]
name = "small"
radius = 5e-4
[[species]]
name = "intruder"
radius = 2e-3
[run]
duration = 1.0
[initial]
state = "state.csv"
)";

void write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string load_error(const std::filesystem::path& scene) {
  try {
    load_scene_file(scene);
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << scene;
  return "";
}

}  // namespace

TEST(SceneInitialState, CsvStateGivesPositionsVelocitiesAndCounts) {
  granmovie::test::TempDir dir("initial-csv");
  std::filesystem::create_directories(dir / "beds");
  write(dir / "beds/bed.toml", bed);
  write(dir / "beds/state.csv",
        "x,z,vx,vz,species\n0.005,0.001,0.1,-0.2,small\n0.015, 0.001 ,0,0,small\r\n0.01,0.01,0,1.5,intruder\n\n");
  const auto file = load_scene_file(dir / "beds/bed.toml");  // the state beside the scene, not in the working folder
  const auto& s = file.physics;
  ASSERT_TRUE(s.initial_state);
  const auto& g = *s.initial_state;
  ASSERT_EQ(g.position.size(), 3u);
  EXPECT_EQ(s.species[0].count, 2);
  EXPECT_EQ(s.species[1].count, 1);
  EXPECT_EQ(g.position[1][1], 0.001);
  EXPECT_EQ(g.velocity[0][1], -0.2);
  EXPECT_EQ(g.velocity[2][1], 1.5);
  EXPECT_EQ(g.species, (std::vector<std::int32_t>{0, 0, 1}));
  // The stored text carries the counts, and reads back alone (without the state).
  const auto again = parse_scene(file.text, "stored").physics;
  EXPECT_EQ(again.species[0].count, 2);
  EXPECT_EQ(again.species[1].count, 1);
  EXPECT_FALSE(again.initial_state);
}

TEST(SceneInitialState, GivenCountMustMatch) {
  granmovie::test::TempDir dir("initial-count");
  std::string scene = bed;
  scene.replace(scene.find("radius = 5e-4\n"), 14, "radius = 5e-4\ncount = 3\n");
  write(dir / "bed.toml", scene);
  write(dir / "state.csv", "x,z,vx,vz,species\n0.005,0.001,0,0,small\n0.01,0.01,0,0,intruder\n");
  const auto m = load_error(dir / "bed.toml");
  EXPECT_NE(m.find("bed.toml:9: species[0].count: expected 1, the number of small disks in"), std::string::npos) << m;
  scene.replace(scene.find("count = 3"), 9, "count = 1");
  write(dir / "bed.toml", scene);
  EXPECT_EQ(load_scene_file(dir / "bed.toml").physics.species[0].count, 1);
}

TEST(SceneInitialState, BadStatesNameTheFileAndRow) {
  granmovie::test::TempDir dir("initial-bad");
  write(dir / "bed.toml", bed);
  const std::string state = (dir / "state.csv").string();
  struct Case {
    std::string csv, expected;
  };
  const std::vector<Case> cases{
      {"x,y,vx,vz,species\n", "bed.toml:15: initial.state: " + state + ":1: expected the header x,z,vx,vz,species"},
      {"", "initial.state: " + state + ": empty"},
      {"x,z,vx,vz,species\n", "initial.state: " + state + ": no disks"},
      {"x,z,vx,vz,species\n0.005,0.001,0,0,small\n0.005,0.01,0,small\n", state + ":3: row 2: expected 5 fields"},
      {"x,z,vx,vz,species\n0.005,0.001,0,0,small\n0.005,abc,0,0,small\n", state + ":3: row 2: z: expected a number, got \"abc\""},
      {"x,z,vx,vz,species\n0.005,0.001,0,0,large\n", state + ":2: row 1: species \"large\" is not one of the scene's (small, intruder)"},
      {"x,z,vx,vz,species\n0.005,0.001,nan,0,small\n", state + ":2: row 1: expected finite numbers"},
      {"x,z,vx,vz,species\n0.005,0.001,0,inf,small\n", state + ":2: row 1: expected finite numbers"},
      {"x,z,vx,vz,species\n0.005,0.01,1e200,0,small\n", state + ":2: row 1: a speed of 1e+200 m/s, beyond what double precision"},
      // Overlaps: the later row named, with the row it overlaps; across the periodic x edge too.
      {"x,z,vx,vz,species\n0.005,0.001,0,0,small\n0.01,0.01,0,0,intruder\n0.0055,0.0015,0,0,small\n",
       state + ":4: row 3: the disk overlaps row 1 (their centres closer than the sum of their radii)"},
      {"x,z,vx,vz,species\n0.0003,0.001,0,0,small\n0.01,0.01,0,0,intruder\n0.0198,0.001,0,0,small\n",
       state + ":4: row 3: the disk overlaps row 1"},
      {"x,z,vx,vz,species\n0.005,0.003,0,0,small\n0.005,0.0054,0,0,intruder\n", state + ":3: row 2: the disk overlaps row 1"},
      {"x,z,vx,vz,species\n0.025,0.01,0,0,small\n", state + ":2: row 1: x = 0.025 is outside [0, 0.02) m"},
      {"x,z,vx,vz,species\n-0.001,0.01,0,0,small\n", state + ":2: row 1: x = -0.001 is outside [0, 0.02) m"},
      // Between walls the whole disk is inside: its centre at least a radius from each.
      {"x,z,vx,vz,species\n0.01,0.0004,0,0,small\n", state + ":2: row 1: z = 0.0004 is outside [0.0005, 0.0395] m (inside the walls)"},
      {"x,z,vx,vz,species\n0.01,0.039,0,0,intruder\n", state + ":2: row 1: z = 0.039 is outside [0.002, 0.038] m"},
  };
  for (const auto& c : cases) {
    write(dir / "state.csv", c.csv);
    const auto m = load_error(dir / "bed.toml");
    EXPECT_NE(m.find(c.expected), std::string::npos) << "got: " << m << "\nexpected: " << c.expected;
  }
  // Touching disks are no overlap: centres exactly the sum of the radii apart.
  write(dir / "state.csv", "x,z,vx,vz,species\n0.005,0.001,0,0,small\n0.006,0.001,0,0,small\n0.005,0.0035,0,0,intruder\n");
  EXPECT_EQ(load_scene_file(dir / "bed.toml").physics.initial_state->position.size(), 3u);
  std::filesystem::remove(dir / "state.csv");
  std::filesystem::create_directory(dir / "state.csv");
  EXPECT_NE(load_error(dir / "bed.toml").find(state + ": not a regular file"), std::string::npos);
  std::filesystem::remove(dir / "state.csv");
  std::string from_device = bed;
  from_device.replace(from_device.find("\"state.csv\""), 11, "\"/dev/zero\"");
  write(dir / "device.toml", from_device);
  EXPECT_NE(load_error(dir / "device.toml").find("initial.state: /dev/zero: not a regular file"), std::string::npos);
  const auto m = load_error(dir / "bed.toml");
  EXPECT_NE(m.find("bed.toml:15: initial.state: " + state + ": no such file"), std::string::npos) << m;
}

TEST(SceneInitialState, StateRefusesWhatItReplaces) {
  granmovie::test::TempDir dir("initial-refuse");
  write(dir / "state.csv", "x,z,vx,vz,species\n0.005,0.001,0,0,small\n0.01,0.01,0,0,intruder\n");
  const auto refused = [&](const std::string& scene, const std::string& expected) {
    write(dir / "bed.toml", scene);
    const auto m = load_error(dir / "bed.toml");
    EXPECT_NE(m.find(expected), std::string::npos) << "got: " << m << "\nexpected: " << expected;
  };
  refused(bed + "temperature = 2\n", "bed.toml:16: initial.temperature: the state gives every disk's velocity");
  refused(bed + "state_frame = 3\n", "bed.toml:16: initial.state_frame: expected a run file as the state, got a CSV file");
  std::string no_state = bed;
  no_state.replace(no_state.find("state = \"state.csv\"\n"), 20, "state_frame = 3\n");
  no_state.replace(no_state.find("radius = 5e-4\n"), 14, "radius = 5e-4\ncount = 3\n");
  no_state.replace(no_state.find("radius = 2e-3\n"), 14, "radius = 2e-3\ncount = 1\n");
  refused(no_state, "initial.state_frame: expected a state (a run file) to take the frame from");
  std::string region = bed;
  region.replace(region.find("radius = 2e-3\n"), 14, "radius = 2e-3\nregion = [0, 0, 0.02, 0.01]\n");
  refused(region, "species[1].region: [initial] state gives every disk's position: expected no region");
}

TEST(SceneInitialState, TextAloneNeedsCounts) {
  // parse_scene has no folder to find the state in: counts must be given.
  try {
    parse_scene(bed, "text.toml");
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("species[0].count: missing; expected a non-negative integer (a state is read only "
                                          "with the scene loaded from its file)"),
              std::string::npos) << e.what();
  }
}

namespace {

const std::string region_bed = R"(title = "region"
[box]
width = 0.02
height = 0.04
boundary_z = "walls"
[[species]]
name = "small"
radius = 5e-4
count = 100
[[species]]
name = "intruder"
radius = 2e-3
count = 1
region = [0.008, 0.0, 0.012, 0.006]
[run]
duration = 1.0
)";

std::string parse_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_scene(text, "region.toml", overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

}  // namespace

TEST(SceneRegion, ParsedIntoTheSpecies) {
  const auto s = parse_scene(region_bed, "region.toml").physics;
  ASSERT_TRUE(s.species[1].region);
  EXPECT_EQ(*s.species[1].region, (std::array<double, 4>{0.008, 0.0, 0.012, 0.006}));
  EXPECT_FALSE(s.species[0].region);
  EXPECT_NO_THROW(parse_scene(region_bed, "r.toml", {"species.intruder.region=[0, 0, 0.02, 0.04]"}));
}

TEST(SceneRegion, Refusals) {
  const std::string key = "region.toml:14: species[1].region: ";
  struct Case {
    std::string set, expected;
  };
  const std::vector<Case> cases{
      {"species.intruder.region=[0.012, 0, 0.008, 0.006]", "expected [x0, z0, x1, z1] (m), inside the box with x0 < x1 and z0 < z1, "
                                                          "got [0.012, 0, 0.008, 0.006] (empty or inverted)"},
      {"species.intruder.region=[0, 0, 0.03, 0.006]", "outside the box and its walls at t = 0, [0, 0, 0.02, 0.04]"},
      {"species.intruder.region=[0, -0.001, 0.02, 0.006]", "outside the box and its walls"},
      {"species.intruder.region=[0, 0, 0.02]", "expected [x0, z0, x1, z1] (m), inside the box with x0 < x1 and z0 < z1, got an array of 3"},
      {"species.intruder.region=[0, 0, 0.003, 0.04]", "is narrower than one disk of this species (diameter 0.004 m)"},
      {"species.small.region=[0, 0, 0.005, 0.005]", "100 disks of radius 0.0005 m would cover 3.14159 of [0, 0, 0.005, 0.005], above the "
                                                   "close-packing limit"},
  };
  for (const auto& c : cases) {
    const auto m = parse_error(region_bed, {c.set});
    EXPECT_NE(m.find(c.expected), std::string::npos) << "got: " << m << "\nexpected: " << c.expected;
  }
  // Clear of a moving floor wherever it is at t = 0: A (1 + sin(phase)) = 2 mm at phase pi/2.
  const auto m = parse_error(region_bed + "[walls.bottom]\namplitude = 1e-3\nfrequency = 10\nphase = 1.5707963267948966\n");
  EXPECT_NE(m.find(key + "expected [x0, z0, x1, z1] (m), inside the box with x0 < x1 and z0 < z1, got [0.008, 0, 0.012, 0.006]: "
                         "outside the box and its walls at t = 0, [0, 0.002, 0.02, 0.04]"),
            std::string::npos) << m;
}
