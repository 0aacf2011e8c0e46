// Scene files: the paper's scenes load; every kind of bad input is rejected
// with the file, the line, the key and what was expected.
#include <gtest/gtest.h>

#include <cstdio>

#include <array>
#include <filesystem>
#include <string>

#include "granmovie/scene/scene_file.hpp"

using granmovie::scene::parse_scene;
using granmovie::scene::SceneError;

namespace {

const std::string base = R"(title = "t"
[box]
width = 0.04
height = 0.04
[[species]]
name = "small"
radius = 2.5e-4
count = 100
[[species]]
name = "large"
radius = 5e-4
count = 10
[[reservoir]]
z = 0.0075
temperature = 2
[run]
duration = 1.0
)";

// The message of the SceneError thrown by parsing text (fails the test if none).
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_scene(text, "scene.toml", overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

}  // namespace

TEST(SceneFile, BaseSceneLoadsWithDefaults) {
  const auto file = parse_scene(base, "scene.toml");
  const auto& s = file.physics;
  EXPECT_EQ(s.species.size(), 2u);
  EXPECT_DOUBLE_EQ(s.species_mass(1), 8.0);  // m proportional to a^3
  EXPECT_DOUBLE_EQ(s.restitution, 1.0);
  EXPECT_DOUBLE_EQ(s.collision_band(0), 5e-4);  // default: the largest radius
  EXPECT_EQ(s.reservoirs[0].sign, granmovie::sim::SignMode::Random);
  EXPECT_FALSE(s.frame_interval);
  EXPECT_FALSE(s.profiles);
  ASSERT_EQ(file.style.species_color.size(), 2u);
  EXPECT_EQ(file.style.species_color[1], (granmovie::render::Rgb{200, 200, 200}));
  EXPECT_EQ(file.output.overlay, granmovie::render::Overlay::Time);
}

TEST(SceneFile, EveryShippedSceneLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator("assets/scenes")) {
    if (entry.path().extension() != ".toml") continue;
    EXPECT_NO_THROW(granmovie::scene::load_scene_file(entry.path())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 10);
}

TEST(SceneFile, UnknownKeyNamesFileLineAndKey) {
  const auto m = error_of(base + "[collisions]\nrestitution = 0.9\nrestitucion = 0.9\n");
  EXPECT_NE(m.find("scene.toml:20: collisions.restitucion: unknown key"), std::string::npos) << m;
  EXPECT_NE(m.find("restitution"), std::string::npos) << m;  // lists the known keys
}

TEST(SceneFile, UnknownTable) {
  const auto m = error_of(base + "[colisions]\nrestitution = 0.9\n");
  EXPECT_NE(m.find("scene.toml:18: colisions: unknown key"), std::string::npos) << m;
}

TEST(SceneFile, WrongType) {
  const auto m = error_of(base + "[collisions]\nrestitution = \"high\"\n");
  EXPECT_NE(m.find("scene.toml:19: collisions.restitution: expected a number in [0, 1], got a string"), std::string::npos) << m;
}

TEST(SceneFile, ImpossibleValues) {
  std::string s = base;
  s.replace(s.find("radius = 2.5e-4"), 15, "radius = -1e-4");
  auto m = error_of(s);
  EXPECT_NE(m.find("scene.toml:7: species[0].radius: expected a positive number (m), got -0.0001"), std::string::npos) << m;
  m = error_of(base + "[collisions]\nrestitution = 1.5\n");
  EXPECT_NE(m.find("collisions.restitution: expected a number in [0, 1], got 1.5"), std::string::npos) << m;
  m = error_of(base + "[profiles]\nbins = 0\ninterval = 0.01\n");
  EXPECT_NE(m.find("scene.toml:19: profiles.bins: expected an integer in [1, 100000], got 0"), std::string::npos) << m;
  m = error_of(base + "[frames]\ninterval = 5.0\n");
  EXPECT_NE(m.find("frames.interval: expected a positive time no longer than run.duration (s), got 5"), std::string::npos) << m;
  // A snapshot in the warm-up would have no frame: refused, not skipped.
  s = base;
  s.replace(s.find("duration = 1.0"), 14, "duration = 1.0\nwarmup = 0.5");
  m = error_of(s + "[frames]\ninterval = 0.1\n[output]\nsnapshot = \"s.png\"\nsnapshot_times = [0.7, 0.2]\n");
  EXPECT_NE(m.find("output.snapshot_times: expected a time in [warmup, warmup + duration] = [0.5, 1.5] (s), when frames "
                   "are recorded, got 0.2"),
            std::string::npos)
      << m;
}

TEST(SceneFile, ReservoirOutsideTheBox) {
  std::string s = base;
  s.replace(s.find("z = 0.0075"), 10, "z = 0.05");
  const auto m = error_of(s);
  EXPECT_NE(m.find("scene.toml:14: reservoir[0].z: expected a height in [0, box.height) = [0, 0.04) m, got 0.05"),
            std::string::npos) << m;
}

