#include "granmovie/scene/scene_file.hpp"
#include "granmovie/scene/text_file.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <limits>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "toml_reader.hpp"

namespace granmovie::scene {
namespace {

using sim::Scene;
using render::Rgb;

const auto positive = [](double v) { return v > 0; };
const auto non_negative = [](double v) { return v >= 0; };

void read_box(TableReader& top, Scene& scene, const std::string& source) {
  const toml::table* box = top.table("box");
  if (!box) top.fail_at(nullptr, "box", "missing; expected a table [box] with width and height (m)");
  TableReader r(*box, "box", source);
  r.require("width", "a positive number (m)");
  r.require("height", "a positive number (m)");
  scene.width = *r.number("width", "a positive number (m)", positive);
  scene.height = *r.number("height", "a positive number (m)", positive);
  r.finish({"width", "height"});
}

void read_species(TableReader& top, Scene& scene, render::RenderStyle& style, const std::string& source) {
  const toml::array* list = top.array_of_tables("species");
  if (!list || list->empty())
    top.fail_at(top.node("species"), "species", "missing; expected at least one [[species]] with radius and count");
  std::set<std::string> names;
  for (std::size_t k = 0; k < list->size(); ++k) {
    const toml::table& t = *list->get(k)->as_table();
    TableReader r(t, "species[" + std::to_string(k) + "]", source);
    sim::SpeciesSpec s;
    s.name = r.string("name", "a string").value_or("species" + std::to_string(k));
    if (s.name.empty() || !names.insert(s.name).second)
      r.fail_at(r.node("name"), "name", "expected a unique, non-empty name, got \"" + s.name + "\"");
    r.require("radius", "a positive number (m)");
    s.radius = *r.number("radius", "a positive number (m)", positive);
    r.require("count", "a non-negative integer");
    s.count = *r.integer("count", "a non-negative integer below 2^31", [](std::int64_t v) { return v >= 0 && v < (1LL << 31); });
    s.mass = r.number("mass", "a positive number (mass units)", positive);
    style.species_color.push_back(r.color("color").value_or(render::RenderStyle::default_species_color(k)));
    style.species_name.push_back(s.name);
    r.finish({"name", "radius", "count", "mass", "color"});
    scene.species.push_back(s);
  }
  const auto total = scene.particle_count();
  if (total < 1) top.fail_at(top.node("species"), "species", "expected at least one particle in all, got 0");
  if (total >= (1LL << 31)) top.fail_at(top.node("species"), "species", "expected fewer than 2^31 particles in all");
}

void read_collisions(TableReader& top, Scene& scene, const std::string& source) {
  const toml::table* t = top.table("collisions");
  if (!t) return;
  TableReader r(*t, "collisions", source);
  scene.restitution = r.number_or("restitution", 1.0, "a number in [0, 1]", [](double v) { return v >= 0 && v <= 1; });
  scene.mass_exponent = r.number_or("mass_exponent", 3.0, "a number in [0, 10]", [](double v) { return v >= 0 && v <= 10; });
  scene.tc = r.number_or("tc", 0.0, "a non-negative time (s)", non_negative);
  r.finish({"restitution", "mass_exponent", "tc"});
}

void read_reservoirs(TableReader& top, Scene& scene, const std::string& source) {
  const toml::array* list = top.array_of_tables("reservoir");
  if (!list) return;
  for (std::size_t j = 0; j < list->size(); ++j) {
    TableReader r(*list->get(j)->as_table(), "reservoir[" + std::to_string(j) + "]", source);
    sim::ReservoirSpec res;
    const std::string in_box = "a height in [0, box.height) = [0, " + format_number(scene.height) + ") m";
    r.require("z", in_box);
    res.z = *r.number("z", in_box, [&](double v) { return v >= 0 && v < scene.height; });
    res.temperature = r.number_or("temperature", 1.0, "a positive temperature", positive);
    if (auto sign = r.string("sign", "\"random\", \"keep\" or \"reverse\"")) {
      if (*sign == "random") res.sign = sim::SignMode::Random;
      else if (*sign == "keep") res.sign = sim::SignMode::Keep;
      else if (*sign == "reverse") res.sign = sim::SignMode::Reverse;
      else r.fail_at(r.node("sign"), "sign", "expected \"random\", \"keep\" or \"reverse\", got \"" + *sign + "\"");
    }
    const std::string band = "a non-negative distance below half the box height (m)";
    res.collision_band = r.number("collision_band", band, [&](double v) { return v >= 0 && v < 0.5 * scene.height; });
    r.finish({"z", "temperature", "sign", "collision_band"});
    for (const auto& other : scene.reservoirs)
      if (other.z == res.z) r.fail_at(r.node("z"), "z", "expected distinct heights; another reservoir is at " + format_number(res.z));
    scene.reservoirs.push_back(res);
  }
}

void read_run(TableReader& top, Scene& scene, const std::string& source) {
  if (const toml::table* t = top.table("initial")) {
    TableReader r(*t, "initial", source);
    scene.seed = static_cast<std::uint64_t>(r.integer("seed", "a non-negative integer", [](std::int64_t v) { return v >= 0; }).value_or(1));
    scene.initial_temperature = r.number_or("temperature", 1.0, "a positive temperature", positive);
    r.finish({"seed", "temperature"});
  }
  const toml::table* t = top.table("run");
  if (!t) top.fail_at(nullptr, "run", "missing; expected a table [run] with duration (s)");
  TableReader r(*t, "run", source);
  scene.warmup = r.number_or("warmup", 0.0, "a non-negative time (s)", non_negative);
  r.require("duration", "a positive time (s)");
  scene.duration = *r.number("duration", "a positive time (s)", positive);
  r.finish({"warmup", "duration"});
}

void read_sampling(TableReader& top, Scene& scene, const std::string& source) {
  const std::string interval = "a positive time no longer than run.duration (s)";
  auto interval_ok = [&](double v) { return v > 0 && v <= scene.duration; };
  if (const toml::table* t = top.table("frames")) {
    TableReader r(*t, "frames", source);
    r.require("interval", interval);
    scene.frame_interval = r.number("interval", interval, interval_ok);
    r.finish({"interval"});
  }
  if (const toml::table* t = top.table("profiles")) {
    TableReader r(*t, "profiles", source);
    sim::ProfileSpec p;
    p.bins = static_cast<int>(r.integer("bins", "an integer in [1, 100000]", [](std::int64_t v) { return v >= 1 && v <= 100000; }).value_or(80));
    r.require("interval", interval);
    p.interval = *r.number("interval", interval, interval_ok);
    p.blocks = static_cast<int>(r.integer("blocks", "an integer in [2, 1000]", [](std::int64_t v) { return v >= 2 && v <= 1000; }).value_or(16));
    r.finish({"bins", "interval", "blocks"});
    scene.profiles = p;
  }
  if (const toml::table* t = top.table("series")) {
    TableReader r(*t, "series", source);
    r.require("interval", interval);
    scene.series_interval = r.number("interval", interval, interval_ok);
    r.finish({"interval"});
  }
}

// A string key whose value is one of `names` (render's own lists).
template <class Enum>
std::optional<Enum> read_choice(TableReader& r, const char* key, const std::vector<std::string>& names) {
  const auto text = r.string(key, render::quoted_list(names));
  if (!text) return std::nullopt;
  const auto parsed = render::parse_choice<Enum>(*text, names);
  if (!parsed) r.fail_at(r.node(key), key, "expected " + render::quoted_list(names) + ", got \"" + *text + "\"");
  return parsed;
}

// An array of `count` numbers, each checked by number_of.
std::optional<std::vector<double>> read_numbers(TableReader& r, const char* key, std::size_t count, const std::string& expected) {
  const toml::node* n = r.node(key);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a || a->size() != count) r.fail_at(n, key, "expected " + expected + ", got " + (a ? "an array of " + std::to_string(a->size()) : type_name(*n)));
  std::vector<double> values;
  for (const toml::node& e : *a) values.push_back(r.number_of(e, key, expected, {}));
  return values;
}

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
  style.outline = r.color("outline");
  style.outline_width = r.number_or("outline_width", style.outline_width, line_width, fits);
  style.antialias = r.boolean("antialias").value_or(style.antialias);

