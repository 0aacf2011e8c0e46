#include "granmovie/analysis/msd.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "granmovie/analysis/box_geometry.hpp"
#include "granmovie/analysis/error.hpp"

namespace granmovie::analysis {

void MsdAccumulator::add(const Frame& f) {
  const BoxGeometry box = BoxGeometry::of(f);
  const std::size_t n = f.size(), S = f.species_radius.size();
  if (msd_.time.empty()) {
    msd_.species = S;
    per_species_.assign(S, 0.0);
    for (const auto s : f.species) {
      if (s < 0 || static_cast<std::size_t>(s) >= S) throw AnalysisError("analysis: a disk of an unknown species");
      ++per_species_[static_cast<std::size_t>(s)];
    }
    unwrapped_ = origin_ = f.position;
    t0_ = f.time;
  } else {
    if (n != previous_.size() || f.species != previous_.species || f.box != previous_.box)
      throw AnalysisError("analysis: the MSD over frames of different disks or boxes (frame at t = " +
                          std::to_string(f.time) + " s)");
    if (!(f.time > previous_.time))
      throw AnalysisError("analysis: the MSD's frames must come in time order (t = " + std::to_string(f.time) +
                          " s after " + std::to_string(previous_.time) + " s)");
    const double dt = f.time - previous_.time;
    const bool speeds = f.velocity.size() == n && previous_.velocity.size() == n;
    const double half_x = 0.5 * box.width, half_z = 0.5 * box.height;
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = box.image_x(f.position[i][0] - previous_.position[i][0]);
      const double dz = box.image_z(f.position[i][1] - previous_.position[i][1]);
      unwrapped_[i][0] += dx;
      unwrapped_[i][1] += dz;
      if (box.periodic_x) msd_.longest_step = std::max(msd_.longest_step, std::abs(dx) / half_x);
      if (box.periodic_z) msd_.longest_step = std::max(msd_.longest_step, std::abs(dz) / half_z);
      if (speeds) {
        const auto& v0 = previous_.velocity[i];
        const auto& v1 = f.velocity[i];
        const double vx = std::max(std::abs(v0[0]), std::abs(v1[0])), vz = std::max(std::abs(v0[1]), std::abs(v1[1]));
        if (box.periodic_x) msd_.longest_flight = std::max(msd_.longest_flight, vx * dt / half_x);
        if (box.periodic_z) msd_.longest_flight = std::max(msd_.longest_flight, vz * dt / half_z);
      }
    }
  }
  std::vector<double> sum(S, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = unwrapped_[i][0] - origin_[i][0], dz = unwrapped_[i][1] - origin_[i][1];
    sum[static_cast<std::size_t>(f.species[i])] += dx * dx + dz * dz;
  }
  msd_.time.push_back(f.time - t0_);
  for (std::size_t s = 0; s < S; ++s) msd_.value.push_back(per_species_[s] > 0 ? sum[s] / per_species_[s] : 0.0);
  previous_ = f;
}

Msd MsdAccumulator::result() const {
  if (msd_.time.empty()) throw AnalysisError("analysis: the MSD of no frame");
  return msd_;
}

Msd mean_squared_displacement(const std::vector<Frame>& frames) {
  MsdAccumulator accumulator;
  for (const Frame& f : frames) accumulator.add(f);
  return accumulator.result();
}

}  // namespace granmovie::analysis
