#pragma once
// RunWriter: the HDF5 run file of DESIGN.md section 3, written as the run goes.
//
// The file is created as "<name>.partial" and renamed to its final name only by
// finish(): a run that fails or is stopped never leaves a file that looks
// complete. Frames are appended to extendable datasets, so memory does not grow
// with the number of frames. A stopped run can still be closed cleanly
// (finish(..., complete = false)): the file stays readable, keeps its
// ".partial" name and carries complete = 0.

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "granmovie/frame.hpp"
#include "granmovie/sim/observables.hpp"
#include "granmovie/sim/run_stats.hpp"
#include "granmovie/sim/scene.hpp"

namespace granmovie::io {

struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr int format_version = 1;
std::string program_version();

class RunWriter {
 public:
  // species: per particle, as the simulation holds them.
  RunWriter(const std::filesystem::path& path, const sim::Scene& scene, const std::vector<std::int32_t>& species);
  ~RunWriter();
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  void write_frame(const Frame& frame);
  // Writes profiles, series and statistics, closes the file and, when
  // complete, moves it to its final name. Returns the path written.
  std::filesystem::path finish(const sim::Profiles& profiles, const sim::Series& series, const sim::RunStats& stats,
                               bool complete);

  const std::filesystem::path& partial_path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace granmovie::io
