#pragma once
// Density and temperature profiles of one frame, per species, in horizontal
// bins over the box height, defined as the run file's (docs/run-file.md):
// density = n_k(bin) / N_k * bins (1 = uniform), temperature = the mean of
// m |v|^2 / 2 over the bin's disks (NaN where the bin has none). And their
// running sums over the frames of a sequence, whose mean pools the frames
// as the simulation's profiles pool their samples.

#include <vector>

#include "granmovie/frame.hpp"

namespace granmovie::render::detail {

struct ProfileSums {
  int species = 0, bins = 0;
  long long frames = 0;
  std::vector<double> count, energy;  // [species * bins + bin], summed over frames
  std::vector<double> total;          // per species: its disks, summed over frames

  void clear(int species_count, int bin_count);
  void add(const ProfileSums& frame);  // another frame's sums (same shape)
  double density(int s, int b) const;
  double temperature(int s, int b) const;
};

// One frame's counts and energies (frames = 1). Energies need velocities
// and masses; without them every temperature is NaN.
void frame_profiles(const Frame& frame, int bins, ProfileSums& out);

}  // namespace granmovie::render::detail
