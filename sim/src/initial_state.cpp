#include "granmovie/sim/initial_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <numeric>
#include <sstream>

#include "cell_grid.hpp"
#include "granmovie/sim/radius_distribution.hpp"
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

namespace {

// The periods of the minimum image: infinite along a side closed by walls.
PeriodicBox periods_of(const Scene& scene) {
  const double none = std::numeric_limits<double>::infinity();
  return {scene.boundary_x == Boundary::Walls ? none : scene.width,
          scene.boundary_z == Boundary::Walls ? none : scene.height};
}

// Where the centre of a disk of species k may be at t = 0: [lo, lo + span]
// along each axis — the whole side of a periodic box, clear of the walls'
// surfaces, and inside the species' region (the whole disk) if it has one.
struct Room {
  double x_lo = 0, x_span = 0, z_lo = 0, z_span = 0;
};

// For a disk of species k and radius a (m).
Room room_of(const Scene& scene, std::size_t k, double a) {
  const SpeciesSpec& sp = scene.species[k];
  double x0 = 0, x1 = scene.width, z0 = 0, z1 = scene.height;
  auto surface = [&](WallSide side) { return scene.walls[static_cast<std::size_t>(side)].value_or(WallSpec{}).offset(0); };
  if (scene.boundary_x == Boundary::Walls) {
    x0 = surface(WallSide::Left) + a;
    x1 = scene.width - surface(WallSide::Right) - a;
  }
  if (scene.boundary_z == Boundary::Walls) {
    z0 = surface(WallSide::Bottom) + a;
    z1 = scene.height - surface(WallSide::Top) - a;
  }
  if (sp.region) {
    const auto& g = *sp.region;
    x0 = std::max(x0, g[0] + a);
    z0 = std::max(z0, g[1] + a);
    x1 = std::min(x1, g[2] - a);
    z1 = std::min(z1, g[3] - a);
  }
  if (!(x1 >= x0) || !(z1 >= z0)) {
    std::ostringstream msg;
    msg << "species \"" << sp.name << "\": no room for a disk of radius " << a
        << (sp.region ? " inside its region" : "") << " clear of the walls";
    throw SimulationError(msg.str());
  }
  return {x0, x1 - x0, z0, z1 - z0};
}

bool paper_box(const Scene& scene) {
  if (scene.has_walls()) return false;
  for (const auto& sp : scene.species)
    if (sp.region) return false;
  return true;
}

std::vector<double> species_radii(const Scene& scene, const std::vector<std::int32_t>& species) {
  std::vector<double> radius(species.size());
  for (std::size_t i = 0; i < species.size(); ++i) radius[i] = scene.species.at(static_cast<std::size_t>(species[i])).radius;
  return radius;
}

// Where each disk may be (its species' room shrunk by its own radius).
std::vector<Room> rooms_of(const Scene& scene, const std::vector<std::int32_t>& species, const std::vector<double>& radius) {
  std::vector<Room> rooms;
  rooms.reserve(species.size());
  for (std::size_t i = 0; i < species.size(); ++i) rooms.push_back(room_of(scene, static_cast<std::size_t>(species[i]), radius[i]));
  return rooms;
}

}  // namespace

std::vector<Eigen::Vector2d> random_positions(const Scene& scene, const std::vector<std::int32_t>& species,
                                              Rng& rng) {
  return random_positions(scene, species, species_radii(scene, species), rng);
}

std::vector<Eigen::Vector2d> compressed_positions(const Scene& scene, const std::vector<std::int32_t>& species,
                                                  Rng& rng) {
  return compressed_positions(scene, species, species_radii(scene, species), rng);
}

