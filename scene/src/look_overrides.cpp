#include "granmovie/scene/look_overrides.hpp"

namespace granmovie::scene {

std::optional<LookOverrideProblem> look_override_problem(const std::vector<std::string>& overrides, LookUse use) {
  const bool movie = use == LookUse::Movie;
  for (const auto& o : overrides) {
    const std::string key = o.substr(0, o.find('='));
    const bool caption = key == "output.overlay" || key == "output.overlay_position" || key == "output.overlay_opacity";
    const bool look = key.rfind("render.", 0) == 0 || key == "title" || key == "output.layout" || caption ||
                      (key.rfind("species.", 0) == 0 && key.size() > 6 && key.substr(key.size() - 6) == ".color");
    if (!look)
      return LookOverrideProblem{o, "only the look can change here (render.*, species.NAME.color, title, " +
                                        std::string(movie ? "output.overlay, output.overlay_position, output.overlay_opacity, " : "") +
                                        "output.layout)",
                                 true};
    if (caption && !movie)
      return LookOverrideProblem{o, "the caption (output.overlay*) is drawn on movie frames only (granmovie "
                                    "movie); a PNG keeps the time and title in its metadata"};
    if (use == LookUse::Figure && (key == "render.width" || key == "render.height" || key == "title"))
      return LookOverrideProblem{o, "a figure's panels are --size wide (their height follows the box) and "
                                    "labelled by --labels; " + key + " has no part in them"};
  }
  return std::nullopt;
}

render::RenderStyle movie_style(const SceneFile& file) {
  render::RenderStyle style = file.style;
  style.overlay = file.output.overlay;
  style.title = file.title;
  return style;
}

}  // namespace granmovie::scene
