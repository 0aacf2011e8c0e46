#pragma once
// Walls: the sides of the box a scene closes — static, vibrating or thermal
// walls — when a disk next touches one, and what a contact does to it.
//
// A side closed by walls has no periodic wrap (the event loop's images, the
// cells' neighbourhoods and the initial placement see to that); its wall's
// surface is `offset(t)` inside the box edge along the inward normal n: 0 for
// a static or thermal wall, A (1 + sin(2 pi f t + phase)) for a vibrating one
// (t the simulated time; the phase at the local clock's zero is kept, so that
// local times stay small: set_origin at every re-origin).
//
// Contact times, with d the gap from the disk's edge to the box edge, w and a
// its velocity and acceleration toward it: a static wall is reached at the
// first root of d - w t - a t^2 / 2 (time_to_reach, parabolic_flight.hpp:
// linear without gravity, quadratic with it, stable formulas); a vibrating
// wall at the first root of the gap minus the offset (wall_contact_root.hpp).
//
// The rule at a contact (Poeschel & Schwager, Computational Granular
// Dynamics, 2005): the normal velocity relative to the wall reversed and
// scaled by the wall's restitution, v_n' - V = -r_w (v_n - V), the tangential
// one kept (V: the surface's velocity, A omega cos(2 pi f t + phase)); a
// thermal wall instead sends the disk back with a normal speed from the flux
// Maxwellian p(v) ~ v exp(-m v^2 / 2T), v = sqrt(-2 (T/m) ln u), and a
// tangential one from the Maxwellian at T (Tehver, Toigo, Koplik & Banavar,
// Phys. Rev. E 57, R17, 1998). The disk is put on the surface (it was within
// rounding of it), so its next prediction starts from an exact contact.

#include <Eigen/Core>
#include <array>

#include "granmovie/sim/collision.hpp"
#include "granmovie/sim/random.hpp"
#include "granmovie/sim/rough_collision.hpp"
#include "granmovie/sim/scene.hpp"

namespace granmovie::sim {

class Walls {
 public:
  Walls() = default;
  explicit Walls(const Scene& scene);

  bool empty() const { return !present_[0] && !present_[1] && !present_[2] && !present_[3]; }
  bool present(WallSide s) const { return present_[index(s)]; }
  bool closed_x() const { return present(WallSide::Left); }
  bool closed_z() const { return present(WallSide::Bottom); }

  // The local clock's zero is at absolute time `origin` (s) from now on.
  void set_origin(double origin);
  // The surface's offset inside the box edge (m) and its velocity along the
  // inward normal (m/s) at local time t.
  double offset(WallSide s, double t) const;
  double speed(WallSide s, double t) const;

  struct Contact {
    double time = never;   // s from now
    WallSide side = WallSide::Bottom;
    bool contact = false;  // false: a vibrating wall not met before `time` (look again then)
  };
  // The first contact of a disk at r (m), v (m/s) at local time `now`, of
  // the given radius, under gravity g: with any wall, no later than `horizon`
  // s from now for vibrating ones (a later one is not looked for).
  Contact next_contact(const Eigen::Vector2d& r, const Eigen::Vector2d& v, double radius, const Eigen::Vector2d& g,
                       double now, double horizon) const;

  // The contact with wall s at local time now: the disk put on the surface
  // and its velocity changed by the wall's rule (elastic: r_w = 1, the TC
  // model's choice; a thermal wall ignores it).
  void rebound(WallSide s, Eigen::Vector2d& r, Eigen::Vector2d& v, double radius, double mass, double now,
               bool elastic, Rng& rng) const;

  // Rough disks (rough_collision.hpp), after rebound() changed the velocity
  // from v_before to v: the contact point's tangential velocity -beta_w
  // times what it was, the impulse held to friction times the normal one;
  // a thermal wall draws the spin w from the Maxwellian at its temperature,
  // as it draws the tangential velocity (I w^2 = T on average).
  void spin(WallSide s, const Eigen::Vector2d& v_before, Eigen::Vector2d& v, double& omega, const DiskBody& disk,
            double friction, Rng& rng) const;

  double restitution(WallSide s) const { return side_[index(s)].restitution; }
  bool thermal(WallSide s) const { return side_[index(s)].thermal; }

  static std::size_t index(WallSide s) { return static_cast<std::size_t>(s); }

 private:
  struct Side {
    int axis = 0;            // 0: x, 1: z
    double sign = 1;         // the inward normal along the axis: +1 (bottom, left), -1 (top, right)
    double edge = 0;         // m, the box edge: 0 or the box's width or height
    double restitution = 1;
    double tangential_restitution = -1;  // beta_w (rough disks)
    bool moving = false, thermal = false;
    double amplitude = 0, omega = 0, phase = 0;  // m, rad/s, rad (at absolute time 0)
    double phase_now = 0;                        // rad, at the local clock's zero
    double temperature = 0;
    double tolerance = 0;    // m: a gap within it is a contact (rounding)
  };
  std::array<bool, wall_sides> present_{};
  std::array<Side, wall_sides> side_{};
};

}  // namespace granmovie::sim
