#include "granmovie/scene/sweep_file.hpp"
#include "granmovie/scene/text_file.hpp"

#include <algorithm>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "toml_reader.hpp"

namespace granmovie::scene {
namespace {

// A --set key: dot-separated parts, none empty, no '=' and no blanks.
bool is_key(std::string_view key) {
  if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != std::string_view::npos) return false;
  return std::none_of(key.begin(), key.end(), [](char c) { return c == '=' || c == ' ' || c == '\t' || c == '\n'; });
}

// Keys that the sweep sets itself.
bool is_reserved(std::string_view key) { return key == "initial.seed"; }

// An axis value as a title shows it: a TOML string without its quotes.
std::string shown(const std::string& value) {
  if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') && value.back() == value.front())
    return value.substr(1, value.size() - 2);
  return value;
}

// The names between braces in a title template, in order ("" for an
// unclosed brace).
std::vector<std::string> template_names(const std::string& text) {
  std::vector<std::string> names;
  for (std::size_t at = text.find('{'); at != std::string::npos; at = text.find('{', at + 1)) {
    const std::size_t end = text.find('}', at);
    names.push_back(end == std::string::npos ? std::string() : text.substr(at + 1, end - at - 1));
    if (end == std::string::npos) break;
  }
  return names;
}

// The title of a scene file, or nothing when it cannot be read (its own
// load says why, with the point).
std::optional<std::string> scene_title(const std::filesystem::path& path) {
  try {
    const std::string text = read_text_file(path, std::size_t{1} << 20, "scene file");
    const toml::table root = toml::parse(text, path.string());
    if (const auto title = root["title"].value<std::string>()) return *title;
    return std::string();
  } catch (...) {
    return std::nullopt;
  }
}

// A scene file's own value of a dotted key (a table path: "collisions.friction"),
// as a title shows it; nothing when the file does not give it or cannot be read.
std::optional<std::string> scene_value(const std::filesystem::path& path, const std::string& key) {
  try {
    const std::string text = read_text_file(path, std::size_t{1} << 20, "scene file");
    const toml::table root = toml::parse(text, path.string());
    if (const toml::node* node = root.at_path(key).node(); node && !node->is_table() && !node->is_array_of_tables())
      return shown(toml_value_text(*node));
  } catch (...) {
  }
  return std::nullopt;
}

std::filesystem::path scene_path(const std::filesystem::path& folder, const std::string& value) {
  const std::filesystem::path p(value);
  return p.is_absolute() ? p : folder / p;
}

}  // namespace

