#include "sweep_plan.hpp"

#include <algorithm>

#include "commands.hpp"

namespace granmovie::tools {

RunJob SweepPlan::job(std::size_t r) const {
  RunJob job;
  job.scene = runs[r].run.scene;
  job.out_dir = runs[r].folder;
  job.overrides = runs[r].run.overrides;
  job.quality = sweep.quality;
  job.quiet = true;
  job.force = true;   // what an unfinished attempt left is replaced,
  job.resume = true;  // or continued from its checkpoint
  job.wait_for_folder = true;
  job.in_sweep = true;
  return job;
}

std::vector<io::SweepRunFile> SweepPlan::run_files() const {
  std::vector<io::SweepRunFile> files;
  for (const auto& r : runs) files.push_back({r.file, r.scene_text});
  return files;
}

SweepPlan make_sweep_plan(const std::filesystem::path& sweep_file, const std::filesystem::path& dir) {
  SweepPlan plan;
  plan.sweep = scene::load_sweep_file(sweep_file);
  plan.point_scenes = scene::check_sweep_scenes(plan.sweep);
  plan.dir = dir;
  const auto& sweep = plan.sweep;
  for (std::size_t r = 0; r < sweep.runs(); ++r) {
    PlannedRun p;
    p.run = sweep.run(r);
    // The run's own scene (its seed changes the stored text); the points'
    // scenes were validated already, so this cannot fail but for the seed.
    const scene::SceneFile file = scene::load_scene_file(p.run.scene, p.run.overrides, sweep.quality);
    p.folder = dir / "runs" / p.run.name;
    p.file = p.folder / file.output.hdf5;
    p.scene_text = file.text;
    p.cost = static_cast<double>(file.physics.particle_count()) * file.physics.end_time();
    p.state = io::run_state(p.file, p.scene_text);
    if (p.state == io::RunState::Foreign)
      throw UsageError(p.file.string() + " holds a run of another scene than this sweep's run " + p.run.name +
                       " (the sweep file changed since): use another -o folder, or remove " + (dir / "runs").string());
    plan.runs.push_back(std::move(p));
  }
  return plan;
}

std::vector<std::size_t> runs_to_make(const SweepPlan& plan, std::size_t shard, std::size_t shards) {
  std::vector<std::size_t> todo;
  for (std::size_t r = 0; r < plan.runs.size(); ++r)
    if (r % shards == shard && plan.runs[r].state != io::RunState::Complete) todo.push_back(r);
  std::stable_sort(todo.begin(), todo.end(),
                   [&](std::size_t a, std::size_t b) { return plan.runs[a].cost > plan.runs[b].cost; });
  return todo;
}

}  // namespace granmovie::tools
