#pragma once
// Parabolic flight: free flight under a uniform gravity g (m/s^2),
//   r(t) = r + v t + g t^2 / 2,   v(t) = v + g t,
// and the one question every crossing asks of it: when does a coordinate
// first reach a barrier (a cell edge, a band line, a static wall)?
//
// Only scenes with gravity use it (the event loop picks it once per run, see
// event_loop.hpp); straight flight stays in particles.hpp. A pair's relative
// motion is still straight (both disks fall alike), so pair contact times are
// those of contact_time with both disks brought to now
// (contact_times_under_gravity).

#include <Eigen/Core>
#include <cmath>

#include "granmovie/sim/collision.hpp"
#include "particles.hpp"

namespace granmovie::sim {

// The first time t >= 0 (s) at which a coordinate at distance d (m) from a
// barrier, moving toward it at w (m/s) and accelerated toward it at a
// (m/s^2), reaches it: the first root of d - w t - a t^2 / 2 = 0 at which it
// moves toward the barrier; never if it turns back first. Stable formulas
// (no difference of nearly equal numbers): 2d / (w + sqrt(w^2 + 2ad)) when
// w >= 0, (w' + sqrt(...)) / a with w' = -w when it first moves away.
// The stable rule at the barrier (d <= 0, within rounding): approaching
// (w > 0), it is there now; receding, it is taken as there (d = 0) and comes
// back after 2|w| / a if pulled back (a > 0), never otherwise; at rest there
// (w = 0) pulled into it, now.
inline double time_to_reach(double d, double w, double a) {
  if (d <= 0) {
    if (w > 0) return 0.0;
    if (a > 0) return w < 0 ? -2.0 * w / a : 0.0;
    return never;
  }
  if (a == 0) return w > 0 ? d / w : never;
  const double disc = w * w + 2.0 * a * d;
  if (disc < 0) return never;  // decelerated to a halt before the barrier
  if (w >= 0) return 2.0 * d / (w + std::sqrt(disc));
  return a > 0 ? (std::sqrt(disc) - w) / a : never;
}

// When a coordinate u in [lo, hi] (m) at velocity v and acceleration g first
// leaves the interval, and whether through hi (up).
struct Exit {
  double time = never;  // s from now
  bool up = false;
};
inline Exit first_exit(double u, double v, double g, double lo, double hi) {
  const double t_up = time_to_reach(hi - u, v, g);
  const double t_down = time_to_reach(u - lo, -v, -g);
  if (t_up <= t_down) return {t_up, true};
  return {t_down, false};
}

struct ParabolicFlight {
  Eigen::Vector2d g{0, 0};  // m/s^2

  // Particle k brought to the clock `now`: position and velocity.
  // (In the order of operations of contact_times_under_gravity, which
  // brings candidates to now the same way.)
  void advance(Kinematics& k, double now) const {
    const double dt = now - k.t;
    k.r = k.r + k.v * dt + (0.5 * dt * dt) * g;
    k.v = k.v + g * dt;
    k.t = now;
  }
  Eigen::Vector2d position_at(const Kinematics& k, double now) const {
    const double dt = now - k.t;
    return k.r + k.v * dt + (0.5 * dt * dt) * g;
  }
  Eigen::Vector2d velocity_at(const Kinematics& k, double now) const { return k.v + g * (now - k.t); }
};

}  // namespace granmovie::sim