SweepFile parse_sweep(std::string_view text, const std::string& source, const std::filesystem::path& folder) {
  const toml::table root = parse_toml(text, source);
  SweepFile sweep;
  sweep.source = source;
  sweep.text = std::string(text);
  TableReader top(root, "", source);

  const auto scene = top.string("scene", "the path of the base scene (relative to the sweep file)");
  const toml::table* axes = top.table("axes");
  const bool scene_axis = axes && axes->contains("scene");
  const bool listed_scenes = [&] {
    const toml::array* listed = root["points"].as_array();
    if (!listed || listed->empty()) return false;
    for (const toml::node& p : *listed)
      if (!p.is_table() || !p.as_table()->contains("scene")) return false;
    return !axes;  // with axes, the grid's points need a base scene
  }();
  if (!scene && !scene_axis && !listed_scenes)
    top.fail_at(nullptr, "scene", "missing; expected the path of the base scene (relative to the sweep file)");
  if (scene && scene_axis) top.fail_at(top.node("scene"), "scene", "given twice: here and as an axis [axes] scene");
  if (scene) sweep.scene = scene_path(folder, *scene);

  const std::string seeds_expected = "a number of seeds (1 to 100000) or a list of distinct non-negative seeds";
  const toml::node& seeds = top.require("seeds", seeds_expected);
  if (const auto* count = seeds.as_integer()) {
    if (count->get() < 1 || count->get() > 100000) top.fail_at(&seeds, "seeds", "expected " + seeds_expected);
    for (std::int64_t s = 1; s <= count->get(); ++s) sweep.seeds.push_back(s);
  } else if (const auto* list = seeds.as_array(); list && !list->empty()) {
    std::set<std::int64_t> seen;
    for (const toml::node& e : *list) {
      const auto* s = e.as_integer();
      if (!s || s->get() < 0 || !seen.insert(s->get()).second) top.fail_at(&e, "seeds", "expected " + seeds_expected);
      sweep.seeds.push_back(s->get());
    }
  } else {
    top.fail_at(&seeds, "seeds", "expected " + seeds_expected + ", got " + type_name(seeds));
  }

  if (const auto quality = top.string("quality", "\"draft\", \"standard\" or \"paper\"")) {
    const auto q = parse_quality(*quality);
    if (!q) top.fail_at(top.node("quality"), "quality", "expected \"draft\", \"standard\" or \"paper\", got \"" + *quality + "\"");
    sweep.quality = *q;
  }

  if (axes) {
    // In the file's order (toml++ keeps keys sorted): the first axis varies slowest.
    std::vector<std::pair<std::string, const toml::node*>> ordered;
    for (auto&& [key, value] : *axes) ordered.emplace_back(std::string(key.str()), &value);
    std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
      return a.second->source().begin < b.second->source().begin;
    });
    for (const auto& [key, node] : ordered) {
      const std::string name = "axes." + key;
      if (!is_key(key)) fail(node->source(), source, name, "expected a --set key (table.key), got \"" + key + "\"");
      if (is_reserved(key)) fail(node->source(), source, name, "the seeds come from the top-level key seeds, not from an axis");
      const toml::array* values = node->as_array();
      if (!values) fail(node->source(), source, name, "expected a list of values, got " + type_name(*node));
      if (values->empty()) fail(node->source(), source, name, "expected a list of at least one value, got an empty list");
      SweepAxis axis{key, {}};
      for (const toml::node& v : *values) {
        if (key == "scene") {
          const auto* path = v.as_string();
          if (!path) fail(v.source(), source, name, "expected scene paths (strings), got " + type_name(v));
          axis.values.push_back(scene_path(folder, path->get()).string());
        } else {
          if (v.is_table()) fail(v.source(), source, name, "expected values, got a table");
          axis.values.push_back(toml_value_text(v));
        }
      }
      sweep.axes.push_back(std::move(axis));
    }
  }
  if (const toml::node* listed = top.node("points")) {
    const toml::array* tables = listed->as_array();
    if (!tables || !tables->is_array_of_tables() || tables->empty())
      fail(listed->source(), source, "points", "expected [[points]] tables, each a set of --set keys and values");
    for (std::size_t k = 0; k < tables->size(); ++k) {
      const toml::table& t = *(*tables)[k].as_table();
      std::vector<std::pair<std::string, const toml::node*>> ordered;
      for (auto&& [key, value] : t) ordered.emplace_back(std::string(key.str()), &value);
      std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
        return a.second->source().begin < b.second->source().begin;
      });
      if (ordered.empty()) fail(t.source(), source, "points", "an empty [[points]] table: give the point's --set keys");
      ListedPoint point;
      for (const auto& [key, node] : ordered) {
        const std::string name = "points." + std::to_string(k) + "." + key;
        if (!is_key(key)) fail(node->source(), source, name, "expected a --set key (table.key), got \"" + key + "\"");
        if (is_reserved(key)) fail(node->source(), source, name, "the seeds come from the top-level key seeds");
        if (node->is_table() || node->is_array_of_tables())
          fail(node->source(), source, name, "expected a value, got a table (quote a dotted key: \"" + key + ".x\" = 1)");
        if (key == "scene") {
          const auto* path = node->as_string();
          if (!path) fail(node->source(), source, name, "expected a scene path (a string), got " + type_name(*node));
          point.words.push_back("scene=" + scene_path(folder, path->get()).string());
        } else {
          point.words.push_back(key + "=" + toml_value_text(*node));
        }
      }
      sweep.listed.push_back(std::move(point));
    }
  }
  if (const toml::table* set = top.table("set")) {
    std::vector<std::pair<std::string, const toml::node*>> ordered;
    for (auto&& [key, value] : *set) ordered.emplace_back(std::string(key.str()), &value);
    std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
      return a.second->source().begin < b.second->source().begin;
    });
    for (const auto& [key, node] : ordered) {
      const std::string name = "set." + key;
      if (!is_key(key)) fail(node->source(), source, name, "expected a --set key (table.key), got \"" + key + "\"");
      if (is_reserved(key)) fail(node->source(), source, name, "the seeds come from the top-level key seeds");
      if (key == "scene") fail(node->source(), source, name, "the base scene is the top-level key scene");
      if (axes && axes->contains(key)) fail(node->source(), source, name, "also an axis: give it in one place");
      if (node->is_table()) fail(node->source(), source, name, "expected a value, got a table");
      sweep.set.push_back(key + "=" + toml_value_text(*node));
    }
  }
  if (const auto title = top.string("title", "a title template: text with {KEY} for an axis's value, {seed} for the seed")) {
    const bool fixed = std::any_of(sweep.set.begin(), sweep.set.end(), [](const std::string& w) { return w.rfind("title=", 0) == 0; });
    if (fixed || (axes && axes->contains("title")))
      top.fail_at(top.node("title"), "title", std::string("given twice: here and in ") + (fixed ? "[set]" : "[axes]"));
    for (const auto& name : template_names(*title)) {
      const bool axis = std::any_of(sweep.axes.begin(), sweep.axes.end(), [&](const SweepAxis& a) { return a.key == name; }) ||
                        std::any_of(sweep.listed.begin(), sweep.listed.end(), [&](const ListedPoint& p) {
                          return std::any_of(p.words.begin(), p.words.end(),
                                             [&](const std::string& w) { return w.rfind(name + "=", 0) == 0; });
                        });
      if (name != "seed" && !axis)
        top.fail_at(top.node("title"), "title",
                    name.empty() ? std::string("a { without its }: write {KEY} for an axis's value, {seed} for the seed")
                                 : "{" + name + "} is neither an axis of [axes], a key of [[points]], nor {seed}");
    }
    for (const auto& point : sweep.listed)
      for (const auto& w : point.words)
        if (w.rfind("title=", 0) == 0) top.fail_at(top.node("title"), "title", "given twice: here and in [[points]]");
    sweep.title = *title;
  }
  top.finish({"scene", "seeds", "quality", "axes", "set", "title", "points"});

  double grid = sweep.axes.empty() && !sweep.listed.empty() ? 0.0 : 1.0;
  for (const auto& axis : sweep.axes) grid *= static_cast<double>(axis.values.size());
  const double runs = static_cast<double>(sweep.seeds.size()) * (grid + static_cast<double>(sweep.listed.size()));
  if (runs > static_cast<double>(max_sweep_runs))
    top.fail_at(axes ? top.node("axes") : top.node("seeds"), axes ? "axes" : "seeds",
                "the axes and seeds make " + format_number(runs) + " runs, more than " +
                    std::to_string(max_sweep_runs) + " (split the sweep)");
  return sweep;
}