  // Colour by a property.
  style.color_by = read_choice<render::ColorBy>(r, "color_by", render::color_by_names()).value_or(style.color_by);
  style.colormap = read_choice<render::Colormap>(r, "colormap", render::colormap_names()).value_or(style.colormap);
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
  r.finish({"width", "height", "background", "reservoir_color", "reservoir_width", "outline", "outline_width",
            "antialias", "color_by", "colormap", "color_scale", "range", "colorbar", "neighbourhood", "cluster_gap",
            "cluster_colors", "region", "tile", "panel", "profile_bins"});
}

std::string joined(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
  return list;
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

// Disks must fit: with the minimum-image convention a pair interacts through
// one image only, which needs every box side >= 2 (a_i + a_j) = 4 a_max.
void check_fit(TableReader& top, const Scene& scene) {
  const double need = 4.0 * scene.largest_radius();
  for (auto [name, side] : {std::pair{"width", scene.width}, std::pair{"height", scene.height}})
    if (side < need) {
      top.fail_at(top.table("box")->get(name), std::string("box.") + name,
                  "expected at least 4 x the largest radius = " + format_number(need) + " m (disks larger than the box), got " +
                      format_number(side));
    }
  if (scene.area_fraction() >= 0.9069)
    top.fail_at(top.node("species"), "species",
                "the disks cover " + format_number(scene.area_fraction()) +
                    " of the box, above the close-packing limit 0.9069");
}

// Numbers the engine must be able to represent: positions resolve a disk
// (a radius at least 1e-10 of the box, a million rounding steps of a
// position), masses and thermal speeds sqrt(2 T / m) well inside double
// range, so that energies and squared speeds never overflow.
void check_representable(TableReader& top, const Scene& scene) {
  const toml::array* species = top.node("species")->as_array();
  const double side = std::max(scene.width, scene.height);
  // The hottest temperature a disk can get, and the key that sets it.
  double hottest = scene.initial_temperature;
  std::string hottest_table = "initial";
  const toml::node* hottest_node = nullptr;
  if (const toml::table* initial = top.table("initial")) hottest_node = initial->get("temperature");
  const toml::array* reservoirs = top.node("reservoir") ? top.node("reservoir")->as_array() : nullptr;
  for (std::size_t j = 0; j < scene.reservoirs.size(); ++j)
    if (scene.reservoirs[j].temperature > hottest) {
      hottest = scene.reservoirs[j].temperature;
      hottest_table = "reservoir[" + std::to_string(j) + "]";
      hottest_node = reservoirs->get(j)->as_table()->get("temperature");
    }
  for (std::size_t k = 0; k < scene.species.size(); ++k) {
    const auto& sp = scene.species[k];
    TableReader r(*species->get(k)->as_table(), "species[" + std::to_string(k) + "]", top.source());
    if (sp.radius < 1e-10 * side)
      r.fail_at(r.node("radius"), "radius",
                "expected at least 1e-10 of the box side (" + format_number(1e-10 * side) + " m), got " +
                    format_number(sp.radius) + ": positions in the box cannot resolve a smaller disk");
    const double m = scene.species_mass(k);
    if (!(m >= 1e-100 && m <= 1e100))
      r.fail_at(r.node(sp.mass ? "mass" : "radius"), sp.mass ? "mass" : "radius",
                "the mass of this species is " + format_number(m) +
                    (sp.mass ? "" : " ((radius / smallest radius)^mass_exponent)") +
                    ", outside [1e-100, 1e100] mass units: choose units in which masses are closer to 1");
    const double v2 = 2 * hottest / m;
    if (!(v2 <= 1e200))
      fail(hottest_node ? hottest_node->source() : top.table("initial") ? top.table("initial")->source() : species->source(),
           top.source(), hottest_table + ".temperature",
           format_number(hottest) + " makes species " + sp.name + " (mass " + format_number(m) +
               ") move at sqrt(2 T / m) = " + format_number(std::sqrt(v2)) +
               " m/s, beyond what double precision can track (1e100 m/s): choose units in which temperatures / "
               "masses are closer to 1");
  }
}

// What a run may ask for: frames, samples and their bytes against the run's
// length, under limits that [limits] (or --set limits.KEY=N) can raise.
void check_limits(TableReader& top, const Scene& scene, const std::string& source) {
  double max_frames = 1e5, max_frame_bytes = 1e11, max_profile_samples = 1e7, max_series_samples = 1e6;
  const toml::table* t = top.table("limits");
  std::optional<TableReader> r;
  if (t) {
    r.emplace(*t, "limits", source);
    const auto positive_count = [](double v) { return v >= 1; };
    max_frames = r->number_or("frames", max_frames, "a count of at least 1", positive_count);
    max_frame_bytes = r->number_or("frame_bytes", max_frame_bytes, "a number of bytes of at least 1", positive_count);
    max_profile_samples = r->number_or("profile_samples", max_profile_samples, "a count of at least 1", positive_count);
    max_series_samples = r->number_or("series_samples", max_series_samples, "a count of at least 1", positive_count);
    r->finish({"frames", "frame_bytes", "profile_samples", "series_samples"});
  }
  const auto count_of = [&](double interval) { return std::floor(scene.duration / interval + 1e-9) + 1; };
  const auto refuse = [&](const char* table, const std::string& what, const char* limit, double value) {
    const toml::table* owner = top.table(table);
    TableReader reader(*owner, table, source);
    reader.fail_at(reader.node("interval"), "interval",
                   what + ", above limits." + limit + " = " + format_number(value) + "; if this is meant, raise it with --set limits." +
                       limit + "=N");
  };
  const double n = static_cast<double>(scene.particle_count());
  if (scene.frame_interval) {
    const double frames = count_of(*scene.frame_interval);
    const double bytes = frames * n * 32;  // a position and a velocity per disk
    const std::string what = format_number(*scene.frame_interval) + " s over a recording of " +
                             format_number(scene.duration) + " s makes " + format_number(frames) + " frames of " +
                             format_number(n) + " disks (" + format_number(bytes / 1e9) + " GB in the run file)";
    if (frames > max_frames) refuse("frames", what, "frames", max_frames);
    if (bytes > max_frame_bytes) refuse("frames", what, "frame_bytes", max_frame_bytes);
  }
  if (scene.profiles) {
    const double samples = count_of(scene.profiles->interval);
    if (samples > max_profile_samples)
      refuse("profiles",
             format_number(scene.profiles->interval) + " s over " + format_number(scene.duration) + " s makes " +
                 format_number(samples) + " samples, each visiting all " + format_number(n) + " disks",
             "profile_samples", max_profile_samples);
  }
  if (scene.series_interval) {
    const double samples = count_of(*scene.series_interval);
    if (samples > max_series_samples)
      refuse("series",
             format_number(*scene.series_interval) + " s over " + format_number(scene.duration) + " s makes " +
                 format_number(samples) + " samples, kept in memory until the end",
             "series_samples", max_series_samples);
  }
}

// --- overrides ------------------------------------------------------------

toml::table* child_table(toml::table& parent, const std::string& name, const std::string& spec) {
  toml::node* n = parent.get(name);
  if (!n) {
    parent.insert_or_assign(name, toml::table{});
    n = parent.get(name);
  }
  if (n->is_table()) return n->as_table();
  throw SceneError("--set " + spec + ": " + name + " is not a table");
}

void apply_override(toml::table& root, const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set " + spec + ": expected table.key=value");
  const std::string path = spec.substr(0, eq), value = spec.substr(eq + 1);
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); }))
    throw SceneError("--set " + spec + ": expected table.key=value");

  toml::table* target = &root;
  std::size_t at = 0;
  while (at + 1 < parts.size()) {
    const std::string& name = parts[at];
    if (toml::array* a = target->get(name) ? target->get(name)->as_array() : nullptr) {
      // [[species]] or [[reservoir]]: the next part is an index or a species name.
      if (at + 2 >= parts.size()) throw SceneError("--set " + spec + ": expected " + name + ".<index>.key=value");
      const std::string& which = parts[at + 1];
      toml::table* found = nullptr;
      for (std::size_t k = 0; k < a->size() && !found; ++k) {
        toml::table* t = a->get(k)->as_table();
        if (!t) continue;
        const auto* nm = t->get("name") ? t->get("name")->as_string() : nullptr;
        if (std::to_string(k) == which || (nm && nm->get() == which)) found = t;
      }
      if (!found) throw SceneError("--set " + spec + ": no " + name + " \"" + which + "\" (give an index from 0 or a name)");
      target = found;
      at += 2;
    } else {
      target = child_table(*target, name, spec);
      ++at;
    }
  }
  const std::string label = "--set " + spec;
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value, label);
  } catch (const toml::parse_error&) {
    // Not TOML: the text itself, as a TOML string, parsed under the same
    // label so that a message about it names the --set, not the file.
    try {
      parsed = toml::parse("v = " + toml_string(value), label);
    } catch (const toml::parse_error& e) {
      throw SceneError(label + ": " + std::string(e.description()));
    }
  }
  parsed.get("v")->visit([&](auto&& node) { target->insert_or_assign(parts.back(), std::move(node)); });
}

