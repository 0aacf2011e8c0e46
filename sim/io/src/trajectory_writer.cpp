#include "granmovie/io/trajectory_writer.hpp"

#include <algorithm>
#include <cctype>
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

std::unique_ptr<TrajectoryWriter> open_trajectory(const std::filesystem::path& path, TrajectoryFormat format,
                                                  const TrajectorySpecies& species) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw IoError(path.string() + ": is a folder");
  if (format == TrajectoryFormat::Gsd) {
    // The header, written last, points at the index at the end: no pipes.
    if (std::filesystem::exists(path, error) && !std::filesystem::is_regular_file(path, error))
      throw IoError(path.string() + ": a GSD file must be a regular file (its header is written last)");
    return detail::make_gsd_writer(path, species);
  }
  return detail::make_xyz_writer(path, species);
}

}  // namespace granmovie::io
