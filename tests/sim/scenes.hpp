#pragma once
// Scenes built in code for the tests: a square box of side 1 m holding N disks
// at a given area fraction.
#include <cmath>
#include <numbers>

#include "granmovie/sim/scene.hpp"

namespace granmovie::test {

inline sim::Scene monodisperse(std::int64_t n, double area_fraction, double restitution, std::uint64_t seed = 1) {
  sim::Scene s;
  s.width = s.height = 1.0;
  s.species.push_back({"disk", std::sqrt(area_fraction / (static_cast<double>(n) * std::numbers::pi)), n, {}, {}});
  s.restitution = restitution;
  s.seed = seed;
  s.initial_temperature = 1.0;
  s.warmup = 0;
  s.duration = 1e9;  // tests stop with run_until
  return s;
}

// The paper's mixture scaled to N_S + N_L disks at its area fraction (0.2032).
inline sim::Scene paper_mixture(double restitution, double hot_over_cold, std::uint64_t seed = 1) {
  sim::Scene s;
  s.width = s.height = 0.04;
  s.species.push_back({"small", 2.5e-4, 1176, {}, {}});
  s.species.push_back({"large", 5.0e-4, 120, {}, {}});
  s.restitution = restitution;
  s.reservoirs.push_back({0.0075, hot_over_cold, sim::SignMode::Random, {}});
  s.reservoirs.push_back({0.0275, 1.0, sim::SignMode::Random, {}});
  s.seed = seed;
  s.warmup = 0;
  s.duration = 1.0;
  return s;
}

// Closes the box's sides along x and/or z with walls of the given kind.
inline void close_with_walls(sim::Scene& s, bool along_x, bool along_z, const sim::WallSpec& wall = {}) {
  if (along_x) {
    s.boundary_x = sim::Boundary::Walls;
    s.walls[static_cast<std::size_t>(sim::WallSide::Left)] = wall;
    s.walls[static_cast<std::size_t>(sim::WallSide::Right)] = wall;
  }
  if (along_z) {
    s.boundary_z = sim::Boundary::Walls;
    s.walls[static_cast<std::size_t>(sim::WallSide::Bottom)] = wall;
    s.walls[static_cast<std::size_t>(sim::WallSide::Top)] = wall;
  }
}

inline sim::WallSpec& wall(sim::Scene& s, sim::WallSide side) { return *s.walls[static_cast<std::size_t>(side)]; }

// One disk of radius a (mass 1) in a box of the given size.
inline sim::Scene one_disk(double width, double height, double radius) {
  sim::Scene s;
  s.width = width;
  s.height = height;
  s.species.push_back({"disk", radius, 1, 1.0, {}});
  s.warmup = 0;
  s.duration = 1e9;
  return s;
}

}  // namespace granmovie::test
