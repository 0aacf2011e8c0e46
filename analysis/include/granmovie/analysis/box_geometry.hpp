#pragma once
// The box a frame's disks live in, as the measurements see it: its sides,
// which directions are periodic (a side with a wall, on either end, is
// not), and the minimum image along the periodic ones.

#include <array>

#include "granmovie/frame.hpp"

namespace granmovie::analysis {

struct BoxGeometry {
  double width = 0, height = 0;              // m
  bool periodic_x = true, periodic_z = true;  // false along sides closed by walls

  // The frame's box (AnalysisError for a box without a positive finite area).
  static BoxGeometry of(const Frame& frame);
  // Whether x and z are periodic: not along sides closed by walls, at either
  // end (Frame::walls). The one rule of the measurements and of the
  // renderer's colour by cluster.
  struct Periodic {
    bool x = true, z = true;
  };
  static Periodic periodic(const Frame& frame);
  double area() const { return width * height; }
  // The largest distance a pair scan may reach: below half of each periodic
  // side (so that the minimum image is the only image within reach), and
  // below each walled side.
  double reach_limit() const;
  // dx (m) brought to its minimum image along x when x is periodic.
  double image_x(double dx) const { return periodic_x ? image(dx, width) : dx; }
  double image_z(double dz) const { return periodic_z ? image(dz, height) : dz; }

 private:
  // Positions lie in [0, side), so |d| < side and one shift suffices.
  static double image(double d, double side) {
    if (d > 0.5 * side) return d - side;
    if (d < -0.5 * side) return d + side;
    return d;
  }
};

}  // namespace granmovie::analysis
