#include "series_recorder.hpp"

namespace granmovie::sim {

SeriesRecorder::SeriesRecorder(int species, bool tracking, double energy, bool walls, bool gravity)
    : tracking_(tracking), energy_(energy), walls_(walls), gravity_(gravity) {
  series_.species = species;
}

void SeriesRecorder::sample(bool record, double now, double origin, const std::vector<double>& temperature,
                            std::int64_t collisions, double area, double total_energy, double potential_energy) {
  integrate(now);
  if (record) {
    const double dt = now - start_;
    series_.time.push_back(origin + now);
    series_.temperature.insert(series_.temperature.end(), temperature.begin(), temperature.end());
    series_.collisions.push_back(collisions);
    // p = (1 / 2A) [<sum m v^2> + (1/dt) sum sigma J], the kinetic part averaged over the interval.
    series_.pressure.push_back((energy_integral_ + 0.5 * virial_) / (area * dt));
    if (walls_) {
      series_.wall_collisions.insert(series_.wall_collisions.end(), wall_collisions_.begin(), wall_collisions_.end());
      series_.wall_work.insert(series_.wall_work.end(), wall_work_.begin(), wall_work_.end());
    }
    if (gravity_) series_.potential_energy.push_back(potential_energy);
  }
  energy_ = total_energy;  // drop the rounding of the incremental updates
  energy_integral_ = 0;
  virial_ = 0;
  start_ = now;
}

void SeriesRecorder::restore(State state) {
  energy_ = state.energy;
  energy_integral_ = state.energy_integral;
  energy_time_ = state.energy_time;
  virial_ = state.virial;
  start_ = state.start;
  wall_collisions_ = state.wall_collisions;
  wall_work_ = state.wall_work;
  series_ = std::move(state.series);
}

}  // namespace granmovie::sim
