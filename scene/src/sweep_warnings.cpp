#include "granmovie/scene/sweep_warnings.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <string>
#include <vector>

namespace granmovie::scene {

namespace {

// Two axis values (TOML text) that are one value: 1 and 1.0, "a" and 'a'.
bool same_value(const std::string& a, const std::string& b) {
  if (a == b) return true;
  try {
    const toml::table x = toml::parse("v = " + a), y = toml::parse("v = " + b);
    const toml::node* u = x.get("v");
    const toml::node* v = y.get("v");
    if (u->is_number() && v->is_number()) return u->value<double>() == v->value<double>();
    if (u->is_string() && v->is_string()) return u->value<std::string>() == v->value<std::string>();
    return false;
  } catch (const toml::parse_error&) {
    return false;
  }
}

std::vector<std::string> species_names(const SceneFile& file) {
  std::vector<std::string> names;
  for (const auto& s : file.physics.species) names.push_back(s.name);
  return names;
}

std::string joined_names(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

}  // namespace

std::vector<std::string> sweep_warnings(const SweepFile& sweep) {
  std::vector<std::string> warnings;
  for (const auto& axis : sweep.axes)
    for (std::size_t i = 1; i < axis.values.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (same_value(axis.values[i], axis.values[j])) {
          warnings.push_back(sweep.source + ": axes." + axis.key + " lists " + axis.values[j] + " twice (values " +
                             std::to_string(j) + " and " + std::to_string(i) + "): each of its points is run twice");
          j = i;
        }
  // A [[points]] table that repeats another (its keys and values alike, in any order).
  const auto same_point = [](const ListedPoint& a, const ListedPoint& b) {
    if (a.words.size() != b.words.size()) return false;
    for (const auto& w : a.words) {
      const std::string key = w.substr(0, w.find('='));
      const bool found = std::any_of(b.words.begin(), b.words.end(), [&](const std::string& v) {
        return v.substr(0, v.find('=')) == key && same_value(w.substr(key.size() + 1), v.substr(key.size() + 1));
      });
      if (!found) return false;
    }
    return true;
  };
  for (std::size_t i = 1; i < sweep.listed.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (same_point(sweep.listed[i], sweep.listed[j])) {
        warnings.push_back(sweep.source + ": [[points]] " + std::to_string(i) + " repeats [[points]] " + std::to_string(j) +
                           ": its runs are made twice");
        break;
      }
  // Species names, one axis value at a time (the points' scenes are checked
  // by check_sweep_scenes): a scene that fails to load is left to it.
  std::vector<std::string> base;
  try {
    base = species_names(load_scene_file(sweep.scene, sweep.set, sweep.quality));
  } catch (const SceneError&) {
    return warnings;
  }
  for (const auto& axis : sweep.axes)
    for (const auto& value : axis.values) {
      const bool scene_axis = axis.key == "scene";
      std::vector<std::string> overrides = sweep.set;
      if (!scene_axis) overrides.push_back(axis.key + "=" + value);
      std::vector<std::string> names;
      try {
        names = species_names(load_scene_file(scene_axis ? std::filesystem::path(value) : sweep.scene, overrides, sweep.quality));
      } catch (const SceneError&) {
        continue;
      }
      if (names != base) {
        warnings.push_back(sweep.source + ": axes." + axis.key + " = " + value + " names the species " + joined_names(names) +
                           ", the base scene " + joined_names(base) +
                           ": sweep.h5 matches species by their order, under the first point's names");
        break;
      }
    }
  return warnings;
}

}  // namespace granmovie::scene
