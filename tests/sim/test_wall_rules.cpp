// The rules of walls and gravity alone (white-box, sim/src): the first time
// to reach a barrier under gravity, against the roots written out; the first
// contact with a vibrating wall, against a root finder of the test's own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "granmovie/sim/simulation.hpp"
#include "parabolic_flight.hpp"
#include "wall_contact_root.hpp"
#include "walls.hpp"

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

// --- The first contact with a vibrating wall --------------------------------

namespace {

// The gap of wall_contact_root.hpp, and its rate, written out again.
double gap_at(const VibratingGap& g, double t) {
  return g.d - g.w * t - 0.5 * g.a * t * t - g.amplitude * (1 + std::sin(g.psi + g.omega * t));
}
double gap_rate(const VibratingGap& g, double t) {
  return -g.w - g.a * t - g.amplitude * g.omega * std::cos(g.psi + g.omega * t);
}

// An independent reference: the first zero of the gap on [0, until] by
// branch and bound — an interval [t0, t1] holds no zero when both ends are
// positive and the curvature bound K = |a| + A omega^2 keeps the gap above
// min(f(t0), f(t1)) - K (t1 - t0)^2 / 8 > 0; other intervals are halved, the
// left half first, down to `resolution` s. Returns never if there is none.
// From `from` on (a disk that has just left the wall is at its surface at 0).
double reference_first_zero(const VibratingGap& g, double until, double resolution, double from = 0) {
  const double curvature = std::abs(g.a) + g.amplitude * g.omega * g.omega;
  if (gap_at(g, from) <= 0) return from;
  // Dense samples first (a step of 1/200 of a period), then bisection within.
  const double step = std::min(until, 0.005 * 2 * M_PI / g.omega);
  std::vector<std::pair<double, double>> stack;
  for (double t = until; t > from; t -= step) stack.push_back({std::max(from, t - step), t});
  while (!stack.empty()) {
    const auto [t0, t1] = stack.back();
    stack.pop_back();
    const double f0 = gap_at(g, t0), f1 = gap_at(g, t1);
    if (f0 <= 0) return t0;
    const double h = t1 - t0;
    if (std::min(f0, f1) - curvature * h * h / 8 > 0) continue;
    if (h < resolution) {
      if (f1 <= 0) return t1;
      continue;  // a dip shallower than K resolution^2 / 8: not a contact
    }
    const double mid = 0.5 * (t0 + t1);
    stack.push_back({mid, t1});
    stack.push_back({t0, mid});
  }
  return never;
}

// The first contact as the event loop finds it: first_wall_contact, taken
// up again from where it stopped (a WallCheck event) until `until`.
double loop_first_contact(VibratingGap g, double until, double tolerance) {
  double elapsed = 0;
  for (int calls = 0; calls < 100000; ++calls) {
    const WallRoot r = first_wall_contact(g, until - elapsed, tolerance);
    if (r.contact) return elapsed + r.time;
    if (r.time == never || elapsed + r.time > until) return never;
    EXPECT_GT(r.time, 0.0);
    const double s = r.time;
    g.d -= (g.w + 0.5 * g.a * s) * s;
    g.w += g.a * s;
    g.psi += g.omega * s;
    elapsed += s;
  }
  ADD_FAILURE() << "no progress";
  return never;
}

}  // namespace

TEST(VibratingWall, FirstContactAgreesWithAnIndependentRootFinder) {
  // Gamma = A omega^2 / g from 0.1 to 100, frequencies from 1 Hz to 10 kHz,
  // disks starting anywhere from the floor's stroke to a few strokes above,
  // moving either way: the contact is the reference's first zero (to within
  // the rounding of the gap over its rate), never after it.
  const double g = 9.81;
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int contacts = 0, misses = 0;
  for (const double gamma : {0.1, 0.5, 1.0, 3.0, 10.0, 100.0})
    for (const double frequency : {1.0, 20.0, 300.0, 10000.0})
      for (int trial = 0; trial < 12; ++trial) {
        const double omega = 2 * M_PI * frequency, amplitude = gamma * g / (omega * omega);
        // The engine's tolerance in a box 8 strokes high (the stroke may take half the box at most).
        const double tolerance = 1e-13 * 8 * amplitude;
        VibratingGap gap{amplitude * (0.5 + 3 * unit(random)), amplitude * omega * (2 * unit(random) - 1.0), g,
                         amplitude, omega, 2 * M_PI * unit(random)};
        if (gap_at(gap, 0) <= tolerance) gap.d += 2 * amplitude;  // start clear of the wall
        const double until = 20 * 2 * M_PI / omega;
        const double expected = reference_first_zero(gap, until, 1e-9 / omega);
        const double found = loop_first_contact(gap, until, tolerance);
        if (expected == never) {
          ++misses;
          EXPECT_EQ(found, never) << gamma << " " << frequency << " " << trial;
          continue;
        }
        ++contacts;
        ASSERT_LT(found, never) << gamma << " " << frequency << " " << trial;
        EXPECT_LE(gap_at(gap, found), tolerance * 1.01);
        EXPECT_LT(gap_rate(gap, found), 0.0);
        // Never after the first zero; before it by no more than the rounding over the rate.
        const double slack = 4 * tolerance / std::abs(gap_rate(gap, expected)) + 2e-9 / omega;
        EXPECT_LE(found, expected + 2e-9 / omega) << gamma << " " << frequency << " " << trial;
        EXPECT_GE(found, expected - slack) << gamma << " " << frequency << " " << trial;
      }
  EXPECT_GT(contacts, 200);  // nearly every disk falls onto the floor within 20 periods
}

