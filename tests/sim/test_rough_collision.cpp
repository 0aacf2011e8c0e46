// The rough collision rule (rough_collision.hpp) against its defining
// properties for random pairs: linear momentum, angular momentum about the
// contact point, the contact velocity's normal part -r and tangential part
// -beta times what it was, the closed-form energy loss
//   dE = -(1 - r^2) m_n g_n^2 / 2 - (1 - beta^2) m_t g_t^2 / 2,
// and Walton's friction: the tangential impulse never above mu times the
// normal one, sliding contacts exactly at it, sticking ones as without friction.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "granmovie/sim/collision.hpp"
#include "granmovie/sim/random.hpp"
#include "granmovie/sim/rough_collision.hpp"

namespace {

using Eigen::Vector2d;
using granmovie::sim::collide;
using granmovie::sim::collide_rough;
using granmovie::sim::DiskBody;
using granmovie::sim::Rng;
using granmovie::sim::TangentialLaw;

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

struct Pair {
  DiskBody d1, d2;
  Vector2d n, v1, v2;
  double w1 = 0, w2 = 0;
  double r = 1;
};

Pair random_pair(Rng& rng) {
  Pair p;
  p.d1 = {0.1 + 10 * rng.uniform(), 0.2 + rng.uniform(), 0.05 + 0.95 * rng.uniform()};
  p.d2 = {0.1 + 10 * rng.uniform(), 0.2 + rng.uniform(), 0.05 + 0.95 * rng.uniform()};
  const double angle = 6.283185307179586 * rng.uniform();
  p.n = Vector2d(std::cos(angle), std::sin(angle));
  p.v1 = Vector2d(rng.normal(), rng.normal());
  p.v2 = Vector2d(rng.normal(), rng.normal());
  if ((p.v1 - p.v2).dot(p.n) >= 0) std::swap(p.v1, p.v2);  // approaching along n
  p.w1 = 3 * rng.normal();
  p.w2 = 3 * rng.normal();
  p.r = rng.uniform();
  return p;
}

// The contact velocity's parts (the rule's g), computed here from its definition.
double normal_part(const Pair& p) { return (p.v1 - p.v2).dot(p.n); }
double tangential_part(const Pair& p) {
  const Vector2d t(-p.n.y(), p.n.x());
  // Rim velocities at the contact point: disk 1 touches at -a1 n, disk 2 at +a2 n;
  // w x r = w (-r_y, r_x) in 2D.
  const Vector2d c1 = -p.d1.radius * p.n, c2 = p.d2.radius * p.n;
  const Vector2d u1 = p.v1 + p.w1 * Vector2d(-c1.y(), c1.x()), u2 = p.v2 + p.w2 * Vector2d(-c2.y(), c2.x());
  return (u1 - u2).dot(t);
}
double energy(const Pair& p) {
  return 0.5 * (p.d1.mass * p.v1.squaredNorm() + p.d2.mass * p.v2.squaredNorm() + p.d1.moment() * p.w1 * p.w1 +
                p.d2.moment() * p.w2 * p.w2);
}
// Angular momentum about the contact point (the origin): disk 1 centred at a1 n, disk 2 at -a2 n.
double angular_momentum(const Pair& p) {
  return p.d1.mass * cross(p.d1.radius * p.n, p.v1) + p.d1.moment() * p.w1 +
         p.d2.mass * cross(-p.d2.radius * p.n, p.v2) + p.d2.moment() * p.w2;
}

TEST(RoughCollision, ConservesMomentaAndSetsTheContactVelocity) {
  Rng rng(11);
  for (int trial = 0; trial < 20000; ++trial) {
    Pair p = random_pair(rng);
    const double beta = -1 + 2 * rng.uniform();
    const Vector2d momentum = p.d1.mass * p.v1 + p.d2.mass * p.v2;
    const double angular = angular_momentum(p), e = energy(p);
    const double g_n = normal_part(p), g_t = tangential_part(p);
    const double m_n = 1 / (1 / p.d1.mass + 1 / p.d2.mass);
    const double m_t = 1 / (1 / p.d1.mass + 1 / p.d2.mass + 1 / (p.d1.inertia * p.d1.mass) +
                            1 / (p.d2.inertia * p.d2.mass));
    const auto out = collide_rough(p.v1, p.w1, p.v2, p.w2, p.d1, p.d2, p.n, p.r, {beta});
    const double scale = 1 + std::abs(g_n) + std::abs(g_t);
    EXPECT_LE((p.d1.mass * p.v1 + p.d2.mass * p.v2 - momentum).norm(), 1e-13 * (1 + momentum.norm()));
    EXPECT_NEAR(angular_momentum(p), angular, 1e-12 * (1 + std::abs(angular) + e));
    EXPECT_NEAR(normal_part(p), -p.r * g_n, 1e-12 * scale);
    EXPECT_NEAR(tangential_part(p), -beta * g_t, 1e-12 * scale);
    const double loss = 0.5 * (1 - p.r * p.r) * m_n * g_n * g_n + 0.5 * (1 - beta * beta) * m_t * g_t * g_t;
    EXPECT_NEAR(e - energy(p), loss, 1e-12 * e);
    EXPECT_NEAR(out.translational_change + out.rotational_change, -loss, 1e-12 * e);
    EXPECT_FALSE(out.impulse.sliding);
  }
}

TEST(RoughCollision, ElasticAtBetaPlusOrMinusOne) {
  Rng rng(12);
  for (int trial = 0; trial < 5000; ++trial) {
    Pair p = random_pair(rng);
    const double beta = trial % 2 ? 1.0 : -1.0;
    const double e = energy(p);
    collide_rough(p.v1, p.w1, p.v2, p.w2, p.d1, p.d2, p.n, 1.0, {beta});
    EXPECT_NEAR(energy(p), e, 1e-13 * e);
  }
}

TEST(RoughCollision, SmoothLimitIsEquationOne) {
  // beta = -1: no tangential impulse, spins untouched, velocities as Eq. (1).
  Rng rng(13);
  for (int trial = 0; trial < 2000; ++trial) {
    Pair p = random_pair(rng);
    Vector2d v1 = p.v1, v2 = p.v2;
    const double w1 = p.w1, w2 = p.w2;
    collide(v1, v2, p.d1.mass, p.d2.mass, p.n, p.r);
    const auto out = collide_rough(p.v1, p.w1, p.v2, p.w2, p.d1, p.d2, p.n, p.r, {-1.0});
    EXPECT_EQ(out.impulse.tangential, 0.0);
    EXPECT_EQ(p.w1, w1);
    EXPECT_EQ(p.w2, w2);
    EXPECT_LE((p.v1 - v1).norm() + (p.v2 - v2).norm(), 1e-13 * (1 + v1.norm() + v2.norm()));
  }
}

TEST(RoughCollision, FrictionHoldsTheTangentialImpulseToMuTimesTheNormal) {
  Rng rng(14);
  int sliding = 0, sticking = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    Pair p = random_pair(rng);
    const double beta = -1 + 2 * rng.uniform(), mu = 0.5 * rng.uniform();
    Pair free = p;
    const auto unlimited = collide_rough(free.v1, free.w1, free.v2, free.w2, free.d1, free.d2, free.n, free.r, {beta});
    const double g_n = normal_part(p), g_t = tangential_part(p);
    const Vector2d momentum = p.d1.mass * p.v1 + p.d2.mass * p.v2;
    const double angular = angular_momentum(p);
    const auto out = collide_rough(p.v1, p.w1, p.v2, p.w2, p.d1, p.d2, p.n, p.r, {beta, mu});
    EXPECT_LE(std::abs(out.impulse.tangential), mu * out.impulse.normal * (1 + 1e-15));
    EXPECT_LE((p.d1.mass * p.v1 + p.d2.mass * p.v2 - momentum).norm(), 1e-13 * (1 + momentum.norm()));
    EXPECT_NEAR(angular_momentum(p), angular, 1e-12 * (1 + std::abs(angular) + energy(p)));
    const double scale = 1 + std::abs(g_n) + std::abs(g_t);
    if (std::abs(unlimited.impulse.tangential) <= mu * unlimited.impulse.normal) {
      // Sticking: the contact is exactly the frictionless one.
      ++sticking;
      EXPECT_FALSE(out.impulse.sliding);
      EXPECT_NEAR(tangential_part(p), -beta * g_t, 1e-12 * scale);
    } else {
      // Sliding: at the limit, with Walton's effective beta (the issue's
      // closed form; for equal q, m_n/m_t = 1 + 1/q).
      ++sliding;
      EXPECT_TRUE(out.impulse.sliding);
      EXPECT_NEAR(std::abs(out.impulse.tangential), mu * out.impulse.normal, 1e-13 * (1 + out.impulse.normal));
      const double m_n = 1 / (1 / p.d1.mass + 1 / p.d2.mass);
      const double m_t = 1 / (1 / p.d1.mass + 1 / p.d2.mass + 1 / (p.d1.inertia * p.d1.mass) +
                              1 / (p.d2.inertia * p.d2.mass));
      const double beta_eff = std::min(beta, -1 + mu * (1 + p.r) * (m_n / m_t) * std::abs(g_n) / std::abs(g_t));
      EXPECT_NEAR(tangential_part(p), -beta_eff * g_t, 1e-12 * scale);
      // Sliding slows the slip but never reverses it past what beta asks.
      EXPECT_LT(beta_eff, beta);
    }
  }
  EXPECT_GT(sliding, 1000);
  EXPECT_GT(sticking, 1000);
}

