// --set overrides (applied to the TOML tree before validation, so they are
// checked like keys in the file), the scene text stored in run files, and the
// quality presets (overrides of their own).
#include <algorithm>
#include <charconv>
#include <sstream>

#include "scene_tables.hpp"

namespace granmovie::scene {
namespace {

using sim::Scene;

toml::table* child_table(toml::table& parent, const std::string& name, const std::string& spec) {
  toml::node* n = parent.get(name);
  if (!n) {
    parent.insert_or_assign(name, toml::table{});
    n = parent.get(name);
  }
  if (n->is_table()) return n->as_table();
  throw SceneError("--set " + spec + ": " + name + " is not a table");
}

}  // namespace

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
