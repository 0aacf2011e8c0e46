#pragma once
// The initial state: random non-overlapping positions and Maxwellian
// velocities, or a given state, checked.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "granmovie/sim/error.hpp"
#include "granmovie/sim/random.hpp"
#include "granmovie/sim/scene.hpp"

namespace granmovie::sim {

struct InitialState {
  std::vector<Eigen::Vector2d> position;  // m
  std::vector<Eigen::Vector2d> velocity;  // m/s
  std::vector<std::int32_t> species;
  std::vector<double> radius;             // m, per disk (its species' radius without a spread)
};

// Random sequential insertion on a cell grid: large disks first, each candidate
// checked against the disks in the 3x3 cells around it only, so the cost is
// O(N) per pass at moderate densities. Random insertion jams near area fraction
// 0.547 (monodisperse); above `max_random_area_fraction` the request is refused
// at once, and a placement that stalls below it fails with a clear message.
inline constexpr double max_random_area_fraction = 0.5;
std::vector<Eigen::Vector2d> random_positions(const Scene& scene, const std::vector<std::int32_t>& species,
                                              Rng& rng);
// The same for disks of given radii (m, one per disk: draw_radii).
std::vector<Eigen::Vector2d> random_positions(const Scene& scene, const std::vector<std::int32_t>& species,
                                              const std::vector<double>& radius, Rng& rng);

// Dense starts, above max_random_area_fraction and up to max_area_fraction:
// random insertion of the disks shrunk to area fraction 0.45, then all grown
// to full size at once and their overlaps relaxed — every overlapping pair
// pushed apart along its normal, in Jacobi sweeps (gradient descent on a
// harmonic overlap energy), the lighter disk moving more. Below jamming
// (random close packing, about 0.84 in 2D) the energy has zero-overlap
// minima and the sweeps reach one; disks are inflated by 1e-6 while relaxing (and pushed 1e-4 beyond contact),
// so that the final gaps are clear of rounding. Fails with SimulationError
// when it does not converge.
inline constexpr double max_area_fraction = 0.84;
std::vector<Eigen::Vector2d> compressed_positions(const Scene& scene, const std::vector<std::int32_t>& species,
                                                  Rng& rng);
std::vector<Eigen::Vector2d> compressed_positions(const Scene& scene, const std::vector<std::int32_t>& species,
                                                  const std::vector<double>& radius, Rng& rng);

// Gaussian components of variance T/m, total momentum removed, then scaled so
// that the kinetic energy is exactly N T (T = m <v^2> / 2 per particle in 2D).
std::vector<Eigen::Vector2d> maxwellian_velocities(const std::vector<double>& mass, double temperature, Rng& rng);

// Species index per particle, in scene order (species 0 first).
std::vector<std::int32_t> species_list(const Scene& scene);

// Radii drawn for the species with a spread (draw_radii), random positions
// (random insertion, or compression for dense starts) and Maxwellian
// velocities; particles numbered along the
// cells in Z-order (for memory locality), so species are interleaved in the numbering.
// Disks are placed clear of the walls' surfaces at t = 0 and, for a species
// with a region, wholly inside it. With a given state (Scene::initial_state),
// that state as it is, in its order (given_initial_state).
InitialState make_initial_state(const Scene& scene);

// The scene's given state, checked: as many disks of each species as the
// scene counts, every disk in the box and clear of the walls, no two
// overlapping; SimulationError naming the disk (its row) otherwise.
InitialState given_initial_state(const Scene& scene);

}  // namespace granmovie::sim
