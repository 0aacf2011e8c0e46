#pragma once
// The two trajectory writers behind open_trajectory (trajectory_writer.cpp).

#include "granmovie/io/trajectory_writer.hpp"

namespace granmovie::io::detail {

std::unique_ptr<TrajectoryWriter> make_gsd_writer(const std::filesystem::path& path, const TrajectorySpecies& species);
std::unique_ptr<TrajectoryWriter> make_xyz_writer(const std::filesystem::path& path, const TrajectorySpecies& species);

}  // namespace granmovie::io::detail
