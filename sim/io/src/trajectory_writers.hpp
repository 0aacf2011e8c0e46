#pragma once
// The two trajectory writers behind open_trajectory (trajectory_writer.cpp),
// and the file they write: a descriptor of its own (a file made new, or the
// standard output), every write whole or an IoError with the reason.

#include "granmovie/files/output_files.hpp"
#include "granmovie/io/trajectory_writer.hpp"

namespace granmovie::io::detail {

class TrajectoryFile {
 public:
  TrajectoryFile(files::UniqueFd fd, std::filesystem::path name) : fd_(std::move(fd)), name_(std::move(name)) {}
  void write(const void* data, std::size_t bytes);
  void seek_to_start();  // to write a header last (a regular file only)
  void close();
  const std::filesystem::path& name() const { return name_; }

 private:
  [[noreturn]] void fail(int error) const;
  files::UniqueFd fd_;
  std::filesystem::path name_;
};

std::unique_ptr<TrajectoryWriter> make_gsd_writer(TrajectoryFile file, const TrajectorySpecies& species);
std::unique_ptr<TrajectoryWriter> make_xyz_writer(TrajectoryFile file, const TrajectorySpecies& species);

}  // namespace granmovie::io::detail
