// Eq. (1) against its defining properties, and the contact-time prediction
// against geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "granmovie/sim/collision.hpp"
#include "granmovie/sim/random.hpp"

using Eigen::Vector2d;
using granmovie::sim::collide;
using granmovie::sim::contact_time;
using granmovie::sim::never;

TEST(Collision, ConservesMomentumAndLosesTheTheoreticalEnergy) {
  granmovie::sim::Rng rng(7);
  for (int trial = 0; trial < 10000; ++trial) {
    const double m1 = 0.1 + 10 * rng.uniform(), m2 = 0.1 + 10 * rng.uniform();
    const double r = rng.uniform();
    const double angle = 6.283185307179586 * rng.uniform();
    const Vector2d n(std::cos(angle), std::sin(angle));
    Vector2d v1(rng.normal(), rng.normal()), v2(rng.normal(), rng.normal());
    if ((v1 - v2).dot(n) >= 0) std::swap(v1, v2);  // make them approach along n
    const Vector2d p_before = m1 * v1 + m2 * v2;
    const double e_before = 0.5 * m1 * v1.squaredNorm() + 0.5 * m2 * v2.squaredNorm();
    const double vn = (v1 - v2).dot(n);
    const Vector2d t(-n.y(), n.x());
    const double vt = (v1 - v2).dot(t);
    const auto out = collide(v1, v2, m1, m2, n, r);
    const double m_red = m1 * m2 / (m1 + m2);
    const Vector2d p_after = m1 * v1 + m2 * v2;
    const double e_after = 0.5 * m1 * v1.squaredNorm() + 0.5 * m2 * v2.squaredNorm();
    EXPECT_LE((p_after - p_before).norm(), 1e-14 * (m1 + m2) * (1 + p_before.norm()));
    const double loss = 0.5 * (1 - r * r) * m_red * vn * vn;
    EXPECT_NEAR(e_before - e_after, loss, 1e-13 * e_before);
    EXPECT_NEAR(out.energy_loss, loss, 1e-13 * e_before);
    // Normal relative velocity reversed and scaled by r, tangential unchanged.
    EXPECT_NEAR((v1 - v2).dot(n), -r * vn, 1e-13 * (1 + std::abs(vn)));
    EXPECT_NEAR((v1 - v2).dot(t), vt, 1e-13 * (1 + std::abs(vt)));
    EXPECT_NEAR(out.impulse, (1 + r) * m_red * -vn, 1e-13 * (1 + std::abs(out.impulse)));
  }
}

TEST(Collision, PaperMassRatioHeadOn) {
  // m_L = 8 m_S, head-on, elastic: v1' = (m1 - m2)/(m1 + m2) v1 for v2 = 0.
  Vector2d v1(1, 0), v2(0, 0);
  collide(v1, v2, 1.0, 8.0, Vector2d(-1, 0), 1.0);
  EXPECT_NEAR(v1.x(), -7.0 / 9.0, 1e-15);
  EXPECT_NEAR(v2.x(), 2.0 / 9.0, 1e-15);
}

TEST(ContactTime, MatchesGeometry) {
  // Disks of sigma = 1 on a line, gap 3, closing at speed 2: contact after 1.5.
  EXPECT_DOUBLE_EQ(contact_time(Vector2d(4, 0), Vector2d(-2, 0), 1.0), 1.5);
  // Offset by b = 0.6: contact when the separation along x is sqrt(1 - 0.36) = 0.8.
  EXPECT_NEAR(contact_time(Vector2d(4, 0.6), Vector2d(-1, 0), 1.0), 4 - 0.8, 1e-14);
  // Miss: impact parameter above sigma.
  EXPECT_EQ(contact_time(Vector2d(4, 1.2), Vector2d(-1, 0), 1.0), never);
  // Receding.
  EXPECT_EQ(contact_time(Vector2d(4, 0), Vector2d(1, 0), 1.0), never);
}

TEST(ContactTime, StableRuleForOverlaps) {
  // Overlapping by rounding: approaching collides now, receding is ignored.
  EXPECT_EQ(contact_time(Vector2d(1 - 1e-12, 0), Vector2d(-1, 0), 1.0), 0.0);
  EXPECT_EQ(contact_time(Vector2d(1 - 1e-12, 0), Vector2d(1, 0), 1.0), never);
  EXPECT_EQ(contact_time(Vector2d(0.5, 0), Vector2d(-1, 0), 1.0), 0.0);
}
