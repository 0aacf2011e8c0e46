// Walls and gravity in scene files: box.boundary_x / boundary_z, [walls] and
// its per-wall tables, [gravity]; every refusal names the file, the line and
// the key.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "granmovie/scene/scene_file.hpp"

using granmovie::scene::parse_scene;
using granmovie::scene::SceneError;
using granmovie::sim::Boundary;
using granmovie::sim::WallSide;

namespace {

// A bed: walls at z = 0 and z = height, periodic in x. Line 5 is the last
// line of [box]; the tables a test appends start at line 12.
const std::string bed = R"(title = "bed"
[box]
width = 0.02
height = 0.04
boundary_z = "walls"
[[species]]
name = "small"
radius = 5e-4
count = 50
[run]
duration = 1.0
)";

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_scene(text, "bed.toml", overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

const granmovie::sim::WallSpec& wall(const granmovie::sim::Scene& s, WallSide side) {
  return *s.walls[static_cast<std::size_t>(side)];
}

}  // namespace

TEST(SceneWalls, WithoutWallsNothingChanges) {
  std::string periodic = bed;
  periodic.replace(periodic.find("boundary_z = \"walls\"\n"), 21, "");
  const auto s = parse_scene(periodic, "p.toml").physics;
  EXPECT_EQ(s.boundary_x, Boundary::Periodic);
  EXPECT_EQ(s.boundary_z, Boundary::Periodic);
  EXPECT_FALSE(s.has_walls());
  EXPECT_FALSE(s.has_gravity());
  for (const auto& w : s.walls) EXPECT_FALSE(w);
  EXPECT_TRUE(s.frame_walls(0).empty());
  // The default spelt out reads the same.
  const auto spelt = parse_scene(bed + "", "b.toml", {"box.boundary_z=periodic", "box.boundary_x=\"periodic\""}).physics;
  EXPECT_FALSE(spelt.has_walls());
}

TEST(SceneWalls, DefaultWallsAreStaticAndElastic) {
  const auto s = parse_scene(bed, "bed.toml").physics;
  EXPECT_EQ(s.boundary_z, Boundary::Walls);
  EXPECT_EQ(s.boundary_x, Boundary::Periodic);
  ASSERT_TRUE(s.walls[0] && s.walls[1]);
  EXPECT_FALSE(s.walls[2] || s.walls[3]);  // exactly the sides that have walls
  EXPECT_EQ(wall(s, WallSide::Bottom).restitution, 1.0);
  EXPECT_FALSE(wall(s, WallSide::Bottom).moving());
  EXPECT_FALSE(wall(s, WallSide::Top).thermal());
}

TEST(SceneWalls, DefaultsAndPerWallTables) {
  const auto s = parse_scene(bed + R"([walls]
restitution = 0.9
[walls.bottom]
restitution = 0.8
amplitude = 1e-3
frequency = 20.0
phase = 0.5
[walls.top]
[gravity]
acceleration = [0.5, -9.81]
)", "bed.toml").physics;
  const auto& b = wall(s, WallSide::Bottom);
  EXPECT_EQ(b.restitution, 0.8);
  EXPECT_EQ(b.amplitude, 1e-3);
  EXPECT_EQ(b.frequency, 20.0);
  EXPECT_EQ(b.phase, 0.5);
  EXPECT_TRUE(b.moving());
  EXPECT_EQ(wall(s, WallSide::Top).restitution, 0.9);  // the default
  EXPECT_FALSE(wall(s, WallSide::Top).moving());
  EXPECT_EQ(s.gravity[0], 0.5);
  EXPECT_EQ(s.gravity[1], -9.81);
  EXPECT_TRUE(s.has_gravity());
}

TEST(SceneWalls, ThermalWallTakesNoMechanicalDefaults) {
  const auto s = parse_scene(bed + "[walls]\nrestitution = 0.7\n[walls.bottom]\ntemperature = 2.0\n", "bed.toml").physics;
  const auto& b = wall(s, WallSide::Bottom);
  ASSERT_TRUE(b.thermal());
  EXPECT_EQ(*b.temperature, 2.0);
  EXPECT_EQ(b.restitution, 1.0);  // not used by a thermal wall; the default is for the others
  EXPECT_EQ(wall(s, WallSide::Top).restitution, 0.7);
  // A default temperature makes thermal every wall whose own table sets nothing mechanical.
  const auto t = parse_scene(bed + "[walls]\ntemperature = 3.0\n[walls.top]\nrestitution = 0.5\n", "bed.toml").physics;
  EXPECT_TRUE(wall(t, WallSide::Bottom).thermal());
  EXPECT_FALSE(wall(t, WallSide::Top).thermal());
  EXPECT_EQ(wall(t, WallSide::Top).restitution, 0.5);
}

TEST(SceneWalls, SideWallsAndAllFour) {
  const auto s = parse_scene(bed + "[walls.left]\nrestitution = 0.5\n", "bed.toml", {"box.boundary_x=walls"}).physics;
  ASSERT_TRUE(s.walls[2] && s.walls[3]);
  EXPECT_EQ(wall(s, WallSide::Left).restitution, 0.5);
  EXPECT_EQ(wall(s, WallSide::Right).restitution, 1.0);
  EXPECT_EQ(s.frame_walls(0).size(), 4u);
}

