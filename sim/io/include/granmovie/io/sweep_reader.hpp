#pragma once
// What the commands that read a sweep's merge (DIR/sweep.h5, docs/sweeps.md)
// need of it: its points, their runs' files, and the merged profiles, every
// dataset checked against the points, seeds, species and bins it declares.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "granmovie/io/error.hpp"

namespace granmovie::io {

// Whether PATH is an HDF5 file with format = "granmovie-sweep" (false for
// anything else, a missing file included).
bool is_sweep_file(const std::filesystem::path& path);

struct SweepProfiles {
  std::size_t points = 0, seeds = 0, species = 0, bins = 0;
  std::vector<std::string> overrides;        // [P] "key=value" words
  std::vector<std::int64_t> seed, complete;  // [P, K]
  std::vector<std::string> species_name;     // [S]
  std::vector<double> z;                     // [B] m; empty without profiles
  std::vector<double> density, density_error, temperature, temperature_error;  // [P, S, B]
  // The run file of point p's k-th seed: DIR/runs/pNN-sSEED/run.h5, as the
  // sweep names its folders (point numbers zero-padded to the last point's width).
  std::filesystem::path run_file(const std::filesystem::path& sweep_file, std::size_t p, std::size_t k) const;
};

// Throws IoError naming the file and dataset for a file that is not a sweep
// merge or does not have the shapes it declares.
SweepProfiles read_sweep_profiles(const std::filesystem::path& path);

}  // namespace granmovie::io