std::vector<Eigen::Vector2d> random_positions(const Scene& scene, const std::vector<std::int32_t>& species,
                                              const std::vector<double>& radius, Rng& rng) {
  const double nu = scene.area_fraction();
  if (nu > max_random_area_fraction) {
    std::ostringstream msg;
    msg << "area fraction " << nu << " is above " << max_random_area_fraction
        << ", beyond what random insertion can place (it jams near 0.547)";
    throw SimulationError(msg.str());
  }
  const std::size_t n = species.size();
  std::vector<Eigen::Vector2d> position(n);
  const PeriodicBox box = periods_of(scene);
  const bool anywhere = paper_box(scene);
  const std::vector<Room> rooms = anywhere ? std::vector<Room>{} : rooms_of(scene, species, radius);
  // Cells no smaller than the largest contact distance: any disk that could
  // overlap a candidate sits in the cells around it (the cells wrap even
  // along a side closed by walls: a neighbour too many costs nothing here).
  CellGrid grid(PeriodicBox{scene.width, scene.height}, 2.0 * scene.largest_disk_radius(), n, scene.smallest_disk_radius());
  auto radius_of = [&](std::size_t i) { return radius[i]; };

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
      Eigen::Vector2d r;
      if (anywhere) {
        r = Eigen::Vector2d(rng.uniform() * scene.width, rng.uniform() * scene.height);
      } else {
        const Room& room = rooms[i];
        const double x = room.x_lo + rng.uniform() * room.x_span;
        r = Eigen::Vector2d(x, room.z_lo + rng.uniform() * room.z_span);
      }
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
                                                  const std::vector<double>& radius, Rng& rng) {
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
  std::vector<double> shrunk_radius(radius);
  for (double& a : shrunk_radius) a *= shrink;
  std::vector<Eigen::Vector2d> r = random_positions(shrunk, species, shrunk_radius, rng);

  const std::size_t n = r.size();
  const double inflate = 1.0 + 1e-6;
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) a[i] = radius[i] * inflate;
  const PeriodicBox box = periods_of(scene), wrapping{scene.width, scene.height};
  const bool anywhere = paper_box(scene);
  const std::vector<Room> rooms = anywhere ? std::vector<Room>{} : rooms_of(scene, species, radius);
  CellGrid grid(wrapping, 2.0 * scene.largest_disk_radius() * inflate, n, scene.smallest_disk_radius() * shrink);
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
    for (std::size_t i = 0; i < n; ++i) {
      r[i] = wrapping.wrap(r[i] + push[i]);
      if (anywhere) continue;
      // Held within its room: against the walls and its region's edges.
      const Room& room = rooms[i];
      if (scene.boundary_x == Boundary::Walls || scene.species[static_cast<std::size_t>(species[i])].region)
        r[i].x() = std::clamp(r[i].x(), room.x_lo, room.x_lo + room.x_span);
      if (scene.boundary_z == Boundary::Walls || scene.species[static_cast<std::size_t>(species[i])].region)
        r[i].y() = std::clamp(r[i].y(), room.z_lo, room.z_lo + room.z_span);
    }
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
  const double side = 2.0 * scene.largest_disk_radius();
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
  sorted.radius.reserve(n);
  for (std::size_t i : order) {
    sorted.position.push_back(state.position[i]);
    sorted.species.push_back(state.species[i]);
    sorted.radius.push_back(state.radius[i]);
  }
  state.position = std::move(sorted.position);
  state.species = std::move(sorted.species);
  state.radius = std::move(sorted.radius);
}

