#pragma once
// The first contact of a disk with a vibrating wall: the first root of the
// gap between the disk's edge and the wall's surface,
//   f(t) = d - w t - a t^2 / 2 - A (1 + sin(psi + omega t)),
// d the distance (m) from the disk's edge to the box edge behind the wall,
// w (m/s) and a (m/s^2) the disk's velocity and acceleration toward that
// edge, A (m) the amplitude, omega (rad/s) and psi (rad) the wall's angular
// frequency and phase at t = 0. A transcendental equation: no closed form.
//
// Never past a contact: |f''| <= K = |a| + A omega^2, so from a time t where
// the gap is f > 0 and its rate f', the gap stays above the parabola
// f + f' s - K s^2 / 2 for every step s, and cannot close before that
// parabola's first positive root. Stepping from root to root (as DynamO's
// oscillating plate does with its bound on the second derivative) therefore
// never crosses a root, and near a simple root each step is a Newton step
// from the safe side (convergence quadratic). Where the disk's edge is beyond
// the wall's whole stroke (more than 2A from the box edge) the wall cannot be
// met, and the step is the exact time to come within the stroke instead.
// A contact is the first time the gap is within `tolerance` (rounding) while
// closing (f' < 0); at contact and opening, the disk is leaving: stepped on.
// Cost: a sine and a cosine per step, a few steps per contact; a grazing
// approach may need many, so after `max_steps` the search stops and returns
// how far it safely got (the event loop looks again from there).

#include "granmovie/sim/collision.hpp"

namespace granmovie::sim {

struct WallRoot {
  double time = never;  // s from now: the contact, or how far the gap is known to stay open
  bool contact = false;
};

struct VibratingGap {
  double d = 0, w = 0, a = 0;                   // the disk: m, m/s, m/s^2 (toward the box edge)
  double amplitude = 0, omega = 0, psi = 0;    // the wall: m, rad/s, rad
};

inline constexpr int wall_root_max_steps = 64;

// The first contact within [0, horizon] s (never when none comes before the
// horizon); `tolerance` (m): a gap that small is a contact.
WallRoot first_wall_contact(const VibratingGap& gap, double horizon, double tolerance);

}  // namespace granmovie::sim
