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

// A bed in a 2 x 1 m box closed by walls at z = 0 and z = 1 m (x periodic,
// or closed too with side_walls): disks resting on the floor at `floor` m,
// one across the periodic x edge, a large one higher up; the floor offset
// (m) at this frame, and whether it is thermal.
inline Frame walled_bed(double floor, bool thermal_floor, bool side_walls) {
  Frame f = empty_frame(2.0, 1.0);
  const double x0 = side_walls ? 0.03 : 0.0;
  for (int k = 0; k < 12; ++k) add_disk(f, x0 + 0.06 + 0.15 * k, floor + 0.025, 0);
  if (!side_walls) add_disk(f, 1.99, floor + 0.025, 0);  // across the periodic edge
  add_disk(f, 0.7, floor + 0.2, 1);
  add_disk(f, 1.4, 0.95, 1);                           // touching the ceiling
  f.walls.resize(4);
  f.walls[0] = {true, floor, thermal_floor, !thermal_floor && floor > 0};
  f.walls[1] = {true, 0.0, false, false};
  if (side_walls) f.walls[2] = f.walls[3] = {true, 0.0, false, false};
  f.reservoir_z = {0.5};
  return f;
}

}  // namespace granmovie::test
