#pragma once
// CollapseDetector: inelastic collapse, seen from the mean free path.
//
// In a collapse a group of disks collides ever more often, so collisions per
// unit simulated time diverge and the clock stalls. Once per re-origin window
// the mean free path over the window, sum_i |v_i| dt / (2 collisions), is
// compared with the smallest radius: a gas, however dense, keeps it at a fair
// fraction of the gaps between disks (about 0.03 diameters at area fraction
// 0.8); a collapse drives it to zero geometrically. A path a million times
// below the smallest radius is four orders of magnitude beyond any dense but
// healthy gas. Collisions with walls count as collisions (a bed settling on
// a floor collapses there too), and a window in which the clock did not move
// at all is a collapse whatever its count.
//
// A bed resting under gravity with the TC model is not collapsing, though
// its free path may be as short: its disks rattle at about g tc with gaps of
// about g tc^2, yet each collides only about once per tc. With gravity and
// tc > 0 a short free path is a collapse only when the disks also collide
// more than `tc_rate_limit` times per tc on average (a collapse drives that
// rate to infinity; the resting beds of the tests stay below 10).

#include <cstdint>

#include "granmovie/sim/simulation.hpp"

namespace granmovie::sim {

class CollapseDetector {
 public:
  static constexpr double threshold = 1e-6;  // mean free path / smallest radius
  static constexpr double tc_rate_limit = 1e3;  // contacts per disk per tc

  CollapseDetector() = default;
  // initial_free_time: Enskog's mean free time of the initial state (s), a scale for tc in the report.
  // resting_tc: tc (s) in a scene with gravity, where beds may rest; 0 otherwise.
  CollapseDetector(double smallest_radius, double initial_free_time, double resting_tc = 0, double disks = 1)
      : smallest_radius_(smallest_radius), initial_free_time_(initial_free_time), resting_tc_(resting_tc),
        disks_(disks) {}

  // At the end of a window of `window` s (local clock) with `collisions` in all
  // so far and sum_i |v_i| = speed_sum (m/s): true (and the report filled) on a collapse.
  bool check(std::int64_t collisions, double speed_sum, double window, double time);
  // The window starts anew (at a re-origin).
  void restart(std::int64_t collisions) { collisions_at_start_ = collisions; }

  const CollapseReport& report() const { return report_; }
  std::int64_t window_start() const { return collisions_at_start_; }
  double initial_free_time() const { return initial_free_time_; }

 private:
  double smallest_radius_ = 0, initial_free_time_ = 0, resting_tc_ = 0, disks_ = 1;
  std::int64_t collisions_at_start_ = 0;
  CollapseReport report_;
};

// Enskog's mean free time 1 / (2 n sigma <|v_rel|> g) for disks of the given
// radii, masses and kinetic energy in all, in a box of area `area` at area
// fraction nu: mean contact distance, <|v_rel|> = sqrt(pi T <1/m>), and
// Henderson's contact value g.
double enskog_free_time(double radius_sum, double inverse_mass_sum, double kinetic_energy, double count, double area,
                        double nu);

}  // namespace granmovie::sim
