#pragma once
// The particles of a simulation, in arrays indexed by particle: hot state
// (what every event reads and writes) apart from cold records, and free
// flight in one place. Lengths in m, times in s on the local clock (relative
// to the current origin), velocities in m/s.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "granmovie/sim/collision.hpp"

namespace granmovie::sim {

// Hot state of one particle, in one cache line: what a pair prediction reads
// of a neighbour (the first 48 bytes) and what every event of the particle
// itself touches. At large N each event starts with a cache miss on a random
// particle; one line instead of several arrays makes that one miss.
struct alignas(64) Kinematics {
  Eigen::Vector2d r;       // m, position at the particle's local time t
  Eigen::Vector2d v;       // m/s
  double t;                // s, local clock (relative to the current origin)
  double radius;           // m
  std::int32_t cx, cz;     // its cell
  std::int32_t slot;       // its place in the cell's member list
  std::uint32_t counter;   // trajectory changes (collisions, reservoir kicks)
};

// What a particle's next crossing is. Cell crossings are bookkeeping; line
// crossings may be reservoir lines (Eq. 2) or passive band lines; Wall is a
// contact with a wall (walls.hpp), WallCheck the time up to which a
// vibrating wall is known not to be met (its search goes on from there).
enum class Crossing : std::uint8_t { None, XMinus, XPlus, ZMinus, ZPlus, LineDown, LineUp, Wall, WallCheck };

// The particle's pending event: its best collision and its next crossing.
struct Prediction {
  double collision_time = never;      // s, local clock
  std::int32_t partner = -1;
  std::uint32_t partner_counter = 0;  // the partner's counter when predicted
  double crossing_time = never;
  Crossing crossing = Crossing::None;
  std::uint8_t wall = 0;              // the WallSide of a Wall or WallCheck crossing
};

// The last collision of a particle: with whom, and both counters right after
// it. While neither counter has moved, the pair is separating or (at r = 0)
// sliding apart in exact arithmetic; a "collide now" from rounding between
// them is an artefact, and acting on it would repeat forever, since a collision
// cannot change velocities by less than their rounding.
struct LastContact {
  std::int32_t partner = -1;
  std::uint32_t own_counter = 0, partner_counter = 0;
};

struct Particles {
  std::vector<Kinematics> kin;
  std::vector<Prediction> pred;
  std::vector<double> mass;                 // mass units
  std::vector<std::int32_t> species;
  std::vector<double> last_collision;       // s, local clock (TC model)
  std::vector<LastContact> last_contact;
  // Particles are renumbered from time to time (EventLoop::renumber) so that
  // neighbours in space stay neighbours in memory; id is the number a
  // particle has outside (its place in frames and files), index_of the inverse.
  std::vector<std::int32_t> id, index_of;

  std::size_t size() const { return kin.size(); }

  // Free flight: particle i brought to the clock `now`, or where it is then.
  void advance(std::size_t i, double now) {
    Kinematics& k = kin[i];
    k.r += k.v * (now - k.t);
    k.t = now;
  }
  Eigen::Vector2d position_at(std::size_t i, double now) const { return kin[i].r + kin[i].v * (now - kin[i].t); }

  double kinetic_energy(std::size_t i) const { return 0.5 * mass[i] * kin[i].v.squaredNorm(); }
  double total_kinetic_energy() const {
    double e = 0;
    for (std::size_t i = 0; i < size(); ++i) e += kinetic_energy(i);
    return e;
  }

  // <m v^2 / 2> per species (NaN for a species with no particles).
  std::vector<double> species_temperature(std::size_t species_count) const {
    std::vector<double> sum(species_count, 0.0), count(species_count, 0.0);
    for (std::size_t i = 0; i < size(); ++i) {
      const auto k = static_cast<std::size_t>(species[i]);
      sum[k] += kinetic_energy(i);
      count[k] += 1;
    }
    for (std::size_t k = 0; k < sum.size(); ++k)
      sum[k] = count[k] > 0 ? sum[k] / count[k] : std::numeric_limits<double>::quiet_NaN();
    return sum;
  }
  Eigen::Vector2d momentum() const {
    Eigen::Vector2d total = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < size(); ++i) total += mass[i] * kin[i].v;
    return total;
  }

  // True while i and j are still the pair of each other's last collision
  // (neither trajectory changed since).
  bool is_last_contact(std::size_t i, std::int32_t j) const {
    const LastContact& c = last_contact[i];
    return c.partner == j && c.own_counter == kin[i].counter &&
           c.partner_counter == kin[static_cast<std::size_t>(j)].counter;
  }
};

}  // namespace granmovie::sim
