// The look a stored run may change (granmovie/scene/look_overrides.hpp): the
// one rule of granmovie render, movie, figure and regress and of the Python
// module; and the style of a scene's movie frames.
#include <gtest/gtest.h>

#include "granmovie/scene/look_overrides.hpp"

using namespace granmovie;
using scene::LookUse;

TEST(LookOverrides, LooksPassForEveryUse) {
  for (const LookUse use : {LookUse::Render, LookUse::Figure, LookUse::Movie})
    EXPECT_FALSE(scene::look_override_problem({"render.color_by=speed", "species.small.color=#ff0000", "output.layout=tile"}, use));
  EXPECT_FALSE(scene::look_override_problem({"render.width=640", "title=x"}, LookUse::Render));
  EXPECT_FALSE(scene::look_override_problem({"output.overlay=time", "output.overlay_opacity=0.5"}, LookUse::Movie));
}

TEST(LookOverrides, PhysicsIsRefusedAndNamed) {
  for (const LookUse use : {LookUse::Render, LookUse::Figure, LookUse::Movie}) {
    const auto problem = scene::look_override_problem({"render.color_by=speed", "collisions.restitution=0.5"}, use);
    ASSERT_TRUE(problem);
    EXPECT_EQ(problem->override_text, "collisions.restitution=0.5");
    EXPECT_TRUE(problem->not_a_look);
    EXPECT_NE(problem->why.find("only the look can change here"), std::string::npos);
    // The caption is among the looks a movie lists, and only a movie's.
    EXPECT_EQ(problem->why.find("output.overlay") != std::string::npos, use == LookUse::Movie);
  }
  // "species.color" is not a species' colour: a key under species. that ends in .color.
  EXPECT_TRUE(scene::look_override_problem({"species.small.radius=1"}, LookUse::Render));
}

TEST(LookOverrides, CaptionOnMoviesOnlyAndFigureSizeFromItsOptions) {
  const auto caption = scene::look_override_problem({"output.overlay=both"}, LookUse::Render);
  ASSERT_TRUE(caption);
  EXPECT_FALSE(caption->not_a_look);
  EXPECT_NE(caption->why.find("movie frames only"), std::string::npos);
  for (const char* key : {"render.width=100", "render.height=100", "title=t"}) {
    const auto problem = scene::look_override_problem({key}, LookUse::Figure);
    ASSERT_TRUE(problem) << key;
    EXPECT_NE(problem->why.find("--size"), std::string::npos);
    EXPECT_FALSE(scene::look_override_problem({key}, LookUse::Movie)) << key;
  }
}

TEST(LookOverrides, MovieStyleCarriesTheCaptionAndTitle) {
  scene::SceneFile file;
  file.title = "a gas";
  file.style.width = 320;
  file.output.overlay = render::Overlay::Both;
  const render::RenderStyle style = scene::movie_style(file);
  EXPECT_EQ(style.title, "a gas");
  EXPECT_EQ(style.overlay, render::Overlay::Both);
  EXPECT_EQ(style.width, 320);
}
