#pragma once
// Scene files: TOML in the layout of DESIGN.md section 3, every key validated.
// Errors name the file, the line, the key and what was expected.
//
// Overrides (`--set table.key=value`) are applied to the TOML tree before
// validation, so they are checked exactly like keys in the file. Array tables
// are addressed by index or, for species, by name: `species.large.count=60`,
// `reservoir.0.temperature=9`. A value is read as TOML (`0.9`, `true`,
// `[0.1, 0.2]`, `"text"`) and, if it is not valid TOML, taken as a string.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "granmovie/sim/scene.hpp"

namespace granmovie::scene {

struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads and validates a scene file. Throws SceneError.
sim::Scene load_scene_file(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});

// Parses scene text; `source` names it in messages. Throws SceneError.
sim::Scene parse_scene(std::string_view text, const std::string& source, const std::vector<std::string>& overrides = {});

// "#rrggbb" to a colour; throws std::invalid_argument.
Rgb parse_color(std::string_view text);

}  // namespace granmovie::scene
