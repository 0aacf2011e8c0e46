#include "granmovie/sim/scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "granmovie/sim/radius_distribution.hpp"

namespace granmovie::sim {

std::int64_t Scene::particle_count() const {
  std::int64_t n = 0;
  for (const auto& s : species) n += s.count;
  return n;
}

double Scene::largest_radius() const {
  double a = 0;
  for (const auto& s : species) a = std::max(a, s.radius);
  return a;
}

double Scene::smallest_radius() const {
  double a = species.empty() ? 0 : species.front().radius;
  for (const auto& s : species) a = std::min(a, s.radius);
  return a;
}

double Scene::largest_disk_radius() const {
  double a = 0;
  for (const auto& s : species) a = std::max(a, radius_law(s).hi);
  return a;
}

double Scene::smallest_disk_radius() const {
  double a = species.empty() ? 0 : radius_law(species.front()).lo;
  for (const auto& s : species) a = std::min(a, radius_law(s).lo);
  return a;
}

bool Scene::has_size_spread() const {
  return std::any_of(species.begin(), species.end(), [](const SpeciesSpec& s) { return s.has_spread(); });
}

double Scene::disk_mass(std::size_t k, double a) const {
  const auto& s = species.at(k);
  if (!s.has_spread()) return species_mass(k);
  return species_mass(k) * std::pow(a / s.radius, mass_exponent);
}

double Scene::species_mass(std::size_t k) const {
  const auto& s = species.at(k);
  if (s.mass) return *s.mass;
  return std::pow(s.radius / smallest_radius(), mass_exponent);
}

double Scene::area_fraction() const {
  double covered = 0;
  for (const auto& s : species)
    covered += s.has_spread() ? static_cast<double>(s.count) * std::numbers::pi * radius_law(s).mean_square()
                              : static_cast<double>(s.count) * std::numbers::pi * s.radius * s.radius;
  return covered / (width * height);
}

double WallSpec::offset(double t) const {
  if (!moving()) return 0.0;
  return amplitude * (1.0 + std::sin(2.0 * std::numbers::pi * frequency * t + phase));
}

std::vector<Frame::Wall> Scene::frame_walls(double t) const {
  if (!has_walls()) return {};
  std::vector<Frame::Wall> out(wall_sides);
  for (std::size_t s = 0; s < wall_sides; ++s) {
    if (!walls[s]) continue;
    out[s] = {true, walls[s]->offset(t), walls[s]->thermal(), walls[s]->moving()};
  }
  return out;
}

double Scene::collision_band(std::size_t reservoir) const {
  const auto& band = reservoirs.at(reservoir).collision_band;
  return band ? *band : largest_disk_radius();
}

}  // namespace granmovie::sim

namespace granmovie::sim {

bool Scene::has_rotation() const {
  if (tangential_restitution != -1.0 || friction) return true;
  return std::any_of(walls.begin(), walls.end(), [](const std::optional<WallSpec>& w) {
    return w && w->tangential_restitution && *w->tangential_restitution != -1.0;
  });
}

}  // namespace granmovie::sim