TEST(RoughCollision, RecedingPairIsLeftAlone) {
  Vector2d v1(1, 0), v2(-1, 0);
  double w1 = 2, w2 = -3;
  const auto out = collide_rough(v1, w1, v2, w2, {}, {}, Vector2d(1, 0), 0.5, {1.0});
  EXPECT_EQ(out.impulse.normal, 0.0);
  EXPECT_EQ(v1, Vector2d(1, 0));
  EXPECT_EQ(w1, 2.0);
}

TEST(RoughWallContact, TangentialRuleAndAngularMomentumAboutTheContact) {
  Rng rng(15);
  for (int trial = 0; trial < 5000; ++trial) {
    const DiskBody d{0.1 + 10 * rng.uniform(), 0.2 + rng.uniform(), 0.05 + 0.95 * rng.uniform()};
    const double angle = 6.283185307179586 * rng.uniform();
    const Vector2d n(std::cos(angle), std::sin(angle)), t(-n.y(), n.x());
    Vector2d v(rng.normal(), rng.normal());
    double w = 3 * rng.normal();
    const double beta = -1 + 2 * rng.uniform();
    const double g_t = v.dot(t) - d.radius * w;
    // Angular momentum about the contact point (the disk's centre at a n).
    const auto angular = [&] { return d.mass * cross(d.radius * n, v) + d.moment() * w; };
    const double before = angular();
    const double normal_impulse = 1 + rng.uniform();  // some normal impulse, as the wall's own rule gave
    v += (normal_impulse / d.mass) * n;
    granmovie::sim::rough_wall_tangential(v, w, d, n, normal_impulse, {beta});
    EXPECT_NEAR(v.dot(t) - d.radius * w, -beta * g_t, 1e-12 * (1 + std::abs(g_t)));
    EXPECT_NEAR(angular(), before, 1e-12 * (1 + std::abs(before) + d.mass * v.squaredNorm()));
  }
}

}  // namespace
