#pragma once
// Rough disks that spin: the collision rule of Luding, Huthmann, McNamara and
// Zippelius, Phys. Rev. E 58, 3416 (1998), with Walton's Coulomb limit on the
// tangential impulse (O. R. Walton, in Particulate Two-Phase Flow, 1993), as
// pure functions needing no simulation.
//
// Two disks touch with n the unit vector from disk 2 to disk 1 and
// t = z x n = (-n_y, n_x) the tangent. A disk's angular velocity w (rad/s,
// counter-clockwise positive) moves its rim at the contact point by
// -a w t (disk 1, whose contact point is at -a1 n) and +a w t (disk 2), so the
// relative velocity of the contact points is
//   g = v1 - v2 - (a1 w1 + a2 w2) t,  g_n = g.n,  g_t = g.t.
// The rule: g_n' = -r g_n and g_t' = -beta g_t, by an impulse J = J_n n + J_t t
// on disk 1 (-J on disk 2) at the contact point:
//   J_n = -(1 + r) m_n g_n,     1/m_n = 1/m1 + 1/m2,
//   J_t = -(1 + beta) m_t g_t,  1/m_t = 1/m1 + 1/m2 + a1^2/I1 + a2^2/I2,
//   v1' = v1 + J/m1,  v2' = v2 - J/m2,  w1' = w1 - a1 J_t/I1,  w2' = w2 - a2 J_t/I2,
// with I = q m a^2 (q = 1/2 for a uniform disk). For equal q, m_t = m_n q/(1+q)
// as in the paper. Linear momentum and the angular momentum about the
// contact point are conserved; energy at r = 1 and beta = +-1.
//
// Coulomb friction (Walton): the tangential impulse is at most mu |J_n|. A
// contact that would need more slides, with |J_t| = mu |J_n|, which is
//   beta_eff = min(beta, -1 + mu (1 + r) (m_n / m_t) |g_n| / |g_t|)
// (for equal q, m_n/m_t = 1 + 1/q). Without friction mu is infinite.
//
// A wall is a partner of infinite mass and inertia moving along its normal
// (1/m_n = 1/m, 1/m_t = 1/m + a^2/I): rough_impulse serves both.

#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace granmovie::sim {

// The tangential part of the rule: beta in [-1, 1] (-1: smooth, no torque;
// +1: perfectly rough), mu >= 0 Coulomb's coefficient (infinite: no limit).
struct TangentialLaw {
  double restitution = -1.0;
  double friction = std::numeric_limits<double>::infinity();
};

// One disk's share of a contact: its mass (mass units), radius (m) and
// inertia factor q (I = q m a^2).
struct DiskBody {
  double mass = 1, radius = 1, inertia = 0.5;
  double moment() const { return inertia * mass * radius * radius; }  // I, mass-unit m^2
};

// The impulses of one contact, from the contact velocity's normal and
// tangential parts (m/s) and the two effective masses.
struct ContactImpulse {
  double normal = 0;      // J_n, mass-unit m/s (>= 0 for an approaching contact)
  double tangential = 0;  // J_t, along t
  bool sliding = false;   // the Coulomb limit held the tangential impulse
};

// J_t = -(1 + beta) m_t g_t, held to mu |J_n| (Walton's sliding contact).
inline ContactImpulse tangential_impulse(double g_t, double tangential_mass, double normal_impulse,
                                         const TangentialLaw& law) {
  ContactImpulse j;
  j.normal = normal_impulse;
  j.tangential = -(1.0 + law.restitution) * tangential_mass * g_t;
  const double limit = law.friction * std::abs(normal_impulse);
  if (std::abs(j.tangential) > limit) {
    j.tangential = std::copysign(limit, j.tangential);
    j.sliding = true;
  }
  return j;
}

inline ContactImpulse rough_impulse(double g_n, double g_t, double normal_mass, double tangential_mass,
                                    double restitution, const TangentialLaw& law) {
  return tangential_impulse(g_t, tangential_mass, -(1.0 + restitution) * normal_mass * g_n, law);
}

struct RoughOutcome {
  ContactImpulse impulse;            // on disk 1
  double translational_change = 0;   // change of sum m v^2 / 2, mass-unit (m/s)^2
  double rotational_change = 0;      // change of sum I w^2 / 2
};

// The rule for a pair; n is the unit vector from disk 2 to disk 1 at contact.
// An already receding pair is left alone, as in collide().
inline RoughOutcome collide_rough(Eigen::Vector2d& v1, double& w1, Eigen::Vector2d& v2, double& w2,
                                  const DiskBody& d1, const DiskBody& d2, const Eigen::Vector2d& n,
                                  double restitution, const TangentialLaw& law) {
  const Eigen::Vector2d dv = v1 - v2;
  const double g_n = dv.dot(n);
  if (g_n >= 0.0) return {};
  const Eigen::Vector2d t(-n.y(), n.x());
  const double g_t = dv.dot(t) - (d1.radius * w1 + d2.radius * w2);
  const double i1 = d1.moment(), i2 = d2.moment();
  const double inverse_normal = 1.0 / d1.mass + 1.0 / d2.mass;
  const double inverse_tangential = inverse_normal + d1.radius * d1.radius / i1 + d2.radius * d2.radius / i2;
  RoughOutcome out;
  out.impulse = rough_impulse(g_n, g_t, 1.0 / inverse_normal, 1.0 / inverse_tangential, restitution, law);
  const Eigen::Vector2d j = out.impulse.normal * n + out.impulse.tangential * t;
  const double e_tr = 0.5 * (d1.mass * v1.squaredNorm() + d2.mass * v2.squaredNorm());
  const double e_rot = 0.5 * (i1 * w1 * w1 + i2 * w2 * w2);
  v1 += j / d1.mass;
  v2 -= j / d2.mass;
  w1 -= d1.radius * out.impulse.tangential / i1;
  w2 -= d2.radius * out.impulse.tangential / i2;
  out.translational_change = 0.5 * (d1.mass * v1.squaredNorm() + d2.mass * v2.squaredNorm()) - e_tr;
  out.rotational_change = 0.5 * (i1 * w1 * w1 + i2 * w2 * w2) - e_rot;
  return out;
}

// The tangential part at a wall whose inward unit normal is n (pointing from
// the wall to the disk's centre), after the normal part changed the normal
// velocity by normal_impulse / m (the wall's own rule, walls.cpp): the
// contact point's tangential velocity -beta_w times what it was, within
// Coulomb's limit mu normal_impulse. The wall does not move along itself.
inline ContactImpulse rough_wall_tangential(Eigen::Vector2d& v, double& w, const DiskBody& d, const Eigen::Vector2d& n,
                                            double normal_impulse, const TangentialLaw& law) {
  const Eigen::Vector2d t(-n.y(), n.x());
  const double g_t = v.dot(t) - d.radius * w;
  const double i = d.moment();
  const double tangential_mass = 1.0 / (1.0 / d.mass + d.radius * d.radius / i);
  const ContactImpulse j = tangential_impulse(g_t, tangential_mass, normal_impulse, law);
  v += (j.tangential / d.mass) * t;
  w -= d.radius * j.tangential / i;
  return j;
}

}  // namespace granmovie::sim
