#pragma once
// Results the simulation measures while it runs (docs/run-file.md gives their layout on disk).

#include <cstdint>
#include <vector>

namespace granmovie::sim {

// Per-species profiles over horizontal bins, [species][bin], flattened row-major.
struct Profiles {
  int species = 0, bins = 0;
  std::vector<double> z;                    // bin centres (m)
  std::vector<double> density;              // <n_k(bin)> / N_k * bins  (1 = uniform)
  std::vector<double> density_error;        // standard error from block averaging
  std::vector<double> temperature;          // <m_k |v|^2 / 2> of species k in the bin
  std::vector<double> temperature_error;
  // Rough disks (empty otherwise): <I w^2> of species k in the bin, and its block error.
  std::vector<double> rotational_temperature;
  std::vector<double> rotational_temperature_error;
  // The density of each block, [block][species][bin]: lets a reader re-block
  // (merge neighbours) to check that the blocks outlast the correlation time.
  std::vector<double> density_blocks;
  std::int64_t samples = 0;
  int blocks = 0;
};

// Time series, one row per [series] interval.
struct Series {
  int species = 0;
  std::vector<double> time;                 // s
  std::vector<double> temperature;          // [M][species] at the sample time
  std::vector<std::int64_t> collisions;     // cumulative since t = 0
  std::vector<double> pressure;             // over the interval ending at the sample time
  // With walls (empty otherwise): [M][4] in WallSide order (bottom, top,
  // left, right), cumulative since t = 0, zeros for absent walls. wall_work
  // is the change of the disks' kinetic energy at that wall's contacts.
  std::vector<std::int64_t> wall_collisions;
  std::vector<double> wall_work;
  // With gravity (empty otherwise): sum of -m g.r over the disks at the
  // sample time (the zero at the origin of the box), mass-unit m^2/s^2.
  std::vector<double> potential_energy;
  // Rough disks (empty otherwise): [M][species], <I w^2> of each species at
  // the sample time, mass-unit (m/s)^2 (one rotational degree of freedom).
  std::vector<double> rotational_temperature;
};

}  // namespace granmovie::sim
