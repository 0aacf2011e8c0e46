#include "reservoir_lines.hpp"

#include <algorithm>
#include <cmath>

#include "granmovie/sim/collision.hpp"
#include "granmovie/sim/thermostat.hpp"
#include "periodic_box.hpp"

namespace granmovie::sim {

ReservoirLines::ReservoirLines(const Scene& scene, const std::vector<double>& z)
    : reservoirs_(scene.reservoirs), height_(scene.height) {
  if (reservoirs_.empty()) return;
  std::vector<Line> lines;
  for (std::size_t j = 0; j < reservoirs_.size(); ++j) {
    lines.push_back({reservoirs_[j].z, static_cast<int>(j)});
    collision_band_.push_back(scene.collision_band(j));
  }
  std::sort(lines.begin(), lines.end(), [](const Line& a, const Line& b) { return a.z < b.z; });
  for (std::size_t b = 0; b < lines.size(); ++b) {
    lines_.push_back(lines[b]);
    const double lo = lines[b].z;
    const double hi = b + 1 < lines.size() ? lines[b + 1].z : lines.front().z + height_;
    if (hi - lo > 0.5 * height_) lines_.push_back({PeriodicBox::wrap(0.5 * (lo + hi), height_), -1});
  }
  std::sort(lines_.begin(), lines_.end(), [](const Line& a, const Line& b) { return a.z < b.z; });
  for (std::size_t b = 0; b < lines_.size(); ++b) {
    const double lo = lines_[b].z;
    const double hi = b + 1 < lines_.size() ? lines_[b + 1].z : lines_.front().z + height_;
    const double half = 0.5 * (hi - lo);
    band_shape_.push_back({lo + half, half});
  }
  band_.resize(z.size());
  for (std::size_t i = 0; i < z.size(); ++i) band_[i] = band_of(z[i]);
}

std::int32_t ReservoirLines::band_of(double z) const {
  // The band whose lower line is the last line at or below z (a particle on a line is above it).
  auto it = std::upper_bound(lines_.begin(), lines_.end(), z, [](double value, const Line& l) { return value < l.z; });
  if (it == lines_.begin()) return static_cast<std::int32_t>(lines_.size() - 1);
  return static_cast<std::int32_t>(it - lines_.begin() - 1);
}

std::optional<Eigen::Vector2d> ReservoirLines::cross(std::size_t particle, bool up, const Eigen::Vector2d& v,
                                                     double mass, Rng& rng) {
  const auto b = static_cast<std::size_t>(band_[particle]);
  const std::size_t count = lines_.size();
  const std::size_t line = up ? (b + 1) % count : b;
  const auto beyond = static_cast<std::int32_t>(up ? (b + 1) % count : (b + count - 1) % count);
  if (lines_[line].reservoir < 0) {  // passive line: bookkeeping only
    band_[particle] = beyond;
    return std::nullopt;
  }
  const Eigen::Vector2d kicked = kick(static_cast<std::size_t>(lines_[line].reservoir), v, mass, rng);
  if (up ? kicked.y() > 0 : kicked.y() < 0) band_[particle] = beyond;
  return kicked;
}

std::optional<Eigen::Vector2d> ReservoirLines::kick_near_line(double z, const Eigen::Vector2d& v, double mass,
                                                              Rng& rng) const {
  int nearest = -1;
  double nearest_distance = never;
  for (std::size_t j = 0; j < reservoirs_.size(); ++j) {
    const double d = std::abs(PeriodicBox::minimum_image(z - reservoirs_[j].z, height_));
    if (d < collision_band_[j] && d < nearest_distance) {
      nearest = static_cast<int>(j);
      nearest_distance = d;
    }
  }
  if (nearest < 0) return std::nullopt;
  return kick(static_cast<std::size_t>(nearest), v, mass, rng);
}

Eigen::Vector2d ReservoirLines::kick(std::size_t reservoir, const Eigen::Vector2d& v, double mass, Rng& rng) const {
  const ReservoirSpec& res = reservoirs_[reservoir];
  return thermal_kick(v, res.temperature, mass, res.sign, rng);
}

}  // namespace granmovie::sim
