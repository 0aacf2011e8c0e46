#pragma once
// Spins: the angular state of rough disks (rough_collision.hpp), in arrays
// of their own beside the particles' hot Kinematics, so that a scene of
// smooth disks has none (empty arrays, never read) and its hot line keeps
// its layout. Indexed like the particles (renumbered with them).
//
// A disk turns freely between contacts, phi(t) = phi + w (t - t_phi): each
// disk keeps the orientation at its own spin clock t_phi (local time, s) and
// is brought to now only when a contact changes w, so free flight costs the
// spin nothing. The orientation is kept in [-pi, pi] at every update, so
// that its precision does not decay in long runs.

#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "granmovie/sim/rough_collision.hpp"

namespace granmovie::sim {

struct Spin {
  double omega = 0;  // rad/s, counter-clockwise
  double phi = 0;    // rad, the orientation at the spin clock t
  double t = 0;      // s, local clock of phi
};

struct Spins {
  std::vector<Spin> spin;
  std::vector<double> inertia;  // q of each disk (I = q m a^2)

  bool empty() const { return spin.empty(); }

  // Disk i's orientation brought to the local time now (before w changes).
  void advance(std::size_t i, double now) {
    Spin& s = spin[i];
    s.phi = std::remainder(s.phi + s.omega * (now - s.t), 2.0 * std::numbers::pi);
    s.t = now;
  }
  // The orientation at local time now, in [0, 2 pi).
  double orientation_at(std::size_t i, double now) const {
    const Spin& s = spin[i];
    const double phi = std::fmod(s.phi + s.omega * (now - s.t), 2.0 * std::numbers::pi);
    return phi < 0 ? phi + 2.0 * std::numbers::pi : phi;
  }
  // The clock re-origin: local times move back by dt.
  void shift(double dt) {
    for (Spin& s : spin) s.t -= dt;
  }
};

}  // namespace granmovie::sim