// The scene as TOML text, floats as people write them (0.3, 2.5e-4) when 15
// significant digits give back the same values, else with the 17 that always
// do (toml++ writes 0.29999999999999999 by default).
std::string scene_text(const toml::table& root) {
  std::ostringstream relaxed;
  relaxed << toml::toml_formatter(root, toml::toml_formatter::default_flags | toml::format_flags::relaxed_float_precision);
  try {
    if (toml::parse(relaxed.str()) == root) return relaxed.str();
  } catch (const toml::parse_error&) {
  }
  std::ostringstream exact;
  exact << root;
  return exact.str();
}

SceneFile build(toml::table& root, const std::string& source, const std::vector<std::string>& overrides) {
  for (const auto& spec : overrides) apply_override(root, spec);
  SceneFile file;
  file.source = source;
  Scene& scene = file.physics;
  TableReader top(root, "", source);
  file.title = top.string("title", "a string").value_or("");
  read_box(top, scene, source);
  read_species(top, scene, file.style, source);
  read_collisions(top, scene, source);
  read_reservoirs(top, scene, source);
  read_run(top, scene, source);
  read_sampling(top, scene, source);
  read_render(top, scene, file.style, source);
  read_output(top, scene, file.output, file.style, source);
  check_fit(top, scene);
  check_representable(top, scene);
  check_limits(top, scene, source);
  top.finish({"title", "box", "species", "collisions", "reservoir", "initial", "run", "frames", "profiles", "series",
              "render", "output", "limits"});
  file.text = scene_text(root);
  return file;
}

}  // namespace

