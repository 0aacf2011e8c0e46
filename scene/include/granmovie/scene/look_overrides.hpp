#pragma once
// What may change in a scene whose physics is fixed (a stored run, a frame
// drawn again): the --set keys of its look, and the style its movie frames
// are drawn in. The one rule of the program's render, movie and figure
// commands and of the Python module.

#include <optional>
#include <string>
#include <vector>

#include "granmovie/render/renderer.hpp"
#include "granmovie/scene/scene_file.hpp"

namespace granmovie::scene {

// What the look is drawn for: one picture, a panel of a figure (its size
// and labels are the figure's), or movie frames (which alone carry a caption).
enum class LookUse { Render, Figure, Movie };

// The first override ("key=value") that is refused for that use, and why (a
// sentence for after "OVERRIDE: "; not_a_look when it would change more than
// the look, where the caller says where the physics comes from); nothing
// when every override is a look:
// render.*, species.NAME.color, title, output.layout, and for a movie the
// caption (output.overlay, output.overlay_position, output.overlay_opacity).
struct LookOverrideProblem {
  std::string override_text;
  std::string why;
  bool not_a_look = false;
};
std::optional<LookOverrideProblem> look_override_problem(const std::vector<std::string>& overrides, LookUse use);

// The look of a scene's movie frames: its style with the simulated time
// and/or title of [output] overlay, as `granmovie run` and `movie` draw them.
render::RenderStyle movie_style(const SceneFile& file);

}  // namespace granmovie::scene
