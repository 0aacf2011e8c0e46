#pragma once
// Sweep files: a base scene, axes of --set keys, seeds — the runs of an
// ensemble or a parameter study (docs/sweeps.md). TOML, validated like scene
// files: errors name the file, the line, the key and what was expected.
//
//   scene = "../paper/r0.99_T1.toml"     # relative to the sweep file
//   seeds = 8                            # seeds 1..8 for each point, or a list: [1, 5, 9]
//   quality = "paper"                    # optional, as in `run --quality`
//   [axes]                               # keys are --set keys; values are lists
//   "collisions.restitution" = [1.0, 0.99, 0.95, 0.9]
//   "reservoir.0.temperature" = [1, 2, 3, 5, 9]
//   [set]                                # optional: fixed overrides for every run
//   "run.duration" = 10
//   title = "r = {collisions.restitution}, seed {seed}"   # optional: each run's title
//   [[points]]                           # optional: points of their own, after the grid
//   "collisions.restitution" = 0.6
//   "run.duration" = 20
//
// The points are the cartesian product of the axes, the first axis varying
// slowest (in the file's order), followed by the [[points]] tables, each a
// point of its own overrides (applied after [set]); the runs are the points
// times the seeds. An
// axis named `scene` varies the base scene itself (paths, relative to the
// sweep file). A run is its point's scene with the [set] overrides, then the
// point's axis values, its title, then `initial.seed`. A run's title is the
// template `title` with {KEY} replaced by the point's value of axis KEY and
// {seed} by the seed; without one, the base scene's title (or [set]'s)
// followed by the point's axis values (not a scene axis's paths, nor when
// an axis is the title itself), and without axes the scene's title as it is.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "granmovie/scene/scene_file.hpp"

namespace granmovie::scene {

struct SweepAxis {
  std::string key;                  // a --set key, or "scene"
  std::vector<std::string> values;  // as --set values (TOML text), or scene paths
};

// A point of a [[points]] table: its --set words ("key=value", TOML text),
// in the file's order; a "scene" key names its scene.
struct ListedPoint {
  std::vector<std::string> words;
};

struct SweepRun {
  std::size_t index = 0;  // in [0, runs): point * seeds + seed index
  std::size_t point = 0;
  std::int64_t seed = 0;
  std::string name;       // its folder under DIR/runs/, e.g. "p03-s5"
  std::filesystem::path scene;
  std::vector<std::string> overrides;  // [set], the point's axes, initial.seed
};

struct SweepFile {
  std::string source;  // where the sweep came from (for messages)
  std::string text;    // the TOML text
  std::filesystem::path scene;  // the base scene (relative to the sweep file's folder, resolved)
  std::vector<std::int64_t> seeds;
  Quality quality = Quality::Paper;
  std::vector<SweepAxis> axes;
  std::vector<ListedPoint> listed;  // [[points]], after the grid's points
  std::vector<std::string> set;  // key=value, in the file's order
  std::string title;             // the runs' title template; empty: the base title and the axis values
  // Each base scene's title (by path, as SweepRun::scene), read by
  // load_sweep_file; a scene missing here has none.
  std::map<std::string, std::string> scene_titles;
  // For a title template's key that the points do not all set (not an axis,
  // not in [set]): each base scene's own value of it, as the title shows it
  // (by scene path, then key), read by load_sweep_file.
  std::map<std::string, std::map<std::string, std::string>> scene_values;

  std::size_t points() const { return grid_points() + listed.size(); }
  // The points of the axes' product (1 without axes and without [[points]]:
  // the base scene; 0 without axes but with [[points]]).
  std::size_t grid_points() const;
  std::size_t runs() const { return points() * seeds.size(); }
  // The point's axis values, or its [[points]] table's, as --set words
  // ("key=value"; a scene as "scene=PATH").
  std::vector<std::string> point_overrides(std::size_t point) const;
  std::filesystem::path point_scene(std::size_t point) const;
  // The title of the point's runs with this seed, as a --set value (a TOML
  // string); empty when the runs keep their scene's title.
  std::string run_title(std::size_t point, std::int64_t seed) const;
  SweepRun run(std::size_t index) const;
};

// The most runs a sweep file may ask for.
inline constexpr std::size_t max_sweep_runs = 1'000'000;

// Reads and validates a sweep file (its syntax and keys; the points' scenes are
// checked by check_sweep_scenes). Throws SceneError.
SweepFile load_sweep_file(const std::filesystem::path& path);
// Parses sweep text; scene paths are relative to `folder`.
SweepFile parse_sweep(std::string_view text, const std::string& source, const std::filesystem::path& folder);

// Loads one run's scene; throws SceneError naming its point and what is wrong,
// and, given point 0's scene as `shape`, when its species or profile bins
// differ from those (one merged table needs one shape).
SceneFile load_sweep_run(const SweepFile& sweep, const SweepRun& run, const SceneFile* shape);
// Loads every point's scene (with its first seed) before anything runs;
// throws SceneError naming the point and what is wrong with it. Returns one
// validated scene per point.
std::vector<SceneFile> check_sweep_scenes(const SweepFile& sweep);

}  // namespace granmovie::scene
