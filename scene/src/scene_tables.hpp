#pragma once
// The scene file's readers, one file per group of tables, shared by
// scene_file.cpp, which reads a scene in the order of build(): each reads its
// tables from the root (`top`) with every key validated (toml_reader.hpp).
//   scene_file.cpp       the physics: box, species, collisions, reservoirs, initial, run, sampling
//   scene_looks.cpp      the looks and the files: [render], [output]
//   scene_checks.cpp     what the whole scene must satisfy: disks fit, numbers representable, limits
//   scene_overrides.cpp  --set overrides, the scene text stored in run files, quality presets

#include <string>
#include <toml++/toml.h>

#include "granmovie/scene/scene_file.hpp"
#include "toml_reader.hpp"

namespace granmovie::scene {

inline constexpr auto positive = [](double v) { return v > 0; };
inline constexpr auto non_negative = [](double v) { return v >= 0; };

void read_render(TableReader& top, const sim::Scene& scene, render::RenderStyle& style, const std::string& source);
void read_output(TableReader& top, const sim::Scene& scene, OutputSpec& out, render::RenderStyle& style,
                 const std::string& source);

void check_fit(TableReader& top, const sim::Scene& scene);
void check_representable(TableReader& top, const sim::Scene& scene);
void check_limits(TableReader& top, const sim::Scene& scene, const std::string& source);

// Applies one `table.key=value` to the tree before validation.
void apply_override(toml::table& root, const std::string& spec);
// The scene as TOML text, as stored in run files.
std::string scene_text(const toml::table& root);

}  // namespace granmovie::scene