SweepFile load_sweep_file(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw SceneError(path.string() + ": a folder, not a sweep file");
  const std::string text = read_text_file(path, std::size_t{1} << 20, "sweep file");
  SweepFile sweep = parse_sweep(text, path.string(), path.parent_path());
  // The base scenes' titles, for the runs' default titles: the base scene,
  // or each of a scene axis's.
  std::vector<std::string> scenes;
  if (!sweep.scene.empty()) scenes.push_back(sweep.scene.string());
  for (const auto& axis : sweep.axes)
    if (axis.key == "scene") scenes.insert(scenes.end(), axis.values.begin(), axis.values.end());
  for (const auto& point : sweep.listed)
    for (const auto& w : point.words)
      if (w.rfind("scene=", 0) == 0) scenes.push_back(w.substr(6));
  for (const auto& scene : scenes)
    if (const auto title = scene_title(scene)) sweep.scene_titles[scene] = *title;
  // A title's {KEY} that some point leaves to its scene (a key of some
  // [[points]] tables only) shows the scene's own value; a scene that does
  // not give it (its default) is refused rather than shown as nothing.
  for (const auto& name : template_names(sweep.title)) {
    const auto sets = [&](const std::vector<std::string>& words) {
      return std::any_of(words.begin(), words.end(), [&](const std::string& w) { return w.rfind(name + "=", 0) == 0; });
    };
    const bool every_point = sweep.grid_points() == 0 &&
                             std::all_of(sweep.listed.begin(), sweep.listed.end(), [&](const ListedPoint& p) { return sets(p.words); });
    if (name == "seed" || sets(sweep.set) || every_point ||
        std::any_of(sweep.axes.begin(), sweep.axes.end(), [&](const SweepAxis& a) { return a.key == name; }))
      continue;
    for (const auto& scene : scenes) {
      const auto value = scene_value(scene, name);
      if (!value)
        throw SceneError(path.string() + ": title: {" + name + "} is not set by every point, and the scene " + scene +
                         " does not give it either (its default would show as nothing): set it in [set], on [axes], "
                         "or in the scene");
      sweep.scene_values[scene][name] = *value;
    }
  }
  return sweep;
}

std::size_t SweepFile::grid_points() const {
  if (axes.empty()) return listed.empty() ? 1 : 0;
  std::size_t p = 1;
  for (const auto& axis : axes) p *= axis.values.size();
  return p;
}

std::vector<std::string> SweepFile::point_overrides(std::size_t point) const {
  if (point >= grid_points()) return listed[point - grid_points()].words;
  // Mixed radix, the last axis fastest.
  std::vector<std::string> out(axes.size());
  for (std::size_t a = axes.size(); a-- > 0;) {
    const auto& axis = axes[a];
    out[a] = axis.key + "=" + axis.values[point % axis.values.size()];
    point /= axis.values.size();
  }
  return out;
}