TEST(SceneWalls, OverridesReachEveryWallKey) {
  const auto s = parse_scene(bed, "bed.toml",
                             {"walls.bottom.amplitude=2e-4", "walls.bottom.frequency=50", "walls.top.temperature=4",
                              "gravity.acceleration=[0, -9.81]"})
                     .physics;
  EXPECT_EQ(wall(s, WallSide::Bottom).amplitude, 2e-4);
  EXPECT_EQ(wall(s, WallSide::Bottom).frequency, 50.0);
  EXPECT_TRUE(wall(s, WallSide::Top).thermal());
  EXPECT_EQ(s.gravity[1], -9.81);
  // An override's error names the --set.
  const auto m = error_of(bed, {"walls.bottom.restitution=1.5"});
  EXPECT_NE(m.find("--set walls.bottom.restitution=1.5: walls.bottom.restitution: expected a number in [0, 1], got 1.5"),
            std::string::npos) << m;
}

TEST(SceneWalls, TheStoredTextReadsBackTheSame) {
  const auto file = parse_scene(bed + "[walls.bottom]\namplitude = 1e-3\nfrequency = 30\n[gravity]\nacceleration = [0, -9.81]\n",
                                "bed.toml");
  const auto again = parse_scene(file.text, "stored").physics;
  EXPECT_EQ(again.boundary_z, Boundary::Walls);
  EXPECT_EQ(wall(again, WallSide::Bottom).amplitude, 1e-3);
  EXPECT_EQ(again.gravity[1], -9.81);
}

TEST(SceneWalls, Refusals) {
  struct Case {
    std::string append;
    std::vector<std::string> overrides;
    std::string expected;
  };
  const std::vector<Case> cases{
      {"", {"box.boundary_z=\"wall\""}, "--set box.boundary_z=\"wall\": box.boundary_z: expected \"periodic\" or \"walls\", got \"wall\""},
      {"[walls.left]\nrestitution = 0.5\n", {},
       "bed.toml:12: walls.left: box.boundary_x is \"periodic\": this side has no wall"},
      {"[walls.floor]\n", {}, "bed.toml:12: walls.floor: unknown key (known here: restitution, amplitude, frequency, phase, "
                              "temperature, tangential_restitution, bottom, top, left, right)"},
      {"[walls.bottom]\nrestitution = 1.2\n", {}, "bed.toml:13: walls.bottom.restitution: expected a number in [0, 1], got 1.2"},
      {"[walls.bottom]\nrestitution = nan\n", {}, "bed.toml:13: walls.bottom.restitution: expected a number in [0, 1], got nan"},
      {"[walls.bottom]\namplitude = inf\nfrequency = 1\n", {},
       "bed.toml:13: walls.bottom.amplitude: expected a non-negative distance (m), got inf"},
      {"[walls.bottom]\namplitude = -1e-3\n", {}, "walls.bottom.amplitude: expected a non-negative distance (m), got -0.001"},
      {"[walls.bottom]\namplitude = 1e-3\n", {},
       "bed.toml:13: walls.bottom.amplitude: expected a frequency (Hz) with it: an amplitude without a frequency"},
      {"[walls.bottom]\nfrequency = 10\n", {},
       "bed.toml:13: walls.bottom.frequency: expected an amplitude (m) with it: a frequency without an amplitude"},
      {"[walls.bottom]\nphase = 1\n", {}, "bed.toml:13: walls.bottom.phase: expected no phase on a wall that does not move"},
      {"[walls.bottom]\ntemperature = 2\namplitude = 1e-3\nfrequency = 5\n", {},
       "bed.toml:14: walls.bottom.amplitude: a thermal wall (walls.bottom.temperature = 2) neither moves nor bounces"},
      {"[walls.bottom]\ntemperature = 2\nrestitution = 0.5\n", {},
       "bed.toml:14: walls.bottom.restitution: a thermal wall (walls.bottom.temperature = 2) neither moves nor bounces"},
      {"[walls]\ntemperature = 2\namplitude = 1e-3\n", {}, "bed.toml:14: walls.amplitude: a thermal wall"},
      {"[walls.bottom]\ntemperature = 0\n", {}, "walls.bottom.temperature: expected a positive temperature"},
      // A thermal wall as hot as no double can track (its key named, from its own table or the default).
      {"[walls.bottom]\ntemperature = 1e250\n", {}, "bed.toml:13: walls.bottom.temperature: 1e+250 makes species small"},
      {"[walls]\ntemperature = 1e250\n", {}, "bed.toml:13: walls.temperature: 1e+250 makes species small"},
      {"[gravity]\nacceleration = [0, -1e300]\n", {}, "bed.toml:13: gravity.acceleration: |g| = 1e+300 m/s^2 makes a disk falling"},
      {"[walls.bottom]\namplitude = 1e-3\nfrequency = 1e13\n", {},
       "bed.toml:14: walls.bottom.frequency: 1e+13 Hz makes 1e+13 cycles by the end of the run (1 s)"},
      {"[walls]\namplitude = 1e-3\nfrequency = 1e13\n", {}, "bed.toml:14: walls.frequency: 1e+13 Hz makes"},
      // Strokes: 2 (A_bottom + A_top) may take at most half the height, 0.02 m.
      {"[walls.bottom]\namplitude = 6e-3\nfrequency = 5\n[walls.top]\namplitude = 5e-3\nfrequency = 5\n", {},
       "bed.toml:13: walls.bottom.amplitude: expected strokes 2A that leave at least half the box between the bottom and top "
       "walls"},
      {"[walls]\namplitude = 6e-3\nfrequency = 5\n", {}, "bed.toml:13: walls.amplitude: expected strokes 2A"},
      {"[gravity]\nacceleration = [0, nan]\n", {}, "bed.toml:13: gravity.acceleration: expected [gx, gz], two finite numbers"},
      {"[gravity]\nacceleration = -9.81\n", {}, "bed.toml:13: gravity.acceleration: expected [gx, gz], two finite numbers (m/s^2), got a number"},
      {"[gravity]\n", {}, "gravity.acceleration: missing; expected [gx, gz]"},
      {"[gravity]\nacceleration = [0, -9.81]\ng = 1\n", {}, "bed.toml:14: gravity.g: unknown key"},
      // Lines must be between the walls, beyond their stroke.
      {"[[reservoir]]\nz = 0.0\n", {}, "bed.toml:13: reservoir[0].z: expected a height between the walls, beyond their stroke: in (0, 0.04) m, got 0"},
      {"[walls.bottom]\namplitude = 2e-3\nfrequency = 5\n[[reservoir]]\nz = 0.003\n", {},
       "reservoir[0].z: expected a height between the walls, beyond their stroke: in (0.004, 0.04) m, got 0.003"},
  };
  for (const auto& c : cases) {
    const auto m = error_of(bed + c.append, c.overrides);
    EXPECT_NE(m.find(c.expected), std::string::npos) << "got: " << m << "\nexpected: " << c.expected;
  }
  // [walls] in a box without walls.
  std::string periodic = bed;
  periodic.replace(periodic.find("boundary_z = \"walls\"\n"), 21, "");
  const auto m = error_of(periodic + "[walls]\nrestitution = 0.5\n");
  EXPECT_NE(m.find("bed.toml:11: walls: no side of the box has walls"), std::string::npos) << m;
}

