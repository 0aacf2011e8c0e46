#pragma once
// Scene files: TOML in the layout of docs/scene-format.md, every key
// validated. Errors name the file, the line, the key and what was expected.
//
// A scene file holds three things for three owners: the physics, handed to
// the simulation (sim::Scene); the look of its pictures, handed to the
// renderer (render::RenderStyle, with each species' colour); and what to
// write (OutputSpec). Render and movie settings are validated against the
// renderer's and the encoder's own lists and limits.
//
// Overrides (`--set table.key=value`) are applied to the TOML tree before
// validation, so they are checked exactly like keys in the file, and named
// as `--set table.key=value` in messages. Array tables are addressed by index
// or, for species, by name: `species.large.count=60`,
// `reservoir.0.temperature=9`. A value is read as TOML (`0.9`, `true`,
// `[0.1, 0.2]`, `"text"`) and, if it is not valid TOML, taken as a string.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "granmovie/render/movie_encoder.hpp"
#include "granmovie/render/overlay.hpp"
#include "granmovie/render/renderer.hpp"
#include "granmovie/sim/scene.hpp"

namespace granmovie::scene {

struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// [output]: the files a run writes in its output folder, and how.
struct OutputSpec {
  std::string hdf5 = "run.h5";
  std::string snapshot;                // empty = none; the last frame
  std::vector<double> snapshot_times;  // s; extra snapshots at these times (if frames exist)
  std::string movie;                   // empty = none; .mp4/.mkv/.mov (H.264) or .gif
  render::MovieOptions movie_options;  // fps, crf, preset
  render::Overlay overlay = render::Overlay::Time;  // text on movie frames
  double checkpoint_interval = 300;    // s of wall time between checkpoints; 0 = only when stopped
};

struct SceneFile {
  std::string title;
  std::string source;  // where the scene came from (for messages)
  std::string text;    // the TOML text as given, with --set overrides applied
  sim::Scene physics;
  render::RenderStyle style;  // [render], and the species' colours
  OutputSpec output;
};

// A state stored outside the scene: its disks, with species indices into
// species_names (the state's own list, matched to the scene's by name).
struct StoredState {
  sim::GivenState state;
  std::vector<std::string> species_names;
  std::vector<std::size_t> line;  // per disk, its line in a text file (for messages); empty otherwise
};
// Reads frame K (nullopt: the last) of a run file as a state, for
// `[initial] state = "RUN.h5"`. granmovie::io builds on this library and so
// cannot be called from it: the program sets the reader
// (io::read_run_state); without one, a run file as a state is refused.
using RunStateReader = std::function<StoredState(const std::filesystem::path& run_file, std::optional<std::int64_t> frame)>;
void set_run_state_reader(RunStateReader reader);

// Reads and validates a scene file. Throws SceneError. A state the scene
// names ([initial] state) is read relative to the file's folder.
SceneFile load_scene_file(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});

// Quality presets: points on the cost-against-error curves of the trade-off
// report (docs/performance.md). Paper is the scene as written (the paper
// scenes' durations hold errors of rho_L near 3 % of its peak); the others
// shorten the recording, errors growing as 1 / sqrt(duration):
//   Standard  duration / 4                                  (errors x 2)
//   Draft     duration / 16, warm-up / 2, frame interval x 2 (errors x 4)
// Keys given in `overrides` win over the preset; sampling intervals are
// capped at the shortened duration.
enum class Quality { Draft, Standard, Paper };
std::optional<Quality> parse_quality(std::string_view name);  // "draft", "standard", "paper"
SceneFile load_scene_file(const std::filesystem::path& path, const std::vector<std::string>& overrides,
                          Quality quality);

// Parses scene text; `source` names it in messages. Throws SceneError. Text
// alone has no folder: a state it names is not read (physics.initial_state
// stays empty) and the species' counts must be given, as in the scene text a
// run file stores.
SceneFile parse_scene(std::string_view text, const std::string& source, const std::vector<std::string>& overrides = {});

}  // namespace granmovie::scene
