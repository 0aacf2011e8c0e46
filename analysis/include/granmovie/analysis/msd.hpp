#pragma once
// The mean squared displacement per species from the first frame added,
// MSD_a(t) = < |r_i(t) - r_i(t0)|^2 > over the disks i of species a (Allen &
// Tildesley, Computer Simulation of Liquids, 2nd ed., 2017, section 8.2),
// with the positions unwrapped across the periodic box: each step from one
// frame to the next is taken as its minimum image. That assumes every disk
// moves less than half a periodic side between frames; a step longer than
// that would be counted short by a side, and nothing in two positions can
// tell. What is known is checked: the longest step taken (as a share of
// half the side), and, where frames carry velocities, the farthest a disk
// at the larger of its two speeds could fly between them. Either at half a
// side or more makes `trusted` false, and the MSD should not be used (store
// frames more often).

#include <array>
#include <cstdint>
#include <vector>

#include "granmovie/frame.hpp"

namespace granmovie::analysis {

struct Msd {
  std::size_t species = 0;
  std::vector<double> time;   // [F] s since the first frame
  std::vector<double> value;  // [F, S] row-major, m^2
  // The longest minimum-image step between consecutive frames, and the
  // longest flight at the frames' speeds, each over half the periodic side
  // along its direction (0 without periodic sides; the flight 0 without
  // velocities).
  double longest_step = 0, longest_flight = 0;
  bool trusted() const { return longest_step < 1 && longest_flight < 1; }
};

class MsdAccumulator {
 public:
  void add(const Frame& frame);  // AnalysisError for frames of other disks, or out of time order
  Msd result() const;

 private:
  Msd msd_;
  Frame previous_;
  double t0_ = 0;  // s, the first frame's time
  std::vector<std::array<double, 2>> unwrapped_, origin_;
  std::vector<double> per_species_;  // disks of each species
};

Msd mean_squared_displacement(const std::vector<Frame>& frames);

}  // namespace granmovie::analysis
