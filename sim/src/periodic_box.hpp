#pragma once
// The periodic box: wrapping into [0, length) and the minimum-image
// convention, written once for the whole core. Lengths in m.
//
// A pair of disks interacts through one periodic image only: the scene loader
// guarantees every side is at least 2 (a_i + a_j), so the nearest image is the
// only one within contact reach.

#include <Eigen/Core>
#include <cmath>

namespace granmovie::sim {

struct PeriodicBox {
  double width = 0, height = 0;  // m

  // x wrapped into [0, length): fmod is exact, so a position already inside
  // comes back unchanged; -tiny + length rounds to length, which wraps to 0.
  static double wrap(double x, double length) {
    x = std::fmod(x, length);
    if (x < 0) x += length;
    if (x >= length) x = 0;
    return x;
  }
  // The nearest image of a difference d of two coordinates in (-length, length).
  static double minimum_image(double d, double length) {
    if (d > 0.5 * length) return d - length;
    if (d < -0.5 * length) return d + length;
    return d;
  }

  Eigen::Vector2d wrap(const Eigen::Vector2d& r) const { return {wrap(r.x(), width), wrap(r.y(), height)}; }
  Eigen::Vector2d minimum_image(const Eigen::Vector2d& d) const {
    return {minimum_image(d.x(), width), minimum_image(d.y(), height)};
  }
  double area() const { return width * height; }
};

}  // namespace granmovie::sim
