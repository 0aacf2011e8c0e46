#include "series_recorder.hpp"

namespace granmovie::sim {

SeriesRecorder::SeriesRecorder(int species, bool tracking, double energy) : tracking_(tracking), energy_(energy) {
  series_.species = species;
}

void SeriesRecorder::sample(bool record, double now, double origin, const std::vector<double>& temperature,
                            std::int64_t collisions, double area, double total_energy) {
  integrate(now);
  if (record) {
    const double dt = now - start_;
    series_.time.push_back(origin + now);
    series_.temperature.insert(series_.temperature.end(), temperature.begin(), temperature.end());
    series_.collisions.push_back(collisions);
    // p = (1 / 2A) [<sum m v^2> + (1/dt) sum sigma J], the kinetic part averaged over the interval.
    series_.pressure.push_back((energy_integral_ + 0.5 * virial_) / (area * dt));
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
  series_ = std::move(state.series);
}

}  // namespace granmovie::sim
