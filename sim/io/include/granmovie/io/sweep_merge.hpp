#pragma once
// The merged file of a sweep, DIR/sweep.h5 (docs/sweeps.md): per point, the
// mean over its seeds of every profile and its standard error over seeds
// (std with ddof 1 / sqrt(K)), from the complete run files in DIR/runs/.
// Built in a fixed order (point, then seed) from the run files alone, so it is
// bit-identical whatever the number of workers or the order runs finished in.
// Written as sweep.h5.partial and renamed.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "granmovie/io/error.hpp"
#include "granmovie/scene/sweep_file.hpp"

namespace granmovie::io {

inline constexpr int sweep_format_version = 1;

struct SweepMerge {
  std::size_t runs = 0, complete = 0;  // runs of the sweep, and how many were merged
  std::filesystem::path written;
};

// What merge_sweep needs to know of each run: its run file and the scene text
// it must have stored (with the run's overrides and seed). Asked for one run
// at a time, so that a sweep of a million runs never holds a million scenes.
struct SweepRunFile {
  std::filesystem::path path;
  std::string scene;
};
using SweepRunFiles = std::function<SweepRunFile(std::size_t run)>;

// shape: point 0's scene (the species and profile bins every point shares);
// runs(r): run r of the sweep. Runs without a complete run file are left out
// (complete = 0 in the merged file). Throws IoError naming the run file for a
// damaged run (a dataset missing or broken: the next sweep makes it anew) or a
// run of another scene, and when no run at all is complete (nothing to merge,
// no file written). workers and wall_seconds go to /stats only.
SweepMerge merge_sweep(const scene::SweepFile& sweep, const scene::SceneFile& shape, const SweepRunFiles& runs,
                       const std::filesystem::path& out, int workers, double wall_seconds);

}  // namespace granmovie::io