TEST(VibratingWall, OvertakesADiskAtRest) {
  // No gravity, a disk at rest at 1.5 A: the floor, rising from phase 0,
  // meets it when sin(omega t) = 1/2, at omega t = pi / 6.
  const double amplitude = 1e-3, omega = 2 * M_PI * 50;
  const VibratingGap gap{1.5 * amplitude, 0.0, 0.0, amplitude, omega, 0.0};
  const WallRoot r = first_wall_contact(gap, never, 1e-16);
  ASSERT_TRUE(r.contact);
  EXPECT_NEAR(r.time, M_PI / 6 / omega, 1e-12 / omega);
  // A disk thrown down slower than the floor rises, far above: caught up from below all the same.
  const VibratingGap slow{3 * amplitude, 0.01 * amplitude * omega, 0.0, amplitude, 5000.0, -M_PI / 2};
  const double expected = reference_first_zero(slow, 1.0, 1e-12);
  EXPECT_NEAR(loop_first_contact(slow, 1.0, 1e-16), expected, 1e-10);
}

TEST(VibratingWall, GrazingTouchesAreFoundAndNearMissesAreNot) {
  // At rest exactly at the top of the stroke: the floor touches it (within
  // the tolerance, closing) at the first peak, omega t = pi / 2.
  const double amplitude = 1e-3, omega = 2 * M_PI * 20, tolerance = 1e-16;
  const WallRoot touch = first_wall_contact({2 * amplitude, 0.0, 0.0, amplitude, omega, 0.0}, never, tolerance);
  double t = loop_first_contact({2 * amplitude, 0.0, 0.0, amplitude, omega, 0.0}, 1.0, tolerance);
  EXPECT_NEAR(t, M_PI / 2 / omega, 1e-6 / omega);
  EXPECT_LE(touch.time, M_PI / 2 / omega);
  // 1e-12 m above the top of the stroke, with no gravity: never met, over
  // ten periods, however long the search goes on.
  EXPECT_EQ(loop_first_contact({2 * amplitude + 1e-12, 0.0, 0.0, amplitude, omega, 0.0}, 10 * 2 * M_PI / omega,
                               tolerance),
            never);
  // Falling onto the stroke's top at a glancing speed, the wall just below.
  const VibratingGap glancing{2 * amplitude + 1e-9, 1e-6, 0.0, amplitude, omega, -M_PI / 2};
  EXPECT_NEAR(loop_first_contact(glancing, 1.0, tolerance), reference_first_zero(glancing, 1.0, 1e-13), 1e-9);
}

