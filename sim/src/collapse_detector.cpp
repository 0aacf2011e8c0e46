#include "collapse_detector.hpp"

#include <cmath>
#include <numbers>

namespace granmovie::sim {

bool CollapseDetector::check(std::int64_t collisions, double speed_sum, double window, double time) {
  const std::int64_t c = collisions - collisions_at_start_;
  if (window <= 0) {
    // A whole window of events without the clock moving: stalled (a disk
    // held at a wall by gravity with no speed left, collisions or not).
    report_ = {time, c, window, 0.0, initial_free_time_};
    return true;
  }
  if (c == 0) return false;
  const double free_path = speed_sum * window / (2.0 * static_cast<double>(c)) / smallest_radius_;
  if (free_path >= threshold) return false;
  if (resting_tc_ > 0 && static_cast<double>(c) * resting_tc_ / (disks_ * window) < tc_rate_limit) return false;
  report_ = {time, c, window, free_path, initial_free_time_};
  return true;
}

double enskog_free_time(double radius_sum, double inverse_mass_sum, double kinetic_energy, double count, double area,
                        double nu) {
  const double g = (1 - 7 * nu / 16) / ((1 - nu) * (1 - nu));
  const double speed = std::sqrt(std::numbers::pi * (kinetic_energy / count) * (inverse_mass_sum / count));
  return 1 / (2 * (count / area) * (2 * radius_sum / count) * speed * g);
}

}  // namespace granmovie::sim
