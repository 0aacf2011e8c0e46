#pragma once
// RunReader: reads a run file written by RunWriter. The scene is parsed back
// from the text stored in the file (with optional --set overrides, e.g. of
// [render] keys), so a stored run needs nothing else to be re-rendered. Every
// dataset is checked against the stored scene (the number of disks, species
// and bins, ranks and shapes, species indices) before it is used, and never
// read beyond what the file stores: a damaged or inconsistent file is an
// IoError naming the dataset, never a wrong picture.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "granmovie/frame.hpp"
#include "granmovie/io/error.hpp"
#include "granmovie/scene/scene_file.hpp"
#include "granmovie/sim/observables.hpp"
#include "granmovie/sim/run_stats.hpp"

namespace granmovie::io {

class RunReader {
 public:
  explicit RunReader(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});
  ~RunReader();
  RunReader(const RunReader&) = delete;
  RunReader& operator=(const RunReader&) = delete;

  const scene::SceneFile& scene() const;
  // False for the ".partial" file of a stopped or failed run (attribute complete = 0).
  bool complete() const;
  std::size_t particle_count() const;
  const std::vector<double>& frame_times() const;
  Frame frame(std::size_t index) const;
  sim::Profiles profiles() const;  // bins = 0 when the run has none
  sim::Series series() const;      // empty when the run has none
  // The counters of /stats (zero when the file has none: a run that failed).
  sim::RunStats stats() const;
  // The scene text as stored (with the run's --set overrides applied).
  const std::string& stored_scene() const;
  // Whether the file holds a group or dataset at this path ("stats", "profiles/density").
  bool has(const std::string& name) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Frame K of a run file (nullopt: the last) as a state for
// `[initial] state = "RUN.h5"`: scene::set_run_state_reader(read_run_state).
// Throws IoError naming the file.
scene::StoredState read_run_state(const std::filesystem::path& run_file, std::optional<std::int64_t> frame);

}  // namespace granmovie::io
