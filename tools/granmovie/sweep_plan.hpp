#pragma once
// SweepPlan: a sweep file turned into runs on disk — each run's folder under
// DIR/runs/, its run file, the scene text it must store, its cost, and what
// is there already. The same on every rank of an MPI sweep (it depends only
// on the sweep file and the scenes).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "granmovie/io/sweep_merge.hpp"
#include "granmovie/scene/sweep_file.hpp"
#include "run_job.hpp"

namespace granmovie::tools {

struct PlannedRun {
  scene::SweepRun run;
  std::filesystem::path folder, file;  // DIR/runs/NAME and its run file
  std::string scene_text;              // what a complete run.h5 of it stores
  double cost = 0;                     // disks x simulated seconds: longest first
  io::RunState state = io::RunState::Missing;
};

struct SweepPlan {
  scene::SweepFile sweep;
  std::vector<scene::SceneFile> point_scenes;
  std::filesystem::path dir;
  std::vector<PlannedRun> runs;

  // The job that makes run r (quiet, replacing what an unfinished attempt left).
  RunJob job(std::size_t r) const;
  std::vector<io::SweepRunFile> run_files() const;
};

// Loads and validates the sweep and every point's scene (SceneError naming the
// point), and reads the state of each run's folder.
SweepPlan make_sweep_plan(const std::filesystem::path& sweep_file, const std::filesystem::path& dir);

// The runs to make now, longest first: not complete, and in the shard
// (index % shards == shard).
std::vector<std::size_t> runs_to_make(const SweepPlan& plan, std::size_t shard, std::size_t shards);

}  // namespace granmovie::tools
