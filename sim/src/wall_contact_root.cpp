#include "wall_contact_root.hpp"

#include <algorithm>
#include <cmath>

#include "parabolic_flight.hpp"

namespace granmovie::sim {

WallRoot first_wall_contact(const VibratingGap& g, double horizon, double tolerance) {
  const double stroke = 2.0 * g.amplitude;
  const double curvature = std::abs(g.a) + g.amplitude * g.omega * g.omega;  // K >= |f''|
  // The least step when the gap is at contact and opening at rate 0: the
  // parabola bound keeps |f| within the tolerance over it.
  const double least_step = std::sqrt(2.0 * tolerance / curvature);
  double t = 0;
  for (int step = 0; step < wall_root_max_steps; ++step) {
    if (t > horizon) return {never, false};
    const double speed = g.w + g.a * t;                // toward the box edge, at t
    const double edge = g.d - (g.w + 0.5 * g.a * t) * t;  // the disk's edge from the box edge, at t
    if (edge > stroke + tolerance) {
      // Beyond the stroke: exactly when it comes within it, if ever.
      const double enter = time_to_reach(edge - stroke, speed, g.a);
      if (enter == never) return {never, false};
      if (enter > 0) {
        t += enter;
        continue;
      }
    }
    const double phase = g.psi + g.omega * t;
    const double f = edge - g.amplitude * (1.0 + std::sin(phase));
    const double rate = -speed - g.amplitude * g.omega * std::cos(phase);  // f'
    double s;
    if (f <= tolerance) {
      if (rate < 0) return {t, true};                 // closing at contact
      s = std::max(rate / curvature, least_step);      // opening: on to where the bound is highest
    } else {
      const double root = std::sqrt(rate * rate + 2.0 * curvature * f);
      s = rate <= 0 ? 2.0 * f / (root - rate) : (rate + root) / curvature;
    }
    t += s;
  }
  return {t, false};
}

}  // namespace granmovie::sim
