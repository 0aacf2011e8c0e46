// Rough disks in scene files: [collisions] tangential_restitution and
// friction, [[species]] inertia, [initial] rotational_temperature, [walls]
// tangential_restitution; every refusal names the file, the line and the key.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "granmovie/scene/scene_file.hpp"

using granmovie::scene::parse_scene;
using granmovie::scene::SceneError;

namespace {

// Line numbers: [collisions] starts at line 9, its keys at line 10.
const std::string gas = R"(title = "rough gas"
[box]
width = 0.02
height = 0.02
[[species]]
name = "disk"
radius = 5e-4
count = 50
[collisions]
restitution = 0.9
)";
const std::string tail = R"([run]
duration = 1.0
)";

std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "rough.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

}  // namespace

TEST(SceneRotation, SmoothByDefault) {
  const auto s = parse_scene(gas + tail, "rough.toml").physics;
  EXPECT_EQ(s.tangential_restitution, -1.0);
  EXPECT_FALSE(s.friction);
  EXPECT_EQ(s.species[0].inertia, 0.5);
  EXPECT_FALSE(s.initial_rotational_temperature);
  EXPECT_FALSE(s.has_rotation());
}

TEST(SceneRotation, ReadsTheKeys) {
  std::string text = gas + "tangential_restitution = 0.4\nfriction = 0.3\n" + tail +
                     "[initial]\nrotational_temperature = 0.0\n";
  text.replace(text.find("count = 50\n"), 11, "count = 50\ninertia = 0.4\n");
  const auto s = parse_scene(text, "rough.toml").physics;
  EXPECT_EQ(s.tangential_restitution, 0.4);
  EXPECT_EQ(s.friction, 0.3);
  EXPECT_EQ(s.species[0].inertia, 0.4);
  EXPECT_EQ(s.initial_rotational_temperature, 0.0);
  EXPECT_TRUE(s.has_rotation());
}

TEST(SceneRotation, RefusesValuesOutsideTheirRanges) {
  EXPECT_EQ(error_of(gas + "tangential_restitution = 1.5\n" + tail),
            "rough.toml:11: collisions.tangential_restitution: expected a number in [-1, 1] (-1: smooth disks, 1: "
            "perfectly rough), got 1.5");
  EXPECT_NE(error_of(gas + "tangential_restitution = -1.01\n" + tail).find("rough.toml:11: collisions.tangential_restitution:"),
            std::string::npos);
  EXPECT_EQ(error_of(gas + "tangential_restitution = 0.5\nfriction = -0.1\n" + tail),
            "rough.toml:12: collisions.friction: expected a non-negative Coulomb coefficient, got -0.1");
  for (const char* q : {"0", "-0.5", "1.5"}) {
    std::string text = gas + tail;
    text.replace(text.find("count = 50\n"), 11, std::string("count = 50\ninertia = ") + q + "\n");
    EXPECT_NE(error_of(text).find("rough.toml:9: species[0].inertia: expected a number in (0, 1]"), std::string::npos)
        << q;
  }
  EXPECT_NE(error_of(gas + tail + "[initial]\nrotational_temperature = -1\n")
                .find("rough.toml:14: initial.rotational_temperature: expected a non-negative temperature"),
            std::string::npos);
}

TEST(SceneRotation, RefusesFrictionOnSmoothDisks) {
  const std::string message = error_of(gas + "friction = 0.3\n" + tail);
  EXPECT_NE(message.find("rough.toml:11: collisions.friction: friction limits the tangential impulse of rough disks"),
            std::string::npos)
      << message;
}

TEST(SceneRotation, WallKeys) {
  std::string walled = gas + tail + "[walls]\ntangential_restitution = 0.8\n";
  walled.replace(walled.find("height = 0.02\n"), 14, "height = 0.02\nboundary_z = \"walls\"\n");
  const auto s = parse_scene(walled, "rough.toml").physics;
  EXPECT_EQ(s.walls[0]->tangential_restitution, 0.8);
  EXPECT_TRUE(s.has_rotation());  // rough walls alone make the disks spin
  // Friction serves rough walls even when the pairs are smooth.
  std::string walled_friction = walled;
  walled_friction.replace(walled_friction.find("restitution = 0.9\n"), 18, "restitution = 0.9\nfriction = 0.2\n");
  EXPECT_EQ(parse_scene(walled_friction, "rough.toml").physics.friction, 0.2);
  // Out of range, and on a thermal wall (which draws its velocities).
  std::string bad = walled;
  bad.replace(bad.find("tangential_restitution = 0.8"), 28, "tangential_restitution = 2");
  EXPECT_NE(error_of(bad).find("rough.toml:15: walls.tangential_restitution: expected a number in [-1, 1]"),
            std::string::npos)
      << error_of(bad);
  std::string thermal = walled + "temperature = 1.0\n";
  EXPECT_NE(error_of(thermal).find("rough.toml:15: walls.tangential_restitution: a thermal wall"), std::string::npos)
      << error_of(thermal);
}
