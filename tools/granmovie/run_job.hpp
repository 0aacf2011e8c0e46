#pragma once
// RunJob: one run of a scene into its output folder, as `granmovie run` makes
// it and as each worker of a sweep makes it (in a process of its own, or in
// an MPI rank).

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "granmovie/scene/scene_file.hpp"

namespace granmovie::tools {

struct RunJob {
  std::filesystem::path scene;
  std::filesystem::path out_dir = ".";
  std::vector<std::string> overrides;  // --set table.key=value
  scene::Quality quality = scene::Quality::Paper;
  bool quiet = false;  // no progress line and no summary
  double progress_every = 60;  // s: a progress line this often where stdout is not a terminal; 0: never
  bool force = false;  // replace an earlier run's files in out_dir
  // Go on from out_dir's checkpoint (none: start afresh; a complete run: nothing to do).
  bool resume = false;
  // Another run writing out_dir: wait for it to end (a sweep retrying a run
  // whose stopped attempt is closing its files) rather than refuse.
  bool wait_for_folder = false;
  // A sweep's run: messages say how to start it over in the sweep's terms
  // (its folder removed), for a sweep has no --force.
  bool in_sweep = false;
};

// Runs the job; returns the exit code (0 done, 3 inelastic collapse, 128 +
// the signal when `stop` was set by one). Throws on bad input or I/O errors.
int run_scene(const RunJob& job, const std::atomic<bool>& stop);

}  // namespace granmovie::tools