std::filesystem::path SweepFile::point_scene(std::size_t point) const {
  for (const auto& word : point_overrides(point))
    if (word.rfind("scene=", 0) == 0) return word.substr(6);
  return scene;
}

std::string SweepFile::run_title(std::size_t point, std::int64_t seed) const {
  const std::vector<std::string> words = point_overrides(point);
  if (!title.empty()) {
    std::string out;
    std::size_t at = 0;
    for (std::size_t open = title.find('{'); open != std::string::npos; open = title.find('{', at)) {
      const std::size_t close = title.find('}', open);  // checked by parse_sweep
      out += title.substr(at, open - at);
      const std::string name = title.substr(open + 1, close - open - 1);
      if (name == "seed") out += std::to_string(seed);
      // The point's value, else [set]'s; a key neither sets shows as nothing.
      std::string value;
      for (const auto* list : {&set, &words})
        for (const auto& w : *list)
          if (w.rfind(name + "=", 0) == 0) value = shown(w.substr(name.size() + 1));
      if (value.empty() && name != "seed")
        if (const auto found = scene_values.find(point_scene(point).string()); found != scene_values.end())
          if (const auto v = found->second.find(name); v != found->second.end()) value = v->second;
      out += value;
      at = close + 1;
    }
    return toml_string(out + title.substr(at));
  }
  // The default: the base title followed by the point's axis values.
  std::string values;
  for (const auto& w : words) {
    if (w.rfind("title=", 0) == 0) return {};  // the point sets its title
    if (w.rfind("scene=", 0) == 0) continue;   // the scene's own title names it
    values += (values.empty() ? "" : ", ") + w;
  }
  if (values.empty()) return {};
  std::string base;
  for (const auto& w : set)
    if (w.rfind("title=", 0) == 0) base = shown(w.substr(6));
  if (base.empty())
    if (const auto found = scene_titles.find(point_scene(point).string()); found != scene_titles.end()) base = found->second;
  return toml_string(base.empty() ? values : base + ", " + values);
}

SweepRun SweepFile::run(std::size_t index) const {
  SweepRun r;
  r.index = index;
  r.point = index / seeds.size();
  r.seed = seeds[index % seeds.size()];
  const std::size_t digits = std::to_string(std::max<std::size_t>(points(), 2) - 1).size();
  std::string point = std::to_string(r.point);
  point.insert(0, digits - point.size(), '0');
  r.name = "p" + point + "-s" + std::to_string(r.seed);
  r.scene = point_scene(r.point);
  r.overrides = set;
  for (const auto& word : point_overrides(r.point))
    if (word.rfind("scene=", 0) != 0) r.overrides.push_back(word);
  if (const std::string run_title_text = run_title(r.point, r.seed); !run_title_text.empty())
    r.overrides.push_back("title=" + run_title_text);
  r.overrides.push_back("initial.seed=" + std::to_string(r.seed));
  return r;
}

SceneFile load_sweep_run(const SweepFile& sweep, const SweepRun& run, const SceneFile* shape) {
  std::string words;
  for (const auto& w : sweep.point_overrides(run.point)) words += (words.empty() ? "" : " ") + w;
  const std::string point = sweep.source + ": point " + std::to_string(run.point) + (words.empty() ? "" : " (" + words + ")");
  SceneFile file;
  try {
    file = load_scene_file(run.scene, run.overrides, sweep.quality);
  } catch (const SceneError& e) {
    throw SceneError(point + ": " + e.what());
  }
  if (!shape) return file;
  // One merged table needs one shape: the same species and bins at every point.
  const auto bins = [](const sim::Scene& s) { return s.profiles ? static_cast<std::size_t>(s.profiles->bins) : 0; };
  const sim::Scene &s = file.physics, &first = shape->physics;
  if (bins(s) != bins(first) || s.species.size() != first.species.size())
    throw SceneError(point + ": its scene has " + std::to_string(s.species.size()) + " species and " +
                     std::to_string(bins(s)) + " profile bins, point 0 " + std::to_string(first.species.size()) + " and " +
                     std::to_string(bins(first)) + ": the points of a sweep share one shape of profiles");
  return file;
}

std::vector<SceneFile> check_sweep_scenes(const SweepFile& sweep) {
  std::vector<SceneFile> scenes;
  for (std::size_t p = 0; p < sweep.points(); ++p)
    scenes.push_back(load_sweep_run(sweep, sweep.run(p * sweep.seeds.size()), p == 0 ? nullptr : &scenes.front()));
  return scenes;
}

}  // namespace granmovie::scene