TEST(SceneFile, DisksLargerThanTheBox) {
  std::string s = base;
  s.replace(s.find("radius = 5e-4"), 13, "radius = 0.015");
  s.replace(s.find("count = 10\n"), 11, "count = 1\n");
  const auto m = error_of(s);
  EXPECT_NE(m.find("scene.toml:3: box.width: expected at least 4 x the largest radius = 0.06 m"), std::string::npos) << m;
}

TEST(SceneFile, MissingRequiredKeysAndTables) {
  std::string s = base;
  s.replace(s.find("count = 100\n"), 12, "");
  auto m = error_of(s);
  EXPECT_NE(m.find("species[0].count: missing; expected a non-negative integer"), std::string::npos) << m;
  s = base.substr(0, base.find("[run]"));
  m = error_of(s);
  EXPECT_NE(m.find("run: missing; expected a table [run]"), std::string::npos) << m;
}

TEST(SceneFile, BadColourAndSign) {
  auto m = error_of(base + "[render]\nbackground = \"white\"\n");
  EXPECT_NE(m.find("scene.toml:19: render.background: expected a colour \"#rrggbb\", got \"white\""), std::string::npos) << m;
  std::string s = base;
  s.insert(s.find("[run]"), "sign = \"up\"\n");
  m = error_of(s);
  EXPECT_NE(m.find("reservoir[0].sign: expected \"random\", \"keep\" or \"reverse\", got \"up\""), std::string::npos) << m;
}

TEST(SceneFile, TomlSyntaxErrorHasALine) {
  const auto m = error_of(base + "[collisions\n");
  EXPECT_EQ(m.rfind("scene.toml:18: ", 0), 0u) << m;
}

TEST(SceneFile, DuplicateNamesAndLines) {
  std::string s = base;
  s.replace(s.find("name = \"large\""), 14, "name = \"small\"");
  EXPECT_NE(error_of(s).find("species[1].name: expected a unique, non-empty name"), std::string::npos);
  const auto m = error_of(base + "[[reservoir]]\nz = 0.0075\n");
  EXPECT_NE(m.find("reservoir[1].z: expected distinct heights"), std::string::npos) << m;
}

TEST(SceneFile, OverridesApplyAndAreValidated) {
  auto s = parse_scene(base, "scene.toml",
                       {"collisions.restitution=0.9", "species.large.count=20", "reservoir.0.temperature=9",
                        "frames.interval=0.01", "output.movie=clip.mp4", "title=\"Override\""});
  EXPECT_DOUBLE_EQ(s.physics.restitution, 0.9);
  EXPECT_EQ(s.physics.species[1].count, 20);
  EXPECT_DOUBLE_EQ(s.physics.reservoirs[0].temperature, 9.0);
  EXPECT_DOUBLE_EQ(*s.physics.frame_interval, 0.01);
  EXPECT_EQ(s.output.movie, "clip.mp4");
  EXPECT_EQ(s.title, "Override");
  // The stored text carries the overrides and parses back to the same scene.
  const auto again = parse_scene(s.text, "stored");
  EXPECT_DOUBLE_EQ(again.physics.restitution, 0.9);
  EXPECT_EQ(again.physics.species[1].count, 20);

  auto m = error_of(base, {"collisions.restitution=2"});
  EXPECT_NE(m.find("--set collisions.restitution=2: collisions.restitution: expected a number in [0, 1], got 2"),
            std::string::npos) << m;
  m = error_of(base, {"species.huge.count=3"});
  EXPECT_NE(m.find("--set species.huge.count=3: no species \"huge\""), std::string::npos) << m;
  m = error_of(base, {"restitution"});
  EXPECT_NE(m.find("--set restitution: expected table.key=value"), std::string::npos) << m;
  m = error_of(base, {"collisions.restitucion=0.5"});
  EXPECT_NE(m.find("collisions.restitucion: unknown key"), std::string::npos) << m;
}

TEST(SceneFile, StoredTextWritesFloatsAsPeopleDoAndGivesThemBackExactly) {
  auto s = parse_scene(base, "scene.toml", {"collisions.restitution=0.3", "run.duration=0.1"});
  EXPECT_NE(s.text.find("restitution = 0.3\n"), std::string::npos) << s.text;
  EXPECT_EQ(s.text.find("0.2999999"), std::string::npos) << s.text;
  // A value that needs 17 digits keeps them all: the text gives back every bit.
  const double third = 1.0 / 3.0;
  char digits[32];
  std::snprintf(digits, sizeof digits, "%.17g", third);
  s = parse_scene(base, "scene.toml", {std::string("run.duration=") + digits});
  EXPECT_EQ(parse_scene(s.text, "stored").physics.duration, third);
}