InitialState given_initial_state(const Scene& scene) {
  const GivenState& given = *scene.initial_state;
  const std::size_t n = given.position.size();
  auto fail = [](std::size_t i, const std::string& what) {
    std::ostringstream msg;
    msg << "initial state: disk " << i << " (row " << i + 1 << " of the state) " << what;
    throw SimulationError(msg.str());
  };
  if (given.velocity.size() != n || given.species.size() != n)
    throw SimulationError("initial state: positions, velocities and species differ in length");
  if (scene.has_size_spread())
    throw SimulationError("initial state: a given state keeps its species' radii; it cannot be used with a radius spread");
  if (static_cast<std::int64_t>(n) != scene.particle_count()) {
    std::ostringstream msg;
    msg << "initial state: " << n << " disks, but the species count " << scene.particle_count();
    throw SimulationError(msg.str());
  }
  InitialState state;
  std::vector<std::int64_t> counts(scene.species.size(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t k = given.species[i];
    if (k < 0 || static_cast<std::size_t>(k) >= scene.species.size()) fail(i, "has no species of the scene");
    ++counts[static_cast<std::size_t>(k)];
    const Eigen::Vector2d r(given.position[i][0], given.position[i][1]);
    const Eigen::Vector2d v(given.velocity[i][0], given.velocity[i][1]);
    if (!r.allFinite() || !v.allFinite()) fail(i, "has a position or velocity that is not a finite number");
    state.position.push_back(r);
    state.velocity.push_back(v);
    state.species.push_back(k);
    state.radius.push_back(scene.species[static_cast<std::size_t>(k)].radius);
  }
  for (std::size_t k = 0; k < counts.size(); ++k)
    if (counts[k] != scene.species[k].count) {
      std::ostringstream msg;
      msg << "initial state: " << counts[k] << " disks of species \"" << scene.species[k].name << "\", but its count is "
          << scene.species[k].count;
      throw SimulationError(msg.str());
    }
  // In the box, clear of the walls (a side closed by walls: the whole disk
  // between their surfaces at t = 0).
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(state.species[i]);
    const double a = scene.species[k].radius;
    const Eigen::Vector2d& r = state.position[i];
    auto surface = [&](WallSide side) { return scene.walls[static_cast<std::size_t>(side)].value_or(WallSpec{}).offset(0); };
    std::ostringstream at;
    at << "at (" << r.x() << ", " << r.y() << ")";
    if (!(r.x() >= 0 && r.x() < scene.width && r.y() >= 0 && r.y() < scene.height))
      fail(i, at.str() + " lies outside the box");
    if (scene.boundary_x == Boundary::Walls &&
        (r.x() - a < surface(WallSide::Left) || r.x() + a > scene.width - surface(WallSide::Right)))
      fail(i, at.str() + " reaches into the left or right wall");
    if (scene.boundary_z == Boundary::Walls &&
        (r.y() - a < surface(WallSide::Bottom) || r.y() + a > scene.height - surface(WallSide::Top)))
      fail(i, at.str() + " reaches into the floor or the ceiling");
  }
  // No two disks overlapping: each against the disks of the cells around it.
  const PeriodicBox box = periods_of(scene);
  CellGrid grid(PeriodicBox{scene.width, scene.height}, 2.0 * scene.largest_radius(), n, scene.smallest_radius());
  for (std::size_t i = 0; i < n; ++i) grid.insert(static_cast<std::int32_t>(i), grid.index(grid.cell_of(state.position[i])));
  for (std::size_t i = 0; i < n; ++i) {
    const double ai = scene.species[static_cast<std::size_t>(state.species[i])].radius;
    grid.for_each_neighbour(grid.cell_of(state.position[i]), [&](std::int32_t cell) {
      for (const std::int32_t j : grid.members(cell)) {
        const auto jj = static_cast<std::size_t>(j);
        if (jj <= i) continue;
        const double sigma = ai + scene.species[static_cast<std::size_t>(state.species[jj])].radius;
        if (box.minimum_image(state.position[i] - state.position[jj]).squaredNorm() < sigma * sigma) {
          std::ostringstream what;
          what << "overlaps disk " << jj << " (row " << jj + 1 << ")";
          fail(i, what.str());
        }
      }
    });
  }
  return state;
}

InitialState make_initial_state(const Scene& scene) {
  // A given state is used as it is, in its own order (disk i is row i).
  if (scene.initial_state) return given_initial_state(scene);
  Rng rng(scene.seed);
  InitialState state;
  state.species = species_list(scene);
  state.radius = draw_radii(scene, state.species);
  state.position = scene.area_fraction() > max_random_area_fraction
                       ? compressed_positions(scene, state.species, state.radius, rng)
                       : random_positions(scene, state.species, state.radius, rng);
  sort_by_cell(scene, state);
  std::vector<double> mass(state.species.size());
  for (std::size_t i = 0; i < mass.size(); ++i)
    mass[i] = scene.disk_mass(static_cast<std::size_t>(state.species[i]), state.radius[i]);
  state.velocity = maxwellian_velocities(mass, scene.initial_temperature, rng);
  return state;
}

}  // namespace granmovie::sim
