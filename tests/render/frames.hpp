#pragma once
// Frames built by hand for the renderer tests.
#include "granmovie/frame.hpp"

namespace granmovie::test {

// A box of w x h m with the paper's two species colours.
inline Frame empty_frame(double w, double h) {
  Frame f;
  f.box = {w, h};
  f.species_radius = {0.025, 0.05};
  return f;
}

inline void add_disk(Frame& f, double x, double z, int species) {
  f.position.push_back({x, z});
  f.species.push_back(species);
}

// A few disks of each species, disks across each edge and one across a
// corner, and two reservoir lines; box 2 x 1 m (non-square).
inline Frame edge_cases() {
  Frame f = empty_frame(2.0, 1.0);
  add_disk(f, 0.5, 0.5, 0);
  add_disk(f, 0.8, 0.3, 1);
  add_disk(f, 1.2, 0.62, 0);
  add_disk(f, 1.5, 0.45, 1);
  add_disk(f, 0.01, 0.4, 1);    // across the left edge
  add_disk(f, 1.985, 0.7, 0);   // across the right edge
  add_disk(f, 1.0, 0.99, 1);    // across the top
  add_disk(f, 1.3, 0.012, 0);   // across the bottom
  add_disk(f, 1.99, 0.005, 1);  // across the bottom-right corner
  f.reservoir_z = {0.1875, 0.6875};
  return f;
}

}  // namespace granmovie::test
