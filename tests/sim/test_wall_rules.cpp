// The rules of walls and gravity alone (white-box, sim/src): the first time
// to reach a barrier under gravity, against the roots written out.
#include <gtest/gtest.h>

#include <cmath>

#include "parabolic_flight.hpp"

using namespace granmovie::sim;

TEST(ParabolicFlight, TimeToReachIsTheFirstRootApproaching) {
  // d - w t - a t^2 / 2 = 0, by the textbook formula, where it is well conditioned.
  EXPECT_DOUBLE_EQ(time_to_reach(1.0, 2.0, 0.0), 0.5);
  EXPECT_EQ(time_to_reach(1.0, -2.0, 0.0), never);
  EXPECT_DOUBLE_EQ(time_to_reach(1.0, 0.0, 2.0), 1.0);                       // falls from rest
  EXPECT_DOUBLE_EQ(time_to_reach(1.0, -1.0, 2.0), (1.0 + std::sqrt(5.0)) / 2.0);  // thrown away, falls back
  EXPECT_EQ(time_to_reach(1.0, 1.0, -1.0), never);                           // decelerated: turns at 0.5 before it
  EXPECT_DOUBLE_EQ(time_to_reach(1.0, 2.0, -1.0), 2.0 - std::sqrt(2.0));
  // Tiny distances without cancellation: 1e-20 m at 1 m/s is 1e-20 s.
  EXPECT_NEAR(time_to_reach(1e-20, 1.0, 9.81), 1e-20, 1e-35);
  EXPECT_NEAR(time_to_reach(1e-20, 1.0, -9.81), 1e-20, 1e-35);
  // At the barrier: approaching, now; receding under a pull back, after the flight out and back.
  EXPECT_EQ(time_to_reach(0.0, 1.0, 9.81), 0.0);
  EXPECT_EQ(time_to_reach(-1e-18, 1.0, 9.81), 0.0);
  EXPECT_DOUBLE_EQ(time_to_reach(0.0, -1.0, 9.81), 2.0 / 9.81);
  EXPECT_EQ(time_to_reach(0.0, -1.0, 0.0), never);
  EXPECT_EQ(time_to_reach(0.0, -1.0, -9.81), never);
}

TEST(ParabolicFlight, FirstExitOfAnIntervalEitherWay) {
  // Thrown up at 1 m/s under g = -10 from 0.5 in [0, 1]: turns at 0.55, falls out below.
  const Exit e = first_exit(0.5, 1.0, -10.0, 0.0, 1.0);
  EXPECT_FALSE(e.up);
  EXPECT_NEAR(e.time, (1.0 + std::sqrt(11.0)) / 10.0, 1e-15);
  // Fast enough to reach the top: 0.5 = 4 t - 5 t^2, t = (4 - sqrt 6) / 10 (the first root).
  const Exit up = first_exit(0.5, 4.0, -10.0, 0.0, 1.0);
  EXPECT_TRUE(up.up);
  EXPECT_NEAR(up.time, (4.0 - std::sqrt(6.0)) / 10.0, 1e-15);
  // At rest without gravity: never.
  EXPECT_EQ(first_exit(0.5, 0.0, 0.0, 0.0, 1.0).time, never);
}
