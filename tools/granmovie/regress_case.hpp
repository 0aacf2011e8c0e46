#pragma once
// One case of an image-regression suite (granmovie regress): its frame drawn
// exactly as `granmovie render` draws it (the same frame choice, history and
// renderer), compared with each of its goldens, and the verdict.

#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "granmovie/render/image.hpp"
#include "granmovie/render/image_compare.hpp"
#include "granmovie/render/renderer.hpp"
#include "granmovie/scene/suite_file.hpp"

namespace granmovie::tools {

enum class Verdict {
  Pass,     // matches one of its goldens
  Fail,     // matches none
  Missing,  // no golden file exists yet (--update writes it)
  Error,    // the case could not be drawn: a run file absent or damaged, a frame not in it
};
const char* verdict_name(Verdict v);  // "pass", "FAIL", "MISSING", "ERROR"

struct CaseResult {
  Verdict verdict = Verdict::Error;
  std::string message;  // what failed (empty for a pass)
  std::filesystem::path run;  // the run file drawn
  std::size_t frame = 0;      // its frame drawn
  double frame_time = 0;      // s
  std::vector<bool> golden_exists;  // per golden of the case
  render::GoldenVerdict comparison;  // over the goldens that exist (comparisons[k] for golden k; absent ones unmatched)
  render::Image actual;    // failing and missing cases: until their report images and golden are written
  render::Image expected;  // failing cases: the closest golden, until the report's images are written
  bool diff_written = false;        // the report has this case's difference image (and expected, actual)
  std::filesystem::path updated;    // the golden --update wrote
  std::string title;       // the scene's title, for the PNG's metadata
  double seconds = 0;      // wall time of the case
};

// Draws the case's frame of `run` (a run file: the case's own, or its scene's
// cached run) and compares it. HDF5 reads are not thread-safe: `io` is held
// while the run file is read. Never throws for the case's own data (the
// result says ERROR); throws only std::bad_alloc.
CaseResult run_case(render::Renderer& renderer, const scene::SuiteCase& c, const std::filesystem::path& run,
                    std::mutex& io, bool keep_images);

}  // namespace granmovie::tools
