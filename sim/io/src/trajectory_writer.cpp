#include "granmovie/io/trajectory_writer.hpp"

#include <algorithm>
#include <cctype>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "trajectory_writers.hpp"

namespace granmovie::io {

std::optional<TrajectoryFormat> parse_trajectory_format(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower == "gsd") return TrajectoryFormat::Gsd;
  if (lower == "xyz") return TrajectoryFormat::Xyz;
  return std::nullopt;
}

std::optional<TrajectoryFormat> trajectory_format_of(const std::filesystem::path& path) {
  const std::string extension = path.extension().string();
  if (extension.size() < 2) return std::nullopt;
  return parse_trajectory_format(extension.substr(1));
}

namespace detail {

void TrajectoryFile::fail(int error) const {
  throw IoError(name_.string() + ": writing failed: " + std::strerror(error));
}

void TrajectoryFile::write(const void* data, std::size_t bytes) {
  const auto* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::write(fd_.get(), p, bytes);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(errno);
    p += n;
    bytes -= static_cast<std::size_t>(n);
  }
}

void TrajectoryFile::seek_to_start() {
  if (lseek(fd_.get(), 0, SEEK_SET) != 0) fail(errno);
}

void TrajectoryFile::close() {
  if (const int error = fd_.close(); error != 0) fail(error);
}

}  // namespace detail

std::unique_ptr<TrajectoryWriter> open_trajectory(const std::filesystem::path& path, TrajectoryFormat format,
                                                  const TrajectorySpecies& species) {
  files::UniqueFd fd;
  try {
    fd = files::create_new_file(path);
  } catch (const files::FileError& e) {
    throw IoError(e.what());
  }
  detail::TrajectoryFile file(std::move(fd), path);
  if (format == TrajectoryFormat::Gsd) return detail::make_gsd_writer(std::move(file), species);
  return detail::make_xyz_writer(std::move(file), species);
}

std::unique_ptr<TrajectoryWriter> open_trajectory_on_stdout(TrajectoryFormat format, const TrajectorySpecies& species) {
  // The header, written last, points at the index at the end: no pipes.
  if (format == TrajectoryFormat::Gsd)
    throw IoError("standard output: a GSD file must be a regular file (its header is written last); use --format xyz");
  files::UniqueFd fd(fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3));
  if (!fd) throw IoError(std::string("standard output: ") + std::strerror(errno));
  return detail::make_xyz_writer(detail::TrajectoryFile(std::move(fd), "standard output"), species);
}

}  // namespace granmovie::io
