#pragma once
// The scene file's readers, one file per group of tables, shared by
// scene_file.cpp, which reads a scene in the order of build(): each reads its
// tables from the root (`top`) with every key validated (toml_reader.hpp).
//   scene_file.cpp       the physics: box, species, collisions, reservoirs, initial, run, sampling
//   scene_walls.cpp      the box's boundaries, [walls], [gravity]
//   scene_initial.cpp    [initial] with a given state, [[species]] region
//   scene_looks.cpp      the looks and the files: [render], [output]
//   scene_sizes.cpp      [[species]] radius_distribution, radius_spread
//   scene_checks.cpp     what the whole scene must satisfy: disks fit, numbers representable, limits
//   scene_overrides.cpp  --set overrides, the scene text stored in run files, quality presets

#include <array>
#include <filesystem>
#include <string_view>
#include <optional>
#include <string>
#include <toml++/toml.h>

#include "granmovie/scene/scene_file.hpp"
#include "toml_reader.hpp"

namespace granmovie::scene {

inline constexpr auto positive = [](double v) { return v > 0; };
inline constexpr auto non_negative = [](double v) { return v >= 0; };
inline constexpr auto in_minus_one_one = [](double v) { return v >= -1 && v <= 1; };

// scene_rotation.cpp: rough disks. [collisions] tangential_restitution and
// friction (after [walls], whose contacts friction may serve alone), and
// [[species]] inertia; the keys each adds to its table's known keys.
void read_rotation_collisions(TableReader& collisions, sim::Scene& scene);
inline constexpr std::array<std::string_view, 2> rotation_collision_keys{"tangential_restitution", "friction"};
void read_species_inertia(TableReader& species, sim::SpeciesSpec& s);
// [initial] rotational_temperature (after the translational temperature).
void read_initial_spin(TableReader& initial, sim::Scene& scene);

// scene_walls.cpp: box.boundary_x / boundary_z; [walls] (after [box]);
// reservoir lines inside the walls' reach (after [[reservoir]]); [gravity].
sim::Boundary read_boundary(TableReader& box, const char* key);
void read_walls(TableReader& top, sim::Scene& scene, const std::string& source);
void check_lines_between_walls(TableReader& top, const sim::Scene& scene, const std::string& source);
void read_gravity(TableReader& top, sim::Scene& scene, const std::string& source);

// scene_initial.cpp. Whether the scene names a state ([initial] state).
bool state_named(const toml::table& root);
// [[species]] region, inside the box and its walls at t = 0, with room for
// the species' disks; refused with a state (state_given).
void read_region(TableReader& r, const sim::Scene& scene, sim::SpeciesSpec& s, bool state_given);
// [initial]: after [[species]]. With a folder (the scene file's), a named
// state is read: positions, velocities and the species' counts, written into
// the tree's [[species]] tables too.
void read_initial(TableReader& top, toml::table& root, sim::Scene& scene, const std::string& source,
                  const std::optional<std::filesystem::path>& folder);

// scene_sizes.cpp. [[species]] radius_distribution and radius_spread (after
// radius); refused with a state (state_given). After every table: the
// largest disk a spread can draw fits the box (before check_fit).
void read_radius_distribution(TableReader& r, sim::SpeciesSpec& s, bool state_given);
void check_size_spread_fit(TableReader& top, const sim::Scene& scene);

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
