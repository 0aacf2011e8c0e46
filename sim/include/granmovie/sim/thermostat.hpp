#pragma once
// The heat-reservoir rule, Eqs. (2)-(4) of the paper: the speed is redrawn and
// the direction kept, v' = +- v_T v/|v|, with v_T = sqrt(vx^2 + vy^2) and
//   vx = sqrt(-vbar^2 ln r2) cos(2 pi r1),  vy = sqrt(-vbar^2 ln r2) sin(2 pi r1),
//   vbar = sqrt(2 T / m).
// Since cos^2 + sin^2 = 1, v_T = vbar sqrt(-ln r2) exactly: the Box-Muller pair's
// norm does not depend on r1, so only r2 is drawn. v_T is Rayleigh distributed,
// P(v_T > u) = exp(-u^2 / vbar^2), with <m v_T^2 / 2> = T.

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "granmovie/sim/random.hpp"
#include "granmovie/sim/scene.hpp"

namespace granmovie::sim {

inline double thermal_speed(double temperature, double mass, Rng& rng) {
  const double vbar_squared = 2.0 * temperature / mass;
  return std::sqrt(-vbar_squared * std::log(rng.uniform_open_zero()));
}

// Eq. (2). A particle at rest gets a uniformly random direction.
inline Eigen::Vector2d thermal_kick(const Eigen::Vector2d& v, double temperature, double mass, SignMode sign,
                                    Rng& rng) {
  const double speed = thermal_speed(temperature, mass, rng);
  double s = 1.0;
  if (sign == SignMode::Reverse || (sign == SignMode::Random && rng.coin())) s = -1.0;
  const double norm = v.norm();
  if (norm > 0.0) return (s * speed / norm) * v;
  const double angle = 2.0 * std::numbers::pi * rng.uniform();
  return speed * Eigen::Vector2d(std::cos(angle), std::sin(angle));
}

}  // namespace granmovie::sim
