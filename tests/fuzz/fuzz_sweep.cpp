// fuzz_sweep: sweep files (docs/sweeps.md) through scene::parse_sweep, and, for
// a sweep of a few points whose scenes are files of the harness's own folder,
// through check_sweep_scenes (every point's scene loaded with its overrides).
//
// The input is the sweep's TOML text. Its scene paths are relative to a
// scratch folder (TempDir) that holds two valid scenes, base.toml and
// other.toml (one species more, other profile bins); any other name there
// does not exist. SceneError is the documented answer to bad input. A finding
// is anything else: another exception, a crash, a sanitizer report, a leak, a
// hang; or a sweep accepted although it breaks what parse_sweep promises:
// more than max_sweep_runs runs, no seeds, an empty axis, seeds given twice,
// two runs with one folder name, a run's overrides without its seed.
// Scenes outside the scratch folder (absolute paths, "..") are never loaded,
// nor a sweep that names an initial state (an initial.state key in [axes] or
// [set]: loading its scenes would read that file, which may be any path):
// the harness reads no file it did not write.

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <string_view>

#include "granmovie/scene/sweep_file.hpp"
#include "temp_dir.hpp"

namespace {

const std::filesystem::path& scratch() {
  static const granmovie::test::TempDir dir("fuzz-sweep");
  static const bool written = [] {
    std::ofstream(dir / "base.toml") << "[box]\nwidth = 1\nheight = 1\n[[species]]\nradius = 0.05\ncount = 2\n"
                                        "[run]\nduration = 1\n[profiles]\nbins = 4\ninterval = 0.5\n";
    std::ofstream(dir / "other.toml") << "[box]\nwidth = 1\nheight = 2\n[[species]]\nradius = 0.05\ncount = 2\n"
                                         "[[species]]\nradius = 0.02\ncount = 1\n[run]\nduration = 1\n"
                                         "[profiles]\nbins = 8\ninterval = 0.5\n";
    return true;
  }();
  (void)written;
  return dir.path();
}

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace granmovie;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path& folder = scratch();
  scene::SweepFile sweep;
  try {
    sweep = scene::parse_sweep(text, "fuzz_sweep.toml", folder);
  } catch (const scene::SceneError&) {
    return 0;
  }
  if (sweep.seeds.empty()) finding("a sweep without seeds is accepted");
  if (std::set<std::int64_t>(sweep.seeds.begin(), sweep.seeds.end()).size() != sweep.seeds.size())
    finding("a sweep with a seed given twice is accepted");
  for (const auto& axis : sweep.axes)
    if (axis.values.empty()) finding("an empty axis is accepted");
  const std::size_t runs = sweep.runs();
  if (runs == 0 || runs > scene::max_sweep_runs) finding("the sweep's number of runs is out of bounds");

  // The first and last runs always; every run of a small sweep, whose names must differ.
  std::set<std::string> names;
  const bool small = runs <= 64;
  for (std::size_t i = 0; i < runs; i = (small || i + 1 == runs) ? i + 1 : runs - 1) {
    const scene::SweepRun run = sweep.run(i);
    if (run.index != i || run.point >= sweep.points()) finding("a run's index or point is out of range");
    if (run.overrides.empty() || run.overrides.back() != "initial.seed=" + std::to_string(run.seed))
      finding("a run's overrides do not end with its seed");
    if (small && !names.insert(run.name).second) finding("two runs of a sweep share one folder name");
  }

  if (sweep.points() > 8) return 0;
  for (std::size_t p = 0; p < sweep.points(); ++p) {
    const std::filesystem::path scene = sweep.point_scene(p).lexically_normal();
    if (scene.parent_path() != folder || scene.filename().empty() || scene.filename() == "..") return 0;
  }
  const std::string state_key = "initial.state";
  for (const auto& axis : sweep.axes)
    if (axis.key == state_key) return 0;
  for (const auto& word : sweep.set)
    if (word.rfind(state_key + "=", 0) == 0) return 0;
  for (const auto& point : sweep.listed)
    for (const auto& word : point.words)
      if (word.rfind(state_key + "=", 0) == 0) return 0;
  try {
    const auto scenes = scene::check_sweep_scenes(sweep);
    if (scenes.size() != sweep.points()) finding("check_sweep_scenes returns a scene count other than the points'");
  } catch (const scene::SceneError&) {
  }
  return 0;
}