TEST(SceneWalls, RenderKeysForWalls) {
  const auto style = parse_scene(bed + "[render]\nwall_color = \"#102030\"\nthermal_wall_color = \"#ff0000\"\nwall_width = 4\n",
                                 "bed.toml")
                         .style;
  EXPECT_EQ(style.wall_color, (granmovie::render::Rgb{0x10, 0x20, 0x30}));
  EXPECT_EQ(style.thermal_wall_color, (granmovie::render::Rgb{255, 0, 0}));
  EXPECT_EQ(style.wall_width, 4.0);
  auto m = error_of(bed + "[render]\nwall_width = -1\n");
  EXPECT_NE(m.find("bed.toml:13: render.wall_width: expected a width (px) in [0, 1024], the image's larger side, got -1"), std::string::npos) << m;
  m = error_of(bed + "[render]\nwall_color = \"grey\"\n");
  EXPECT_NE(m.find("bed.toml:13: render.wall_color: expected a colour \"#rrggbb\", got \"grey\""), std::string::npos) << m;
}

TEST(SceneWalls, ShippedWallScenesAreWhatTheirReadmeSays) {
  using granmovie::scene::load_scene_file;
  const auto nut = load_scene_file("assets/scenes/walls/brazil_nut.toml").physics;
  const auto& floor = wall(nut, WallSide::Bottom);
  ASSERT_TRUE(floor.moving());
  const double omega = 2 * 3.141592653589793 * floor.frequency;
  EXPECT_NEAR(floor.amplitude * omega * omega / -nut.gravity[1], 3.6, 0.05);  // Gamma
  EXPECT_NEAR(floor.offset(0), 0.0, 1e-15);  // starts at its lowest
  ASSERT_TRUE(nut.species[1].region);
  EXPECT_EQ(nut.species[1].count, 1);
  EXPECT_EQ(nut.species[1].radius, 3 * nut.species[0].radius);
  const auto hot = load_scene_file("assets/scenes/walls/thermal_floor.toml").physics;
  EXPECT_TRUE(wall(hot, WallSide::Bottom).thermal());
  EXPECT_FALSE(wall(hot, WallSide::Top).thermal());
  EXPECT_TRUE(hot.has_gravity());
  const auto lines = load_scene_file("assets/scenes/walls/reservoirs_walls.toml").physics;
  EXPECT_EQ(lines.boundary_z, Boundary::Walls);
  EXPECT_EQ(lines.reservoirs.size(), 2u);
  EXPECT_FALSE(lines.has_gravity());
}
