#pragma once
// The merged file of a sweep, DIR/sweep.h5 (docs/sweeps.md): per point, the
// mean over its seeds of every profile and its standard error over seeds
// (std with ddof 1 / sqrt(K)), from the complete run files in DIR/runs/.
// Built in a fixed order (point, then seed) from the run files alone, so it is
// bit-identical whatever the number of workers or the order runs finished in.
// Written as sweep.h5.partial and renamed.

#include <filesystem>
#include <string>
#include <vector>

#include "granmovie/io/error.hpp"
#include "granmovie/scene/sweep_file.hpp"

namespace granmovie::io {

inline constexpr int sweep_format_version = 1;

// Where a run of a sweep stands, from its folder.
enum class RunState {
  Missing,   // no run file
  Partial,   // only a run.h5.partial (stopped, failed, or still running)
  Complete,  // run.h5 with complete = 1, of exactly this run's scene
  Foreign,   // run.h5 of another scene (the sweep file changed)
};
// expected_scene: the scene text the run must have stored.
RunState run_state(const std::filesystem::path& run_file, const std::string& expected_scene);

struct SweepMerge {
  std::size_t runs = 0, complete = 0;  // runs of the sweep, and how many were merged
  std::filesystem::path written;
};

// What merge_sweep needs to know of each run: its run file and the scene text
// it must have stored (with the run's overrides and seed).
struct SweepRunFile {
  std::filesystem::path path;
  std::string scene;
};

// scenes: one per point (check_sweep_scenes); runs[r]: run r of the sweep.
// workers and wall_seconds go to /stats only. Throws IoError.
SweepMerge merge_sweep(const scene::SweepFile& sweep, const std::vector<scene::SceneFile>& scenes,
                       const std::vector<SweepRunFile>& runs, const std::filesystem::path& out, int workers,
                       double wall_seconds);

}  // namespace granmovie::io
