// Scene files, the physics tables ([box], [[species]], [collisions],
// [[reservoir]], [initial], [run], the sampling tables) and build(), which
// reads every table in order; the other groups are in the files that
// scene_tables.hpp lists.
#include "granmovie/scene/scene_file.hpp"
#include "granmovie/scene/text_file.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "scene_tables.hpp"

namespace granmovie::scene {
namespace {

using sim::Scene;

void read_box(TableReader& top, Scene& scene, const std::string& source) {
  const toml::table* box = top.table("box");
  if (!box) top.fail_at(nullptr, "box", "missing; expected a table [box] with width and height (m)");
  TableReader r(*box, "box", source);
  r.require("width", "a positive number (m)");
  r.require("height", "a positive number (m)");
  scene.width = *r.number("width", "a positive number (m)", positive);
  scene.height = *r.number("height", "a positive number (m)", positive);
  scene.boundary_x = read_boundary(r, "boundary_x");
  scene.boundary_z = read_boundary(r, "boundary_z");
  r.finish({"width", "height", "boundary_x", "boundary_z"});
}

// With a state that is read (counts_from_state), a count is optional: it is
// taken from the state (read_initial), which a given one must match.
void read_species(TableReader& top, Scene& scene, render::RenderStyle& style, const std::string& source,
                  bool counts_from_state, bool state_given) {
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
    read_radius_distribution(r, s, state_given);
    if (!counts_from_state)
      r.require("count", state_given ? "a non-negative integer (a state is read only with the scene loaded from its file)"
                                     : "a non-negative integer");
    s.count = r.integer("count", "a non-negative integer below 2^31", [](std::int64_t v) { return v >= 0 && v < (1LL << 31); })
                  .value_or(0);
    s.mass = r.number("mass", "a positive number (mass units)", positive);
    read_region(r, scene, s, state_given);
    read_species_inertia(r, s);
    style.species_color.push_back(r.color("color").value_or(render::RenderStyle::default_species_color(k)));
    style.species_name.push_back(s.name);
    r.finish({"name", "radius", "radius_distribution", "radius_spread", "count", "mass", "color", "region", "inertia"});
    scene.species.push_back(s);
  }
}

void check_total(TableReader& top, const Scene& scene) {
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
  read_rotation_collisions(r, scene);
  r.finish({"restitution", "mass_exponent", "tc", rotation_collision_keys[0], rotation_collision_keys[1]});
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

SceneFile build(toml::table& root, const std::string& source, const std::vector<std::string>& overrides,
                const std::optional<std::filesystem::path>& folder) {
  for (const auto& spec : overrides) apply_override(root, spec);
  SceneFile file;
  file.source = source;
  Scene& scene = file.physics;
  TableReader top(root, "", source);
  file.title = top.string("title", "a string").value_or("");
  read_box(top, scene, source);
  read_walls(top, scene, source);
  read_gravity(top, scene, source);
  const bool state_given = state_named(root);
  read_species(top, scene, file.style, source, state_given && folder, state_given);
  read_initial(top, root, scene, source, folder);
  check_total(top, scene);
  read_collisions(top, scene, source);
  read_reservoirs(top, scene, source);
  check_lines_between_walls(top, scene, source);
  read_run(top, scene, source);
  read_sampling(top, scene, source);
  read_render(top, scene, file.style, source);
  read_output(top, scene, file.output, file.style, source);
  check_size_spread_fit(top, scene);
  check_fit(top, scene);
  check_representable(top, scene);
  check_limits(top, scene, source);
  top.finish({"title", "box", "walls", "gravity", "species", "collisions", "reservoir", "initial", "run", "frames",
              "profiles", "series", "render", "output", "limits"});
  file.text = scene_text(root);
  return file;
}



SceneFile parse_scene_in(std::string_view text, const std::string& source, const std::vector<std::string>& overrides,
                         const std::optional<std::filesystem::path>& folder) {
  toml::table root = parse_toml(text, source);
  // A sweep file (a base scene, axes, seeds) is no scene: say which it is.
  if (!root.contains("box") && root.contains("scene") && (root.contains("axes") || root.contains("seeds")))
    throw SceneError(source + ": a sweep file (it has scene = and " + (root.contains("axes") ? "[axes]" : "seeds") +
                     "), not a scene: run it with granmovie sweep " + source + " -o DIR");
  return build(root, source, overrides, folder);
}

}  // namespace

SceneFile parse_scene(std::string_view text, const std::string& source, const std::vector<std::string>& overrides) {
  return parse_scene_in(text, source, overrides, std::nullopt);
}

SceneFile load_scene_file(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw SceneError(path.string() + ": a folder, not a scene file");
  // Scene files are a few kB; a bound keeps a wrong path (/dev/zero, a movie)
  // from filling memory.
  const std::string text = read_text_file(path, std::size_t{1} << 20, "scene file");
  return parse_scene_in(text, path.string(), overrides, path.parent_path());
}

}  // namespace granmovie::scene
