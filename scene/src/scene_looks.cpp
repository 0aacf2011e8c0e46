// The looks and the files of a scene: [render] (validated against the
// renderer's own lists and limits) and [output] (file names, movie options).
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "scene_tables.hpp"

namespace granmovie::scene {
namespace {

using sim::Scene;

// A string key whose value is one of `names` (render's own lists).
template <class Enum>
std::optional<Enum> read_choice(TableReader& r, const char* key, const std::vector<std::string>& names) {
  const auto text = r.string(key, render::quoted_list(names));
  if (!text) return std::nullopt;
  const auto parsed = render::parse_choice<Enum>(*text, names);
  if (!parsed) r.fail_at(r.node(key), key, "expected " + render::quoted_list(names) + ", got \"" + *text + "\"");
  return parsed;
}

std::string joined(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace

void read_render(TableReader& top, const Scene& scene, render::RenderStyle& style, const std::string& source) {
  const toml::table* t = top.table("render");
  if (!t) return;
  TableReader r(*t, "render", source);
  const std::string size = "an integer number of pixels in [1, " + std::to_string(render::max_image_side) + "]";
  auto size_ok = [](std::int64_t v) { return v >= 1 && v <= render::max_image_side; };
  style.width = static_cast<int>(r.integer("width", size, size_ok).value_or(style.width));
  style.height = static_cast<int>(r.integer("height", size, size_ok).value_or(style.height));
  style.background = r.color("background").value_or(style.background);
  style.reservoir_color = r.color("reservoir_color").value_or(style.reservoir_color);
  // Lines no wider than the image's larger side: a wider one draws nothing
  // more, and 1e9 px asked the renderer for a billion bands.
  const int side = std::max(style.width, style.height);
  const std::string line_width = "a width (px) in [0, " + std::to_string(side) + "], the image's larger side";
  const auto fits = [side](double v) { return v >= 0 && v <= side; };
  style.reservoir_width = r.number_or("reservoir_width", style.reservoir_width, line_width, fits);
  style.wall_color = r.color("wall_color").value_or(style.wall_color);
  style.thermal_wall_color = r.color("thermal_wall_color").value_or(style.thermal_wall_color);
  style.wall_width = r.number_or("wall_width", style.wall_width, line_width, fits);
  style.outline = r.color("outline");
  style.outline_width = r.number_or("outline_width", style.outline_width, line_width, fits);
  style.antialias = r.boolean("antialias").value_or(style.antialias);
  style.orientation_marks = r.boolean("orientation_marks").value_or(style.orientation_marks);

  // Colour by a property.
  style.color_by = read_choice<render::ColorBy>(r, "color_by", render::color_by_names()).value_or(style.color_by);
  if ((style.color_by == render::ColorBy::AngularVelocity || style.color_by == render::ColorBy::RotationalEnergy) &&
      !scene.has_rotation())
    r.fail_at(r.node("color_by"), "color_by",
              "the disks are smooth and do not spin (collisions.tangential_restitution = -1): expected another "
              "quantity, or rough disks");
  // A signed angular velocity takes a diverging map unless one is named.
  style.colormap = read_choice<render::Colormap>(r, "colormap", render::colormap_names())
                       .value_or(style.color_by == render::ColorBy::AngularVelocity ? render::Colormap::RdBu : style.colormap);
  style.scale = read_choice<render::ColorScale>(r, "color_scale", render::color_scale_names());
  style.cluster_colors =
      read_choice<render::ClusterColors>(r, "cluster_colors", render::cluster_colors_names()).value_or(style.cluster_colors);
  const std::string range = "[lo, hi], two numbers with lo < hi (in the unit of color_by's quantity)";
  if (const auto v = read_numbers(r, "range", 2, range)) {
    if (!((*v)[0] < (*v)[1]))
      r.fail_at(r.node("range"), "range", "expected " + range + ", got [" + format_number((*v)[0]) + ", " + format_number((*v)[1]) + "]" +
                                              ((*v)[0] > (*v)[1] ? " (inverted)" : " (empty)"));
    style.range = std::array<double, 2>{(*v)[0], (*v)[1]};
  }
  if (style.color_scale() == render::ColorScale::Log && style.range && !((*style.range)[0] > 0))
    r.fail_at(r.node("range"), "range", "expected lo > 0 on a logarithmic color_scale, got " + format_number((*style.range)[0]));
  style.colorbar = r.boolean("colorbar");
  if (style.colorbar.value_or(false) && style.by_label())
    r.fail_at(r.node("colorbar"), "colorbar",
              "cluster_colors = \"label\" colours clusters by label, which no colour bar can show: expected false or no key");
  const double half_side = 0.5 * std::min(scene.width, scene.height);
  const std::string neighbourhood = "a positive distance below half the box's smaller side, " + format_number(half_side) + " m";
  style.neighbourhood = r.number("neighbourhood", neighbourhood, [&](double v) { return v > 0 && v < half_side; });
  const double reach_left = half_side - 2 * scene.largest_radius();
  const std::string gap = "a positive distance (m) below half the box's smaller side less two largest radii, " +
                          format_number(reach_left) + " m";
  style.cluster_gap = r.number("cluster_gap", gap, [&](double v) { return v > 0 && v < reach_left; });

  // What is drawn: a region of the periodic plane, or tiled images of the box.
  const std::string region = "[x0, z0, x1, z1] (m), each x in [-box.width, box.width] and z in [-box.height, box.height], "
                             "spanning more than nothing and at most the box (x1 < x0 crosses the edge)";
  if (const auto v = read_numbers(r, "region", 4, region)) {
    const auto extent = [](double a, double b, double period) { return b > a ? b - a : b + period - a; };
    const bool inside = std::abs((*v)[0]) <= scene.width && std::abs((*v)[2]) <= scene.width &&
                        std::abs((*v)[1]) <= scene.height && std::abs((*v)[3]) <= scene.height;
    const double ex = extent((*v)[0], (*v)[2], scene.width), ez = extent((*v)[1], (*v)[3], scene.height);
    std::string got = "[";
    for (std::size_t k = 0; k < 4; ++k) got += (k ? ", " : "") + format_number((*v)[k]);
    got += "]";
    if (!inside) r.fail_at(r.node("region"), "region", "expected " + region + ", got " + got + " (outside the box and its images beside it)");
    if ((*v)[0] == (*v)[2] || (*v)[1] == (*v)[3])
      r.fail_at(r.node("region"), "region", "expected " + region + ", got " + got + " (empty)");
    if (ex > scene.width || ez > scene.height)
      r.fail_at(r.node("region"), "region", "expected " + region + ", got " + got + " (larger than the box: use tile)");
    style.region = std::array<double, 4>{(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
  }
  if (const toml::node* n = r.node("tile")) {
    const toml::array* a = n->as_array();
    const std::string tile = "[nx, nz], two integers in [1, 16]";
    if (!a || a->size() != 2) r.fail_at(n, "tile", "expected " + tile + ", got " + type_name(*n));
    for (std::size_t k = 0; k < 2; ++k) {
      const auto* i = a->get(k)->as_integer();
      if (!i || i->get() < 1 || i->get() > 16)
        r.fail_at(a->get(k), "tile", "expected " + tile + ", got " + toml_value_text(*a->get(k)));
      style.tile[k] = static_cast<int>(i->get());
    }
    if (style.region && (style.tile[0] > 1 || style.tile[1] > 1))
      r.fail_at(n, "tile", "expected no tiling with a region (a region is at most the box; tile draws images of the whole box)");
  }
  style.panel = read_choice<render::Panel>(r, "panel", render::panel_names()).value_or(style.panel);
  style.profile_bins = static_cast<int>(
      r.integer("profile_bins", "an integer in [1, 1000]", [](std::int64_t v) { return v >= 1 && v <= 1000; }).value_or(style.profile_bins));
  if (const auto unit = r.string("panel_temperature", "\"T\" or \"tau\"")) {
    if (*unit != "T" && *unit != "tau")
      r.fail_at(r.node("panel_temperature"), "panel_temperature", "expected \"T\" or \"tau\", got \"" + *unit + "\"");
    if (*unit == "tau") {
      if (scene.reservoirs.empty())
        r.fail_at(r.node("panel_temperature"), "panel_temperature",
                  "\"tau\" is T over the coldest reservoir's temperature, and the scene has no [[reservoir]]");
      double coldest = scene.reservoirs.front().temperature;
      for (const auto& line : scene.reservoirs) coldest = std::min(coldest, line.temperature);
      style.panel_temperature_unit = coldest;
    }
  }
  style.panel_mean_from = r.number("panel_mean_from", "a time (s) >= 0", [](double v) { return v >= 0; }).value_or(0.0);
  r.finish({"width", "height", "background", "reservoir_color", "reservoir_width", "wall_color", "thermal_wall_color",
            "wall_width", "outline", "outline_width",
            "antialias", "color_by", "colormap", "color_scale", "range", "colorbar", "neighbourhood", "cluster_gap",
            "cluster_colors", "region", "tile", "panel", "profile_bins", "orientation_marks", "panel_temperature",
            "panel_mean_from"});
}

void read_output(TableReader& top, const Scene& scene, OutputSpec& out, render::RenderStyle& style, const std::string& source) {
  const toml::table* t = top.table("output");
  if (!t) return;
  TableReader r(*t, "output", source);
  out.hdf5 = r.string("hdf5", "a file name").value_or(out.hdf5);
  out.snapshot = r.string("snapshot", "a file name").value_or("");
  if (const toml::node* n = r.node("snapshot_times")) {
    const toml::array* a = n->as_array();
    if (!a) r.fail_at(n, "snapshot_times", "expected an array of times (s), got " + type_name(*n));
    // Frames are recorded after the warm-up only: a time in it has no frame.
    const std::string recorded = "a time in [warmup, warmup + duration] = [" + format_number(scene.warmup) + ", " +
                                 format_number(scene.end_time()) + "] (s), when frames are recorded";
    for (const toml::node& e : *a)
      out.snapshot_times.push_back(r.number_of(e, "snapshot_times", recorded, [&](double v) {
        return v >= scene.warmup && v <= scene.end_time();
      }));
  }
  out.movie = r.string("movie", "a file name").value_or("");
  auto& movie = out.movie_options;
  // The frame rate the chosen container can hold (a GIF's delays are whole
  // hundredths of a second), checked before the run simulates anything.
  const auto container = render::movie_container_of(out.movie);
  const std::string fps = "a frame rate in (0, " + format_number(container.max_fps) + "]" +
                          (out.movie.empty() ? std::string() : " for " + container.name);
  movie.fps = r.number_or("fps", movie.fps, fps, [&](double v) { return v > 0 && v <= container.max_fps; });
  const std::string crf = "an integer in [0, " + std::to_string(render::max_crf) + "]";
  movie.crf = static_cast<int>(
      r.integer("crf", crf, [](std::int64_t v) { return v >= 0 && v <= render::max_crf; }).value_or(movie.crf));
  const auto& presets = render::movie_presets();
  if (auto preset = r.string("preset", "a libx264 preset")) {
    if (std::find(presets.begin(), presets.end(), *preset) == presets.end())
      r.fail_at(r.node("preset"), "preset", "expected a libx264 preset (" + joined(presets) + "), got \"" + *preset + "\"");
    movie.preset = *preset;
  }
  if (const auto tune = read_choice<std::size_t>(r, "tune", render::movie_tunes())) movie.tune = render::movie_tunes()[*tune];
  if (auto overlay = r.string("overlay", render::overlay_names)) {
    const auto parsed = render::parse_overlay(*overlay);
    if (!parsed)
      r.fail_at(r.node("overlay"), "overlay", std::string("expected ") + render::overlay_names + ", got \"" + *overlay + "\"");
    out.overlay = *parsed;
  }
  style.overlay_position = read_choice<render::OverlayPosition>(r, "overlay_position", render::overlay_position_names())
                               .value_or(style.overlay_position);
  style.overlay_opacity = r.number_or("overlay_opacity", style.overlay_opacity, "a number in [0, 1] (0 transparent, 1 opaque)",
                                      [](double v) { return v >= 0 && v <= 1; });
  style.layout = read_choice<render::Layout>(r, "layout", render::layout_names()).value_or(style.layout);
  out.checkpoint_interval = r.number_or("checkpoint_interval", out.checkpoint_interval,
                                        "a non-negative wall time (s; 0: checkpoints only when stopped)", non_negative);
  // Every file is written in the output folder: a plain name, never a path.
  for (const auto& [key, name] : {std::pair{"hdf5", out.hdf5}, std::pair{"movie", out.movie}, std::pair{"snapshot", out.snapshot}}) {
    if (std::string(key) == "hdf5" && name.empty()) r.fail_at(r.node(key), key, "expected a file name, got an empty string");
    if (name.find('/') != std::string::npos || name == "." || name == ".." || name.find('\0') != std::string::npos)
      r.fail_at(r.node(key), key, std::string("expected a plain file name (written in the output folder), got \"") + name + "\"");
  }
  if (!out.movie.empty()) {
    std::string ext = std::filesystem::path(out.movie).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const auto& containers = render::movie_containers();
    if (std::find(containers.begin(), containers.end(), ext) == containers.end())
      r.fail_at(r.node("movie"), "movie", "expected a name ending in " + joined(containers) + ", got \"" + out.movie + "\"");
  }
  r.finish({"hdf5", "snapshot", "snapshot_times", "movie", "fps", "crf", "preset", "tune", "overlay", "overlay_position",
            "overlay_opacity", "layout", "checkpoint_interval"});
}

}  // namespace granmovie::scene
