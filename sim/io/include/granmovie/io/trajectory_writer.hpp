#pragma once
// Trajectory files for other programs: stored frames written as GSD (HOOMD-blue's
// file format and "hoomd" schema: gsd.hoomd, OVITO, freud, HOOMD-blue) or as
// extended XYZ (OVITO). What each file holds, the GSD box shift and the
// units: docs/export.md.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "granmovie/frame.hpp"
#include "granmovie/io/error.hpp"

namespace granmovie::io {

enum class TrajectoryFormat { Gsd, Xyz };

// Both formats store lengths in millimetres (velocities in mm/s), times in s
// and masses in the run's mass units. Not metres: OVITO's XYZ reader takes a
// file whose coordinates all lie within [0, 1] for reduced coordinates and
// scales them by the cell, which would blow up any box under a metre; the
// GSD file uses the same unit so that the two exports agree.
inline constexpr double trajectory_millimetres_per_metre = 1000;

// From a file name's extension (.gsd, .xyz; any case), or nothing.
std::optional<TrajectoryFormat> trajectory_format_of(const std::filesystem::path& path);
// From a name ("gsd", "xyz"), or nothing.
std::optional<TrajectoryFormat> parse_trajectory_format(const std::string& name);

// What frames do not carry: the species' names and masses (mass units), one per
// entry of Frame::species_radius.
struct TrajectorySpecies {
  std::vector<std::string> names;
  std::vector<double> masses;
};

class TrajectoryWriter {
 public:
  virtual ~TrajectoryWriter() = default;
  // Appends a frame, stored with `step` as its step (the frame's index in the
  // run file). Every frame must have the first frame's particles and species.
  virtual void add(const Frame& frame, std::uint64_t step) = 0;
  // Completes the file (a GSD file's name list, index and header are written
  // here). A writer destroyed without finish() leaves a file no reader accepts
  // (GSD) or one cut after its last whole frame (XYZ).
  virtual void finish() = 0;
  virtual std::size_t frames() const = 0;
};

// Creates the file, new (O_CREAT | O_EXCL | O_NOFOLLOW): a file or link
// already at the name is unlinked first, never written through; a folder or
// special file there is refused. Throws IoError naming the file.
std::unique_ptr<TrajectoryWriter> open_trajectory(const std::filesystem::path& path, TrajectoryFormat format,
                                                  const TrajectorySpecies& species);
// XYZ on the standard output (written in order, so a pipe will do); GSD,
// whose header is written last, is refused.
std::unique_ptr<TrajectoryWriter> open_trajectory_on_stdout(TrajectoryFormat format, const TrajectorySpecies& species);

}  // namespace granmovie::io
