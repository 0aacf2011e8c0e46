#include "sweep_plan.hpp"

#include <algorithm>
#include <utility>

#include "commands.hpp"

namespace granmovie::tools {

PlannedRun SweepPlan::plan(std::size_t r) const {
  PlannedRun p;
  p.run = sweep.run(r);
  p.folder = dir / "runs" / p.run.name;
  try {
    const scene::SceneFile file = scene::load_sweep_run(sweep, p.run, &shape);
    p.file = p.folder / file.output.hdf5;
    p.scene_text = file.text;
    p.cost = static_cast<double>(file.physics.particle_count()) * file.physics.end_time();
  } catch (const scene::SceneError& e) {
    p.error = e.what();
    return p;
  }
  const io::RunFileStatus status = io::run_file_status(p.file);
  p.complete = status.complete_run_of(p.scene_text);
  if (status.kind == io::RunFileKind::Complete && !p.complete)
    p.error = p.file.string() + " holds a run of another scene than this sweep's run " + p.run.name +
              " (the sweep file changed since): use another -o folder, or remove " + (dir / "runs").string();
  else if (status.kind == io::RunFileKind::NotRunFile)
    p.error = p.file.string() + " is not a granmovie run file (" + status.reason +
              "): the sweep does not replace it; remove it, or use another -o folder";
  // A damaged or incomplete run file is the sweep's own, left by a failed
  // attempt: the run is made anew.
  return p;
}

RunJob SweepPlan::job(const PlannedRun& run) const {
  RunJob job;
  job.scene = run.run.scene;
  job.out_dir = run.folder;
  job.overrides = run.run.overrides;
  job.quality = sweep.quality;
  job.quiet = true;
  job.force = true;   // what an unfinished or damaged attempt left is replaced,
  job.resume = true;  // or continued from its checkpoint
  job.wait_for_folder = true;
  job.in_sweep = true;
  return job;
}

io::SweepRunFiles SweepPlan::run_files() const {
  return [this](std::size_t r) {
    const PlannedRun p = plan(r);
    if (!p.error.empty() && p.file.empty()) throw io::IoError(p.error);
    return io::SweepRunFile{p.file, p.scene_text};
  };
}

SweepPlan make_sweep_plan(const std::filesystem::path& sweep_file, const std::filesystem::path& dir) {
  SweepPlan plan;
  plan.sweep = scene::load_sweep_file(sweep_file);
  plan.dir = dir;
  const auto& sweep = plan.sweep;
  plan.shape = scene::load_sweep_run(sweep, sweep.run(0), nullptr);
  // Each value of each axis once, the other axes at their first values: a
  // wrong value is found before anything runs, whatever the sweep's size.
  std::size_t stride = sweep.grid_points();
  for (const auto& axis : sweep.axes) {
    stride /= axis.values.size();
    for (std::size_t v = 1; v < axis.values.size(); ++v)
      scene::load_sweep_run(sweep, sweep.run(v * stride * sweep.seeds.size()), &plan.shape);
  }
  // And each [[points]] table (a few, written by hand).
  for (std::size_t p = std::max<std::size_t>(sweep.grid_points(), 1); p < sweep.points(); ++p)
    scene::load_sweep_run(sweep, sweep.run(p * sweep.seeds.size()), &plan.shape);
  return plan;
}

SweepQueue::SweepQueue(const SweepPlan& plan, std::size_t shard, std::size_t shards, std::size_t batch)
    : plan_(plan), shards_(shards), batch_(batch), next_index_(shard),
      in_shard_(plan.runs() > shard ? (plan.runs() - shard + shards - 1) / shards : 0) {}

void SweepQueue::plan_batch() {
  std::vector<PlannedRun> batch;
  const bool first = std::exchange(first_batch_, false);
  for (; batch.size() < batch_ && next_index_ < plan_.runs(); next_index_ += shards_) {
    PlannedRun p = plan_.plan(next_index_);
    ++planned_;
    if (p.complete) {
      ++complete_before_;
      continue;
    }
    // The first batch is planned before anything runs: a run that cannot be
    // made ends the sweep there, leaving nothing made. Later, it is that
    // run's failure (its log.txt says why).
    if (!p.error.empty() && first) throw UsageError(p.error);
    batch.push_back(std::move(p));
  }
  std::stable_sort(batch.begin(), batch.end(), [](const PlannedRun& a, const PlannedRun& b) { return a.cost > b.cost; });
  for (auto& p : batch) ready_.push_back(std::move(p));
}

bool SweepQueue::next(PlannedRun& run) {
  while (ready_.empty() && next_index_ < plan_.runs()) plan_batch();
  if (ready_.empty()) return false;
  run = std::move(ready_.front());
  ready_.pop_front();
  return true;
}

}  // namespace granmovie::tools
