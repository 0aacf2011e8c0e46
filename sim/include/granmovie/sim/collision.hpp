#pragma once
// Pair collisions as pure functions, needing no simulation: the prediction of
// the contact time of two disks in free flight, the collision rule Eq. (1)
// of the paper, v1' = v1 - (1+r) m_red/m1 vn, v2' = v2 + (1+r) m_red/m2 vn,
// and the TC model that makes some collisions elastic.

#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace granmovie::sim {

inline constexpr double never = std::numeric_limits<double>::infinity();

// Time from now until two disks at separation dr = r1 - r2 (minimum image),
// relative velocity dv = v1 - v2, touch at distance sigma = a1 + a2.
// The stable rule: a pair that overlaps (by rounding) collides at once when
// approaching and is ignored when receding, so the run never stalls or aborts.
inline double contact_time(const Eigen::Vector2d& dr, const Eigen::Vector2d& dv, double sigma) {
  const double b = dr.dot(dv);
  if (b >= 0.0) return never;  // receding or tangent: no contact ahead
  const double gap = dr.squaredNorm() - sigma * sigma;
  if (gap <= 0.0) return 0.0;  // overlapping and approaching: collide now
  const double dv2 = dv.squaredNorm();
  const double disc = b * b - dv2 * gap;
  if (disc <= 0.0) return never;  // they miss each other
  // gap / (-b + sqrt(disc)) equals (-b - sqrt(disc)) / dv2 without cancellation.
  return gap / (-b + std::sqrt(disc));
}

struct CollisionOutcome {
  double impulse = 0;      // |J|, normal impulse (mass-unit m/s)
  double energy_loss = 0;  // (1 - r^2) m_red vn^2 / 2, mass-unit (m/s)^2
};

// Eq. (1). n is the unit vector from disk 2 to disk 1 at contact.
inline CollisionOutcome collide(Eigen::Vector2d& v1, Eigen::Vector2d& v2, double m1, double m2,
                                const Eigen::Vector2d& n, double restitution) {
  const double vn = (v1 - v2).dot(n);  // < 0 when approaching
  if (vn >= 0.0) return {};            // already receding: nothing to do
  const double reduced_mass = m1 * m2 / (m1 + m2);
  const double impulse = -(1.0 + restitution) * reduced_mass * vn;
  v1 += (impulse / m1) * n;
  v2 -= (impulse / m2) * n;
  return {impulse, 0.5 * (1.0 - restitution * restitution) * reduced_mass * vn * vn};
}

// The TC model (Luding & McNamara 1998) against inelastic collapse: a
// collision is elastic (r = 1) when either partner's previous collision was
// less than tc ago (s); `since_1`, `since_2` are those times. tc = 0 turns it
// off. True when it changes the collision (an inelastic one made elastic).
inline bool tc_makes_elastic(double restitution, double tc, double since_1, double since_2) {
  return tc > 0 && restitution < 1.0 && (since_1 < tc || since_2 < tc);
}

}  // namespace granmovie::sim
