#pragma once
// RunWriter: the HDF5 run file of docs/run-file.md, written as the run goes.
//
// The file is created as "<name>.partial" and renamed to its final name only by
// finish(): a run that fails or is stopped never leaves a file that looks
// complete. Frames are appended to extendable datasets, so memory does not grow
// with the number of frames. A stopped run can still be closed cleanly
// (finish(..., complete = false)): the file stays readable, keeps its
// ".partial" name and carries complete = 0. After a write error, close() (or
// the destructor) still closes the file, so the frames written before the
// error stay readable.

#include <filesystem>
#include <memory>
#include <string>

#include "granmovie/frame.hpp"
#include "granmovie/io/error.hpp"
#include "granmovie/scene/scene_file.hpp"
#include "granmovie/sim/observables.hpp"
#include "granmovie/sim/run_stats.hpp"

namespace granmovie::io {

inline constexpr int format_version = 1;
std::string program_version();

class RunWriter {
 public:
  // species: per particle, as the simulation holds them. Throws IoError.
  // disk_radius (m), disk_mass (mass units): each disk's, in a scene with a
  // radius spread (Frame::disk_radius, disk_mass); empty: its species'.
  RunWriter(const std::filesystem::path& path, const scene::SceneFile& scene, const std::vector<std::int32_t>& species,
            const std::vector<double>& disk_radius = {}, const std::vector<double>& disk_mass = {});
  // Reopens the ".partial" file of a stopped run to go on from a checkpoint:
  // checks it holds the same scene, cuts the frames back to those the
  // checkpoint had, and removes what the stop wrote at the end.
  struct Resume {
    std::uint64_t frames = 0;
    std::int64_t resumes = 0;  // recorded as the root attribute "resumes"
  };
  RunWriter(const std::filesystem::path& path, const scene::SceneFile& scene, const Resume& resume);
  ~RunWriter();  // closes the file if finish() did not (errors swallowed)
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  void write_frame(const Frame& frame);
  // Writes profiles, series and statistics, closes the file and, when
  // complete, moves it to its final name. Returns the path written.
  std::filesystem::path finish(const sim::Profiles& profiles, const sim::Series& series, const sim::RunStats& stats,
                               bool complete);
  // Closes the file as it is (after an error), keeping its ".partial" name. Never throws.
  void close() noexcept;

  // Everything written so far on the disk (for a checkpoint).
  void sync();
  const std::filesystem::path& partial_path() const;
  std::size_t frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace granmovie::io
