#pragma once
// SweepPlan: a sweep file turned into runs on disk — each run's folder under
// DIR/runs/, its run file, the scene text it must store, its cost, and what
// is there already. A run is planned when it is about to be made, never all
// at once: a sweep of a million runs holds the sweep file, point 0's scene
// and a batch of planned runs, not a million scenes (docs/sweeps.md).

#include <cstdint>
#include <deque>
#include <filesystem>
#include <string>
#include <vector>

#include "granmovie/io/run_file_status.hpp"
#include "granmovie/io/sweep_merge.hpp"
#include "granmovie/scene/sweep_file.hpp"
#include "run_job.hpp"

namespace granmovie::tools {

struct PlannedRun {
  scene::SweepRun run;
  std::filesystem::path folder, file;  // DIR/runs/NAME and its run file
  std::string scene_text;              // what a complete run.h5 of it stores
  double cost = 0;                     // disks x simulated seconds: longest first
  bool complete = false;               // a complete run file of this scene is there
  std::string error;                   // why the run cannot be made (its scene, or the file in its way)
};

struct SweepPlan {
  scene::SweepFile sweep;
  scene::SceneFile shape;  // point 0's scene: the species and bins every point shares
  std::filesystem::path dir;

  std::size_t runs() const { return sweep.runs(); }
  // Run r: its scene (SceneError naming the point) and what its folder holds.
  PlannedRun plan(std::size_t r) const;
  // The job that makes run r (quiet, replacing what an unfinished attempt left).
  RunJob job(const PlannedRun& run) const;
  io::SweepRunFiles run_files() const;
};

// Loads and validates the sweep file, point 0's scene and each value of each
// axis (with the other axes at their first values): SceneError naming the point.
SweepPlan make_sweep_plan(const std::filesystem::path& sweep_file, const std::filesystem::path& dir);

// The runs of a shard (index % shards == shard) still to make, planned a batch
// at a time, in the order of their indices, and longest first within a batch
// (a sweep of up to `batch` runs: longest first of all). Complete runs are
// skipped and counted.
class SweepQueue {
 public:
  SweepQueue(const SweepPlan& plan, std::size_t shard, std::size_t shards, std::size_t batch = 1024);
  // Plans the next batch now (the first, before anything runs: its errors end the sweep).
  void plan_batch();
  // The next run to make; false when there is none.
  bool next(PlannedRun& run);
  std::size_t in_shard() const { return in_shard_; }               // runs of the shard
  std::size_t complete_before() const { return complete_before_; }  // of those planned, complete already
  std::size_t planned() const { return planned_; }

 private:
  const SweepPlan& plan_;
  std::size_t shards_, batch_, next_index_, in_shard_, complete_before_ = 0, planned_ = 0;
  bool first_batch_ = true;
  std::deque<PlannedRun> ready_;
};

}  // namespace granmovie::tools
