#include "granmovie/sim/initial_state.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "cell_grid.hpp"
#include "periodic_box.hpp"
#include "spatial_order.hpp"

namespace granmovie::sim {

std::vector<std::int32_t> species_list(const Scene& scene) {
  std::vector<std::int32_t> species;
  species.reserve(static_cast<std::size_t>(scene.particle_count()));
  for (std::size_t k = 0; k < scene.species.size(); ++k)
    species.insert(species.end(), static_cast<std::size_t>(scene.species[k].count), static_cast<std::int32_t>(k));
  return species;
}

std::vector<Eigen::Vector2d> random_positions(const Scene& scene, const std::vector<std::int32_t>& species,
                                              Rng& rng) {
  const double nu = scene.area_fraction();
  if (nu > max_random_area_fraction) {
    std::ostringstream msg;
    msg << "area fraction " << nu << " is above " << max_random_area_fraction
        << ", beyond what random insertion can place (it jams near 0.547)";
    throw SimulationError(msg.str());
  }
  const std::size_t n = species.size();
  std::vector<Eigen::Vector2d> position(n);
  const PeriodicBox box{scene.width, scene.height};
  // Cells no smaller than the largest contact distance: any disk that could
  // overlap a candidate sits in the cells around it.
  CellGrid grid(box, 2.0 * scene.largest_radius(), n, scene.smallest_radius());
  auto radius_of = [&](std::size_t i) { return scene.species[static_cast<std::size_t>(species[i])].radius; };

  // Largest disks first: they are the hardest to fit.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return radius_of(a) > radius_of(b); });

  const std::int64_t attempts_per_disk = 20000;
  for (std::size_t placed = 0; placed < n; ++placed) {
    const std::size_t i = order[placed];
    const double ai = radius_of(i);
    bool ok = false;
    for (std::int64_t attempt = 0; attempt < attempts_per_disk && !ok; ++attempt) {
      const Eigen::Vector2d r(rng.uniform() * scene.width, rng.uniform() * scene.height);
      ok = true;
      grid.for_each_neighbour(grid.cell_of(r), [&](std::int32_t cell) {
        if (!ok) return;
        for (const std::int32_t j : grid.members(cell)) {
          const double sigma = ai + radius_of(static_cast<std::size_t>(j));
          if (box.minimum_image(r - position[static_cast<std::size_t>(j)]).squaredNorm() < sigma * sigma) {
            ok = false;
            return;
          }
        }
      });
      if (ok) {
        position[i] = r;
        grid.insert(static_cast<std::int32_t>(i), grid.index(grid.cell_of(r)));
      }
    }
    if (!ok) {
      std::ostringstream msg;
      msg << "random insertion stalled: placed " << placed << " of " << n << " disks (area fraction " << nu
          << "); lower the area fraction or the size ratio";
      throw SimulationError(msg.str());
    }
  }
  return position;
}

std::vector<Eigen::Vector2d> compressed_positions(const Scene& scene, const std::vector<std::int32_t>& species,
                                                  Rng& rng) {
  const double nu = scene.area_fraction();
  if (nu > max_area_fraction) {
    std::ostringstream msg;
    msg << "area fraction " << nu << " is above " << max_area_fraction
        << ": disordered disks jam near 0.84 (random close packing), so no random start is possible";
    throw SimulationError(msg.str());
  }
  // Random insertion at a feasible size first.
  Scene shrunk = scene;
  const double shrink = std::sqrt(std::min(1.0, 0.45 / nu));
  for (auto& sp : shrunk.species) sp.radius *= shrink;
  std::vector<Eigen::Vector2d> r = random_positions(shrunk, species, rng);

  const std::size_t n = r.size();
  const double inflate = 1.0 + 1e-6;
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) a[i] = scene.species[static_cast<std::size_t>(species[i])].radius * inflate;
  const PeriodicBox box{scene.width, scene.height};
  CellGrid grid(box, 2.0 * scene.largest_radius() * inflate, n, scene.smallest_radius() * shrink);
  std::vector<Eigen::Vector2d> push(n);

