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
// healthy gas.

#include <cstdint>

#include "granmovie/sim/simulation.hpp"

namespace granmovie::sim {

class CollapseDetector {
 public:
  static constexpr double threshold = 1e-6;  // mean free path / smallest radius

  CollapseDetector() = default;
  // initial_free_time: Enskog's mean free time of the initial state (s), a scale for tc in the report.
  CollapseDetector(double smallest_radius, double initial_free_time)
      : smallest_radius_(smallest_radius), initial_free_time_(initial_free_time) {}

  // At the end of a window of `window` s (local clock) with `collisions` in all
  // so far and sum_i |v_i| = speed_sum (m/s): true (and the report filled) on a collapse.
  bool check(std::int64_t collisions, double speed_sum, double window, double time);
  // The window starts anew (at a re-origin).
  void restart(std::int64_t collisions) { collisions_at_start_ = collisions; }

  const CollapseReport& report() const { return report_; }
  std::int64_t window_start() const { return collisions_at_start_; }
  double initial_free_time() const { return initial_free_time_; }

 private:
  double smallest_radius_ = 0, initial_free_time_ = 0;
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