TEST(SceneFile, MissingFile) {
  try {
    granmovie::scene::load_scene_file("no/such/scene.toml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "no/such/scene.toml: cannot open the scene file: No such file or directory");
  }
}

TEST(SceneFile, LookKeysAreReadAndBadOnesNamed) {
  const auto file = parse_scene(base + "[render]\ncolor_by = \"cluster\"\ncolormap = \"magma\"\nrange = [1, 50]\n"
                                       "cluster_gap = 1e-4\nregion = [0.03, 0.0, 0.01, 0.02]\n"
                                       "[output]\nlayout = \"frame+profiles\"\noverlay_position = \"top-right\"\noverlay_opacity = 0.5\n",
                                "scene.toml");
  EXPECT_EQ(file.style.color_by, granmovie::render::ColorBy::Cluster);
  EXPECT_EQ(file.style.colormap, granmovie::render::Colormap::Magma);
  EXPECT_EQ(*file.style.range, (std::array<double, 2>{1, 50}));
  EXPECT_EQ(*file.style.cluster_gap, 1e-4);
  EXPECT_EQ(*file.style.region, (std::array<double, 4>{0.03, 0.0, 0.01, 0.02}));
  EXPECT_EQ(file.style.layout, granmovie::render::Layout::FrameAndProfiles);
  EXPECT_EQ(file.style.overlay_position, granmovie::render::OverlayPosition::TopRight);
  EXPECT_EQ(file.style.overlay_opacity, 0.5);
  // Line 19 is the key's own line in each.
  auto m = error_of(base + "[render]\ncolor_by = \"density\"\n");
  EXPECT_NE(m.find("scene.toml:19: render.color_by: expected \"species\", \"speed\", \"kinetic_energy\", "
                   "\"local_area_fraction\", \"cluster\", \"angular_velocity\" or \"rotational_energy\", got \"density\""), std::string::npos) << m;
  m = error_of(base + "[render]\ncolormap = \"jet\"\n");
  EXPECT_NE(m.find("scene.toml:19: render.colormap: expected \"viridis\", \"magma\", \"cividis\", \"gray\" or \"RdBu\", got \"jet\""),
            std::string::npos) << m;
  m = error_of(base + "[render]\nrange = [2, 1]\n");
  EXPECT_NE(m.find("scene.toml:19: render.range: expected [lo, hi], two numbers with lo < hi"), std::string::npos) << m;
  EXPECT_NE(m.find("got [2, 1] (inverted)"), std::string::npos) << m;
  m = error_of(base + "[render]\nregion = [0, 0, 0.05, 0.01]\n");
  EXPECT_NE(m.find("scene.toml:19: render.region: expected [x0, z0, x1, z1] (m)"), std::string::npos) << m;
  EXPECT_NE(m.find("got [0, 0, 0.05, 0.01] (outside the box and its images beside it)"), std::string::npos) << m;
  m = error_of(base + "[render]\nregion = [0, 0, 0.01, 0.01]\ntile = [2, 2]\n");
  EXPECT_NE(m.find("scene.toml:20: render.tile: expected no tiling with a region"), std::string::npos) << m;
  m = error_of(base + "[render]\ncluster_gap = 0\n");
  EXPECT_NE(m.find("scene.toml:19: render.cluster_gap: expected a positive distance (m)"), std::string::npos) << m;
  EXPECT_NE(m.find("got 0"), std::string::npos) << m;
  m = error_of(base + "[render]\nneighbourhood = 0.5\n");
  EXPECT_NE(m.find("scene.toml:19: render.neighbourhood: expected a positive distance below half the box's smaller side, 0.02 m, got 0.5"),
            std::string::npos) << m;
  m = error_of(base + "[render]\ncolor_by = \"speed\"\ncolor_scale = \"log\"\nrange = [0, 1]\n");
  EXPECT_NE(m.find("render.range: expected lo > 0 on a logarithmic color_scale, got 0"), std::string::npos) << m;
  m = error_of(base + "[output]\nlayout = \"profiles\"\n");
  EXPECT_NE(m.find("scene.toml:19: output.layout: expected \"frame\" or \"frame+profiles\", got \"profiles\""), std::string::npos) << m;
  m = error_of(base + "[output]\noverlay_opacity = 1.5\n");
  EXPECT_NE(m.find("scene.toml:19: output.overlay_opacity: expected a number in [0, 1]"), std::string::npos) << m;
  m = error_of(base + "[output]\ntune = \"cartoon\"\n");
  EXPECT_NE(m.find("scene.toml:19: output.tune: expected"), std::string::npos) << m;
  // On the command line too.
  m = error_of(base, {"render.colormap=\"jet\""});
  EXPECT_NE(m.find("render.colormap: expected \"viridis\""), std::string::npos) << m;
}
