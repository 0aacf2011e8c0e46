#pragma once
// Image-regression suites (docs/image-regression.md): cases, each a frame of
// a run file (or of a scene, run first) drawn as `granmovie render` draws it
// and compared with its golden image(s). TOML, validated like scene files:
// errors name the file, the line, the key and what was expected.
//
//   threshold = 32                 # defaults for every case
//   max_bad_pixels = 0
//   [[case]]
//   name = "r095-last"
//   run = "runs/r0.95/run.h5"      # relative to the suite; or scene = "x.toml"
//   frame = -1                     # or time = 0.3; default the last frame
//   set = ['render.color_by="speed"']
//   golden = "goldens/r095-last.png"   # or a list: any one may match
//   threshold = 16
//   antialias = true
//   min_ssim = 0.99

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "granmovie/render/image_compare.hpp"

namespace granmovie::scene {

struct SuiteCase {
  std::string name;         // unique in the suite; letters, digits, '.', '_', '-'
  std::string where;        // "suite.toml:12", the case's [[case]] line, for messages
  std::filesystem::path run;    // a run file (resolved against the suite's folder), or
  std::filesystem::path scene;  // a scene file to run first
  std::optional<long long> frame;  // a stored frame; negative counts from the end (-1 the last)
  std::optional<double> time;      // s: the stored frame nearest in time
  std::vector<std::string> set;    // --set words (key=value): the suite's, then the case's
  std::vector<std::filesystem::path> goldens;  // resolved; the first is the one --update writes
  render::Tolerance tolerance;
};

struct SuiteFile {
  std::string source;               // where the suite came from (for messages)
  std::filesystem::path folder;     // its folder, which paths in it are relative to
  std::vector<SuiteCase> cases;     // in the file's order
};

// The most cases a suite may hold.
inline constexpr std::size_t max_suite_cases = 100'000;

// Reads and validates a suite file. Throws SceneError.
SuiteFile load_suite_file(const std::filesystem::path& path);
// Parses suite text; paths are relative to `folder`.
SuiteFile parse_suite(std::string_view text, const std::string& source, const std::filesystem::path& folder);

}  // namespace granmovie::scene