TEST(VibratingWall, ABouncingDiskFollowsTheTestsOwnIntegration) {
  // One disk on a floor vibrating at 30 Hz, A = 1 mm (Gamma = 3.6), r_w = 0.9,
  // under gravity: its height against an integration of the same rules by the
  // test, contact by contact with reference_first_zero (a few bounces: the
  // bouncing ball is chaotic, rounding grows tenfold a bounce).
  const double a = 0.005, g = 9.81, amplitude = 1e-3, omega = 2 * M_PI * 30, phase = 0.3, r = 0.9;
  granmovie::sim::Scene s;
  s.width = 0.1;
  s.height = 0.2;
  s.species.push_back({"disk", a, 1, 1.0, {}});
  s.boundary_z = Boundary::Walls;
  s.walls[0] = WallSpec{r, amplitude, 30.0, phase, {}};
  s.walls[1] = WallSpec{};
  s.gravity = {0, -g};
  s.frame_interval = 1e-3;
  s.duration = 0.6;
  granmovie::sim::Simulation simulation(s, {Eigen::Vector2d(0.05, 0.02)}, {Eigen::Vector2d(0, 0)}, {0});
  std::vector<granmovie::Frame> frames;
  granmovie::sim::RunCallbacks callbacks;
  callbacks.frame = [&](const granmovie::Frame& f) { frames.push_back(f); };
  simulation.run(callbacks);
  // The test's own integration: flights from contact to contact.
  struct Flight {
    double t, z, vz;
  };
  std::vector<Flight> flights{{0.0, 0.02, 0.0}};
  while (flights.back().t < 0.6) {
    const Flight& f = flights.back();
    const VibratingGap gap{f.z - a, -f.vz, g, amplitude, omega, phase + omega * f.t};
    // 0.1 us after a contact the disk is clear of the floor (it leaves at
    // 0.1 m/s or more; the gap's curvature is below 50 m/s^2).
    const double s_contact = reference_first_zero(gap, 1.0, 1e-14, flights.size() > 1 ? 1e-7 : 0.0);
    ASSERT_LT(s_contact, never);
    const double t = f.t + s_contact, wall_speed = amplitude * omega * std::cos(omega * t + phase);
    const double vz = f.vz - g * s_contact;
    flights.push_back({t, a + amplitude * (1 + std::sin(omega * t + phase)), wall_speed - r * (vz - wall_speed)});
  }
  ASSERT_GE(flights.size(), 4u);
  ASSERT_EQ(frames.size(), 601u);
  for (const auto& frame : frames) {
    std::size_t k = 0;
    while (k + 1 < flights.size() && flights[k + 1].t <= frame.time) ++k;
    const double u = frame.time - flights[k].t;
    const double z = flights[k].z + flights[k].vz * u - 0.5 * g * u * u;
    EXPECT_NEAR(frame.position[0][1], z, 1e-8) << frame.time;
  }
  EXPECT_EQ(simulation.stats().wall_collisions, static_cast<std::int64_t>(flights.size()) - 2);
}

// --- Thermal walls ------------------------------------------------------------

TEST(ThermalWall, SendsDisksBackWithTheFluxMaxwellian) {
  // 200,000 contacts with a thermal floor at T = 1.5, mass 2: the normal
  // speed has the CDF 1 - exp(-m v^2 / 2T), the tangential one the Gaussian's
  // of variance T/m. Kolmogorov-Smirnov distances below 1.63 / sqrt(n), the
  // 1 % level; second moments 2T/m and T/m within 1 %.
  granmovie::sim::Scene s;
  s.width = s.height = 1.0;
  s.boundary_z = Boundary::Walls;
  s.walls[0] = WallSpec{1.0, 0, 0, 0, 1.5};
  s.walls[1] = WallSpec{};
  const Walls walls(s);
  ASSERT_TRUE(walls.thermal(WallSide::Bottom));
  Rng rng(11);
  const double m = 2.0, T = 1.5;
  const std::size_t n = 200000;
  std::vector<double> normal(n), tangential(n);
  for (std::size_t k = 0; k < n; ++k) {
    Eigen::Vector2d r(0.5, 0.0101), v(0.3, -0.7);
    walls.rebound(WallSide::Bottom, r, v, 0.01, m, 0.0, false, rng);
    EXPECT_EQ(r.y(), 0.01);  // put on the surface
    normal[k] = v.y();
    tangential[k] = v.x();
  }
  std::sort(normal.begin(), normal.end());
  std::sort(tangential.begin(), tangential.end());
  double d_normal = 0, d_tangential = 0, second_normal = 0, second_tangential = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double below = static_cast<double>(k) / n, above = static_cast<double>(k + 1) / n;
    const double cdf_n = 1 - std::exp(-m * normal[k] * normal[k] / (2 * T));
    const double cdf_t = 0.5 * std::erfc(-tangential[k] / std::sqrt(2 * T / m));
    d_normal = std::max({d_normal, std::abs(cdf_n - below), std::abs(cdf_n - above)});
    d_tangential = std::max({d_tangential, std::abs(cdf_t - below), std::abs(cdf_t - above)});
    second_normal += normal[k] * normal[k] / n;
    second_tangential += tangential[k] * tangential[k] / n;
  }
  EXPECT_GT(normal.front(), 0.0);  // always away from the wall
  EXPECT_LT(d_normal, 1.63 / std::sqrt(n));
  EXPECT_LT(d_tangential, 1.63 / std::sqrt(n));
  EXPECT_NEAR(second_normal, 2 * T / m, 0.01 * 2 * T / m);
  EXPECT_NEAR(second_tangential, T / m, 0.01 * T / m);
}
