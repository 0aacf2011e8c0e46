#pragma once
// SeriesRecorder: the time series of a run ([series]): per-species
// temperature at each sample, cumulative collisions, and the pressure over
// each interval,
//   p = (1 / 2A) [ int sum m |v|^2 dt / dt_interval + (1 / dt_interval) sum sigma_ij J_ij ],
// the kinetic part integrated exactly between events: the total kinetic
// energy is tracked through every velocity change (and re-summed at each
// sample, which drops the rounding of the increments). Only a scene with
// [series] pays for the tracking.

#include <array>
#include <cstdint>
#include <vector>

#include "granmovie/sim/observables.hpp"
#include "granmovie/sim/scene.hpp"

namespace granmovie::sim {

class SeriesRecorder {
 public:
  SeriesRecorder() = default;
  // tracking: whether the scene has [series]; energy: the initial total
  // (mass-unit (m/s)^2); walls, gravity: whether the scene has them.
  SeriesRecorder(int species, bool tracking, double energy, bool walls = false, bool gravity = false);

  bool tracking() const { return tracking_; }
  // A velocity change at local time now, changing the kinetic energy by delta.
  void change_energy(double now, double delta) {
    if (!tracking_) return;
    integrate(now);
    energy_ += delta;
  }
  // A collision: its energy loss and its virial sigma_ij J_ij.
  void collision(double now, double energy_loss, double virial) {
    if (tracking_) {
      integrate(now);
      energy_ -= energy_loss;
    }
    virial_ += virial;
  }
  // A contact with wall `side` that changed the disk's kinetic energy by work.
  void wall_contact(WallSide side, double work) {
    ++wall_collisions_[static_cast<std::size_t>(side)];
    wall_work_[static_cast<std::size_t>(side)] += work;
  }
  // A sample at local time now (absolute time = origin + now). The first one,
  // at the start of the recording, only opens the first interval.
  void sample(bool record, double now, double origin, const std::vector<double>& temperature,
              std::int64_t collisions, double area, double total_energy, double potential_energy = 0);
  // Rough disks: <I w^2> per species at the sample just recorded.
  void sample_rotation(const std::vector<double>& temperature) {
    series_.rotational_temperature.insert(series_.rotational_temperature.end(), temperature.begin(), temperature.end());
  }
  // The clock re-origin: local times move back by dt.
  void shift(double dt) {
    energy_time_ -= dt;
    start_ -= dt;
  }
  const Series& series() const { return series_; }

  // For checkpoints.
  struct State {
    double energy = 0, energy_integral = 0, energy_time = 0, virial = 0, start = 0;
    std::array<std::int64_t, wall_sides> wall_collisions{};
    std::array<double, wall_sides> wall_work{};
    Series series;
  };
  State state() const {
    return {energy_, energy_integral_, energy_time_, virial_, start_, wall_collisions_, wall_work_, series_};
  }
  void restore(State state);

 private:
  void integrate(double now) {
    energy_integral_ += energy_ * (now - energy_time_);
    energy_time_ = now;
  }

  bool tracking_ = false;
  double energy_ = 0;           // sum m v^2 / 2, tracked incrementally between samples
  double energy_integral_ = 0;  // int energy dt since the last sample
  double energy_time_ = 0;      // local clock of the last integral update
  double virial_ = 0;           // sum sigma_ij J_ij since the last sample
  double start_ = 0;            // local clock of the last sample
  bool walls_ = false, gravity_ = false;
  std::array<std::int64_t, wall_sides> wall_collisions_{};  // since t = 0, per wall
  std::array<double, wall_sides> wall_work_{};              // mass-unit (m/s)^2, since t = 0
  Series series_;
};

}  // namespace granmovie::sim