SceneFile parse_scene(std::string_view text, const std::string& source, const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << source << ':' << e.source().begin.line << ": " << e.description();
    throw SceneError(msg.str());
  }
  // A sweep file (a base scene, axes, seeds) is no scene: say which it is.
  if (!root.contains("box") && root.contains("scene") && (root.contains("axes") || root.contains("seeds")))
    throw SceneError(source + ": a sweep file (it has scene = and " + (root.contains("axes") ? "[axes]" : "seeds") +
                     "), not a scene: run it with granmovie sweep " + source + " -o DIR");
  return build(root, source, overrides);
}

SceneFile load_scene_file(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw SceneError(path.string() + ": a folder, not a scene file");
  // Scene files are a few kB; a bound keeps a wrong path (/dev/zero, a movie)
  // from filling memory.
  const std::string text = read_text_file(path, std::size_t{1} << 20, "scene file");
  return parse_scene(text, path.string(), overrides);
}

std::optional<Quality> parse_quality(std::string_view name) {
  if (name == "draft") return Quality::Draft;
  if (name == "standard") return Quality::Standard;
  if (name == "paper") return Quality::Paper;
  return std::nullopt;
}

SceneFile load_scene_file(const std::filesystem::path& path, const std::vector<std::string>& overrides,
                          Quality quality) {
  SceneFile file = load_scene_file(path, overrides);
  if (quality == Quality::Paper) return file;
  const Scene& scene = file.physics;
  const bool draft = quality == Quality::Draft;
  auto given = [&](const std::string& key) {
    return std::any_of(overrides.begin(), overrides.end(), [&](const std::string& o) { return o.rfind(key + "=", 0) == 0; });
  };
  std::vector<std::string> preset;
  auto set = [&](const std::string& key, double value) {
    if (given(key)) return;
    char digits[32];
    const auto end = std::to_chars(digits, digits + sizeof digits, value).ptr;  // shortest exact form
    preset.push_back(key + "=" + std::string(digits, end));
  };
  // (The scene was loaded with the overrides: a given duration is final.)
  const double duration = given("run.duration") ? scene.duration : scene.duration / (draft ? 16 : 4);
  set("run.duration", duration);
  const double frames = scene.frame_interval.value_or(0) * (draft ? 2 : 1);
  if (scene.frame_interval && (draft || frames > duration)) set("frames.interval", std::min(frames, duration));
  if (scene.profiles && scene.profiles->interval > duration) set("profiles.interval", duration);
  if (scene.series_interval && *scene.series_interval > duration) set("series.interval", duration);
  if (draft) set("run.warmup", scene.warmup / 2);
  preset.insert(preset.end(), overrides.begin(), overrides.end());
  return load_scene_file(path, preset);
}

}  // namespace granmovie::scene
