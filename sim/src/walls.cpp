#include "walls.hpp"

#include <cmath>
#include <numbers>

#include "parabolic_flight.hpp"
#include "wall_contact_root.hpp"

namespace granmovie::sim {

Walls::Walls(const Scene& scene) {
  for (std::size_t k = 0; k < wall_sides; ++k) {
    const auto s = static_cast<WallSide>(k);
    const bool along_z = s == WallSide::Bottom || s == WallSide::Top;
    if ((along_z ? scene.boundary_z : scene.boundary_x) != Boundary::Walls) continue;
    const WallSpec spec = scene.walls[k].value_or(WallSpec{});
    Side& w = side_[k];
    w.axis = s == WallSide::Bottom || s == WallSide::Top ? 1 : 0;
    const double length = w.axis == 1 ? scene.height : scene.width;
    w.sign = s == WallSide::Bottom || s == WallSide::Left ? 1.0 : -1.0;
    w.edge = w.sign > 0 ? 0.0 : length;
    w.restitution = spec.restitution;
    w.tangential_restitution = spec.tangential_restitution.value_or(scene.tangential_restitution);
    w.thermal = spec.thermal();
    w.moving = spec.moving() && !w.thermal;
    if (w.moving) {
      w.amplitude = spec.amplitude;
      w.omega = 2.0 * std::numbers::pi * spec.frequency;
      w.phase = spec.phase;
    }
    w.temperature = spec.temperature.value_or(0.0);
    // Positions along the axis round to about 1e-16 of its length; a gap a
    // thousand times that is a contact.
    w.tolerance = 1e-13 * length;
    present_[k] = true;
  }
  set_origin(0.0);
}

void Walls::set_origin(double origin) {
  for (Side& w : side_)
    if (w.moving) w.phase_now = std::remainder(w.omega * origin + w.phase, 2.0 * std::numbers::pi);
}

double Walls::offset(WallSide s, double t) const {
  const Side& w = side_[index(s)];
  return w.moving ? w.amplitude * (1.0 + std::sin(w.phase_now + w.omega * t)) : 0.0;
}

double Walls::speed(WallSide s, double t) const {
  const Side& w = side_[index(s)];
  return w.moving ? w.amplitude * w.omega * std::cos(w.phase_now + w.omega * t) : 0.0;
}

Walls::Contact Walls::next_contact(const Eigen::Vector2d& r, const Eigen::Vector2d& v, double radius,
                                   const Eigen::Vector2d& g, double now, double horizon) const {
  Contact best;
  for (std::size_t k = 0; k < wall_sides; ++k) {
    if (!present_[k]) continue;
    const Side& w = side_[k];
    // The gap from the disk's edge to the box edge, and the disk's velocity
    // and acceleration toward that edge.
    const double d = w.sign * (r[w.axis] - w.edge) - radius;
    const double toward = -w.sign * v[w.axis], pull = -w.sign * g[w.axis];
    Contact c{never, static_cast<WallSide>(k), true};
    if (!w.moving) {
      c.time = time_to_reach(d, toward, pull);
    } else {
      const WallRoot root = first_wall_contact({d, toward, pull, w.amplitude, w.omega, w.phase_now + w.omega * now},
                                               std::min(horizon, best.time), w.tolerance);
      c.time = root.time;
      c.contact = root.contact;
    }
    if (c.time < best.time) best = c;
  }
  return best;
}

void Walls::rebound(WallSide s, Eigen::Vector2d& r, Eigen::Vector2d& v, double radius, double mass, double now,
                    bool elastic, Rng& rng) const {
  const Side& w = side_[index(s)];
  const double surface = offset(s, now);
  r[w.axis] = w.edge + w.sign * (surface + radius);
  const double normal = w.sign * v[w.axis];  // away from the wall
  if (w.thermal) {
    // Flux Maxwellian for the normal speed, Maxwellian for the tangential one.
    const double scale = std::sqrt(w.temperature / mass);
    const double outgoing = scale * std::sqrt(-2.0 * std::log(rng.uniform_open_zero()));
    v[w.axis] = w.sign * outgoing;
    v[1 - w.axis] = scale * rng.normal();
    return;
  }
  const double wall_speed = speed(s, now);
  const double relative = normal - wall_speed;
  if (relative >= 0) return;  // leaving already
  const double restitution = elastic ? 1.0 : w.restitution;
  v[w.axis] = w.sign * (wall_speed - restitution * relative);
}

void Walls::spin(WallSide s, const Eigen::Vector2d& v_before, Eigen::Vector2d& v, double& omega,
                 const DiskBody& disk, double friction, Rng& rng) const {
  const Side& w = side_[index(s)];
  if (w.thermal) {
    omega = std::sqrt(w.temperature / disk.moment()) * rng.normal();
    return;
  }
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();
  normal[w.axis] = w.sign;
  const double normal_impulse = disk.mass * (v - v_before).dot(normal);
  if (!(normal_impulse > 0)) return;  // it was leaving already: no contact
  rough_wall_tangential(v, omega, disk, normal, normal_impulse, {w.tangential_restitution, friction});
}

}  // namespace granmovie::sim