  const int max_sweeps = 200000;
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    grid.clear();
    for (std::size_t i = 0; i < n; ++i) grid.insert(static_cast<std::int32_t>(i), grid.index(grid.cell_of(r[i])));
    std::fill(push.begin(), push.end(), Eigen::Vector2d::Zero());
    bool overlap = false;
    for (std::int32_t cz = 0; cz < grid.nz(); ++cz)
      for (std::int32_t cx = 0; cx < grid.nx(); ++cx)
        for (const std::int32_t i : grid.members(grid.index(cx, cz)))
          grid.for_each_neighbour({cx, cz}, [&](std::int32_t cell) {
            for (const std::int32_t j : grid.members(cell)) {
              if (j <= i) continue;  // each pair once
              const auto a_i = a[static_cast<std::size_t>(i)], a_j = a[static_cast<std::size_t>(j)];
              const Eigen::Vector2d d = box.minimum_image(r[static_cast<std::size_t>(i)] - r[static_cast<std::size_t>(j)]);
              const double sigma = a_i + a_j, dist = d.norm();
              if (dist >= sigma) continue;
              overlap = true;
              const Eigen::Vector2d normal = dist > 0 ? Eigen::Vector2d(d / dist) : Eigen::Vector2d(1, 0);
              // Half the overlap per sweep, shared inversely to the disks' areas,
              // aiming a little beyond contact so that a pair clears in a few sweeps
              // rather than approaching contact geometrically.
              const double ai2 = a_i * a_i, aj2 = a_j * a_j;
              const double step = 0.5 * (sigma * (1 + 1e-4) - dist) / (ai2 + aj2);
              push[static_cast<std::size_t>(i)] += normal * (step * aj2);
              push[static_cast<std::size_t>(j)] -= normal * (step * ai2);
            }
          });
    if (!overlap) return r;
    for (std::size_t i = 0; i < n; ++i) r[i] = box.wrap(r[i] + push[i]);
  }
  std::ostringstream msg;
  msg << "compression to area fraction " << nu << " did not converge in " << max_sweeps
      << " sweeps (the disks jam); lower the area fraction";
  throw SimulationError(msg.str());
}

std::vector<Eigen::Vector2d> maxwellian_velocities(const std::vector<double>& mass, double temperature, Rng& rng) {
  const std::size_t n = mass.size();
  std::vector<Eigen::Vector2d> v(n);
  Eigen::Vector2d momentum = Eigen::Vector2d::Zero();
  double total_mass = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = std::sqrt(temperature / mass[i]);
    v[i] = Eigen::Vector2d(s * rng.normal(), s * rng.normal());
    momentum += mass[i] * v[i];
    total_mass += mass[i];
  }
  if (n == 0) return v;
  const Eigen::Vector2d drift = momentum / total_mass;
  double energy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    v[i] -= drift;
    energy += 0.5 * mass[i] * v[i].squaredNorm();
  }
  if (energy > 0) {
    const double scale = std::sqrt(static_cast<double>(n) * temperature / energy);
    for (auto& vi : v) vi *= scale;
  }
  return v;
}

// Renumbers the particles along a Z-order curve over the cells, so that
// neighbours in space are mostly neighbours in memory: the event loop then
// misses the cache far less at large N.
void sort_by_cell(const Scene& scene, InitialState& state) {
  const double side = 2.0 * scene.largest_radius();
  const auto nx = std::max<std::int64_t>(1, static_cast<std::int64_t>(scene.width / side));
  const auto nz = std::max<std::int64_t>(1, static_cast<std::int64_t>(scene.height / side));
  const std::size_t n = state.position.size();
  std::vector<std::int64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto cx = std::min(nx - 1, static_cast<std::int64_t>(state.position[i].x() / scene.width * static_cast<double>(nx)));
    const auto cz = std::min(nz - 1, static_cast<std::int64_t>(state.position[i].y() / scene.height * static_cast<double>(nz)));
    key[i] = static_cast<std::int64_t>(morton(static_cast<std::uint32_t>(cx), static_cast<std::uint32_t>(cz)));
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  InitialState sorted;
  sorted.position.reserve(n);
  sorted.species.reserve(n);
  for (std::size_t i : order) {
    sorted.position.push_back(state.position[i]);
    sorted.species.push_back(state.species[i]);
  }
  state.position = std::move(sorted.position);
  state.species = std::move(sorted.species);
}

InitialState make_initial_state(const Scene& scene) {
  Rng rng(scene.seed);
  InitialState state;
  state.species = species_list(scene);
  state.position = scene.area_fraction() > max_random_area_fraction ? compressed_positions(scene, state.species, rng)
                                                                    : random_positions(scene, state.species, rng);
  sort_by_cell(scene, state);
  std::vector<double> mass(state.species.size());
  for (std::size_t i = 0; i < mass.size(); ++i) mass[i] = scene.species_mass(static_cast<std::size_t>(state.species[i]));
  state.velocity = maxwellian_velocities(mass, scene.initial_temperature, rng);
  return state;
}

}  // namespace granmovie::sim
