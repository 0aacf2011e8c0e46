// Walls and gravity in whole simulations, against closed forms and
// conservation laws: a disk between static walls follows the reflected
// straight line, no pair meets through a wall, a closed elastic gas keeps its
// energy (and an inelastic wall's work is the energy lost), a disk under
// gravity flies on its parabola and bounces on a floor as the closed form
// says, and E_kin + E_pot stays constant in an elastic gas under gravity;
// thermal walls bring a gas to their temperature, and over a thermal floor a
// dilute gas under gravity follows the barometric law; a settling bed collapses
// without tc and rests with it.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <utility>
#include <vector>

#include "granmovie/sim/simulation.hpp"
#include "scenes.hpp"
#include "statistics.hpp"

using namespace granmovie;
using Eigen::Vector2d;

namespace {

// A coordinate moving at constant speed between two elastic walls: the
// unfolded line u0 + v t folded into [lo, hi].
double reflected(double u0, double v, double t, double lo, double hi) {
  const double span = hi - lo;
  double y = std::fmod(u0 - lo + v * t, 2 * span);
  if (y < 0) y += 2 * span;
  return lo + (y <= span ? y : 2 * span - y);
}

// The potential energy -sum m g.r of a frame.
double potential_energy(const Frame& f, const sim::Scene& s) {
  double e = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double m = s.species_mass(static_cast<std::size_t>(f.species[i]));
    e -= m * (s.gravity[0] * f.position[i][0] + s.gravity[1] * f.position[i][1]);
  }
  return e;
}

}  // namespace

TEST(Walls, DiskBetweenStaticWallsFollowsTheReflectedLine) {
  sim::Scene s = test::one_disk(1.0, 0.8, 0.01);
  test::close_with_walls(s, true, true);
  s.frame_interval = 0.05;
  s.duration = 5.0;
  const Vector2d r0(0.3, 0.6), v0(0.7, -1.3);
  sim::Simulation simulation(s, {r0}, {v0}, {0});
  std::vector<Frame> frames;
  simulation.run(test::on_frame([&](const Frame& f) { frames.push_back(f); }));
  ASSERT_EQ(frames.size(), 101u);
  for (const Frame& f : frames) {
    EXPECT_NEAR(f.position[0][0], reflected(r0.x(), v0.x(), f.time, 0.01, 0.99), 1e-12) << f.time;
    EXPECT_NEAR(f.position[0][1], reflected(r0.y(), v0.y(), f.time, 0.01, 0.79), 1e-12) << f.time;
    EXPECT_NEAR(std::abs(f.velocity[0][0]), 0.7, 1e-15);
    EXPECT_NEAR(std::abs(f.velocity[0][1]), 1.3, 1e-15);
    ASSERT_EQ(f.walls.size(), 4u);
    EXPECT_TRUE(f.walls[0].present && f.walls[3].present);
  }
  // 5 s at 0.7 m/s over 0.98 m: 3 or 4 contacts with the side walls; at 1.3 m/s over 0.78 m, 8 with floor and ceiling.
  const auto contacts = simulation.stats().wall_collisions;
  EXPECT_GE(contacts, 11);
  EXPECT_LE(contacts, 13);
}

TEST(Walls, NoPairMeetsThroughAWall) {
  // Two disks 0.0202 m apart through the periodic edge, each flying toward
  // it: with the side periodic they collide there; with walls, never.
  for (const bool walls : {false, true}) {
    sim::Scene s = test::one_disk(0.1, 0.1, 0.01);
    s.species[0].count = 2;
    if (walls) test::close_with_walls(s, true, false);
    sim::Simulation simulation(s, {Vector2d(0.0101, 0.05), Vector2d(0.0899, 0.05)},
                               {Vector2d(-1.0, 0.0), Vector2d(1.0, 0.0)}, {0, 0});
    simulation.run_until(0.01);
    EXPECT_EQ(simulation.stats().collisions, walls ? 0 : 1) << walls;
    EXPECT_EQ(simulation.stats().wall_collisions, walls ? 2 : 0) << walls;
  }
}

TEST(Walls, ElasticGasInAClosedBoxKeepsItsEnergyAndItsPlace) {
  // Many disks, and few (a grid of 2 x 2 cells): the neighbourhoods cut at
  // the walls either way.
  for (const std::int64_t n : {400, 6}) {
    sim::Scene s = test::monodisperse(n, n > 10 ? 0.3 : 0.15, 1.0, 5);
    test::close_with_walls(s, true, true);
    sim::Simulation simulation(s);
    const double e0 = simulation.kinetic_energy();
    simulation.run_until(n > 10 ? 1.0 : 20.0);
    EXPECT_NEAR(simulation.kinetic_energy() / e0, 1.0, 1e-11) << n;
    EXPECT_GT(simulation.stats().wall_collisions, n > 10 ? 1000 : 50) << n;
    EXPECT_GT(simulation.stats().collisions, n > 10 ? 10000 : 5) << n;
    EXPECT_GE(simulation.min_contact_ratio(), 1 - 1e-9) << n;
    EXPECT_EQ(simulation.stats().overlaps, 0) << n;
    const Frame f = simulation.frame();
    const double a = s.species[0].radius;
    for (const auto& r : f.position) {
      EXPECT_GE(r[0] - a, -1e-12);
      EXPECT_LE(r[0] + a, 1 + 1e-12);
      EXPECT_GE(r[1] - a, -1e-12);
      EXPECT_LE(r[1] + a, 1 + 1e-12);
    }
  }
}

TEST(Walls, InelasticWallsWorkIsTheEnergyTheGasLoses) {
  sim::Scene s = test::monodisperse(300, 0.2, 1.0, 9);
  test::close_with_walls(s, true, true, sim::WallSpec{0.7, 0, 0, 0, {}});
  test::wall(s, sim::WallSide::Top).restitution = 1.0;  // the ceiling elastic: its work is zero
  s.series_interval = 0.05;
  s.duration = 1.0;
  sim::Simulation simulation(s);
  const double e0 = simulation.kinetic_energy();
  simulation.run();
  const sim::Series& series = simulation.series();
  ASSERT_EQ(series.time.size(), 20u);
  ASSERT_EQ(series.wall_collisions.size(), 4 * series.time.size());
  ASSERT_EQ(series.wall_work.size(), 4 * series.time.size());
  EXPECT_TRUE(series.potential_energy.empty());  // no gravity, no potential energy
  const std::size_t last = series.time.size() - 1;
  double work = 0;
  std::int64_t contacts = 0;
  for (std::size_t w = 0; w < 4; ++w) {
    work += series.wall_work[4 * last + w];
    contacts += series.wall_collisions[4 * last + w];
    EXPECT_GT(series.wall_collisions[4 * last + w], 100) << w;
    // cumulative: never falling
    for (std::size_t k = 1; k <= last; ++k) EXPECT_GE(series.wall_collisions[4 * k + w], series.wall_collisions[4 * (k - 1) + w]);
  }
  EXPECT_EQ(series.wall_work[4 * last + 1], 0.0);
  EXPECT_EQ(contacts, simulation.stats().wall_collisions);
  EXPECT_LT(work, -0.1 * e0);
  EXPECT_NEAR(simulation.kinetic_energy() - e0, work, 1e-9 * e0);
}

TEST(Gravity, FreeFlightIsTheParabola) {
  // A periodic box: the disk falls through floor and ceiling over and over,
  // crossing cells all the way, on r0 + v0 t + g t^2 / 2.
  sim::Scene s = test::one_disk(1.0, 1.0, 0.01);
  s.gravity = {0.3, -9.81};
  s.frame_interval = 0.01;
  s.duration = 1.5;
  const Vector2d r0(0.2, 0.3), v0(0.4, 3.0), g(0.3, -9.81);
  sim::Simulation simulation(s, {r0}, {v0}, {0});
  std::vector<Frame> frames;
  simulation.run(test::on_frame([&](const Frame& f) { frames.push_back(f); }));
  ASSERT_EQ(frames.size(), 151u);
  for (const Frame& f : frames) {
    const Vector2d r = r0 + v0 * f.time + 0.5 * f.time * f.time * g, v = v0 + g * f.time;
    const auto wrapped = [](double x) { return x - std::floor(x); };
    EXPECT_NEAR(f.position[0][0], wrapped(r.x()), 1e-12) << f.time;
    EXPECT_NEAR(f.position[0][1], wrapped(r.y()), 1e-11) << f.time;
    EXPECT_NEAR(f.velocity[0][0], v.x(), 1e-13) << f.time;
    EXPECT_NEAR(f.velocity[0][1], v.y(), 1e-12) << f.time;
  }
  // Up 0.46 m and down 6.96 m through rows of 1/6 m (a grid of 6 x 6 for one
  // disk), 0.94 m along x: about 50 crossings of cells on the way.
  EXPECT_GE(simulation.stats().cell_crossings, 45);
  EXPECT_LE(simulation.stats().cell_crossings, 52);
}

TEST(Gravity, ADiskBouncesOnAFloorAsTheClosedFormSays) {
  // Dropped from rest at height z0 on a floor of restitution r: it meets the
  // floor at t1 = sqrt(2 h / g) (h = z0 - a) at speed g t1, and leaves the
  // k-th contact at r^k g t1, flying 2 r^k t1 before the next.
  const double a = 0.01, z0 = 0.5, g = 9.81, r = 0.9;
  sim::Scene s = test::one_disk(1.0, 1.0, a);
  test::close_with_walls(s, false, true, sim::WallSpec{r, 0, 0, 0, {}});
  s.gravity = {0, -g};
  s.frame_interval = 0.01;
  s.duration = 3.0;
  sim::Simulation simulation(s, {Vector2d(0.5, z0)}, {Vector2d(0.25, 0.0)}, {0});
  std::vector<Frame> frames;
  simulation.run(test::on_frame([&](const Frame& f) { frames.push_back(f); }));
  const double t1 = std::sqrt(2 * (z0 - a) / g);
  auto height = [&](double t) {  // the closed form
    if (t < t1) return z0 - 0.5 * g * t * t;
    double start = t1, speed = r * g * t1;
    while (t > start + 2 * speed / g) {
      start += 2 * speed / g;
      speed *= r;
    }
    const double u = t - start;
    return a + speed * u - 0.5 * g * u * u;
  };
  int bounces_seen = 0;
  for (const Frame& f : frames) {
    EXPECT_NEAR(f.position[0][1], height(f.time), 1e-11) << f.time;
    EXPECT_NEAR(f.position[0][0], 0.5 + 0.25 * f.time - std::floor(0.5 + 0.25 * f.time), 1e-12);
    if (f.time > t1) bounces_seen = 1;
  }
  EXPECT_EQ(bounces_seen, 1);
  // Contacts by t = 3 s: t1 + 2 t1 (r + r^2 + ... + r^k) <= 3.
  int expected = 0;
  for (double t = t1, speed = r * g * t1; t <= 3.0; t += 2 * speed / g, speed *= r) ++expected;
  EXPECT_EQ(simulation.stats().wall_collisions, expected);
}

TEST(Gravity, ElasticGasUnderGravityKeepsKineticPlusPotentialEnergy) {
  // A closed elastic box under tilted gravity: thousands of contacts with
  // disks and walls, E_kin + E_pot constant.
  sim::Scene s = test::monodisperse(300, 0.15, 1.0, 4);
  test::close_with_walls(s, true, true);
  s.gravity = {2.0, -9.81};
  s.series_interval = 0.1;
  s.duration = 2.0;
  sim::Simulation simulation(s);
  const double e0 = simulation.kinetic_energy() + potential_energy(simulation.frame(), s);
  simulation.run();
  const Frame f = simulation.frame();
  const double e1 = simulation.kinetic_energy() + potential_energy(f, s);
  EXPECT_GT(simulation.stats().collisions, 20000);
  EXPECT_GT(simulation.stats().wall_collisions, 2000);
  EXPECT_NEAR(e1 / e0, 1.0, 1e-10);
  EXPECT_GE(simulation.min_contact_ratio(), 1 - 1e-9);
  // The series' potential energy is the frame's.
  ASSERT_EQ(simulation.series().potential_energy.size(), 20u);
  EXPECT_NEAR(simulation.series().potential_energy.back(), potential_energy(f, s), 1e-12 * std::abs(e0));
  const double a = s.species[0].radius;
  for (const auto& r : f.position) {
    EXPECT_GE(r[1] - a, -1e-12);
    EXPECT_GE(r[0] - a, -1e-12);
    EXPECT_LE(r[0] + a, 1 + 1e-12);
  }
}

TEST(ThermalWalls, BringAnElasticGasToTheirTemperature) {
  // Elastic disks between a thermal floor and a thermal ceiling at T = 2
  // (x periodic), started at T = 0.5: in equilibrium the gas has the walls'
  // temperature, <m v^2 / 2> = T. Measured over the second half of 16 s
  // (blocks of 1 s), within 4 standard errors and 3 %.
  sim::Scene s = test::monodisperse(200, 0.1, 1.0, 21);
  s.initial_temperature = 0.5;
  test::close_with_walls(s, false, true, sim::WallSpec{1.0, 0, 0, 0, 2.0});
  s.series_interval = 0.1;
  s.duration = 16.0;
  sim::Simulation simulation(s);
  simulation.run();
  const auto& t = simulation.series().temperature;
  ASSERT_EQ(t.size(), 160u);
  const std::vector<double> late(t.begin() + 80, t.end());
  const test::Estimate e = test::block_estimate(late, 8);
  EXPECT_NEAR(e.mean, 2.0, std::max(4 * e.error, 0.0));
  EXPECT_NEAR(e.mean, 2.0, 0.06);
  // The walls did the heating: work in at floor and ceiling.
  const auto& work = simulation.series().wall_work;
  EXPECT_GT(work[4 * 159 + 0] + work[4 * 159 + 1], 0.0);
  EXPECT_EQ(work[4 * 159 + 2], 0.0);  // no side walls
}

TEST(ThermalWalls, ADiluteElasticGasOverAThermalFloorFollowsTheBarometricLaw) {
  // Elastic disks (area fraction 0.0005, nearly ideal) over a thermal floor at
  // T = 2 under gravity g = 8 m/s^2, an elastic ceiling at 1 m: in
  // equilibrium the gas is isothermal at the floor's temperature and the
  // heights above contact, h = z - a, follow the barometric law, an
  // exponential of rate lambda = m g / T = 4 /m truncated at L = 1 - 2a, whose
  // mean is 1/lambda - L / (exp(lambda L) - 1). Both checked over 400 frames
  // after a 20 s warm-up, within 4 standard errors (blocks of 50 frames) and 2 %.
  // (At area fraction 0.002 the disks' own volume lifts the mean by about 1 %,
  // 3.5 standard errors: the gas is made dilute enough for the ideal law.)
  sim::Scene s = test::monodisperse(100, 0.0005, 1.0, 31);
  s.initial_temperature = 0.5;
  test::close_with_walls(s, false, true);
  test::wall(s, sim::WallSide::Bottom) = sim::WallSpec{1.0, 0, 0, 0, 2.0};
  s.gravity = {0, -8.0};
  s.warmup = 20.0;
  s.duration = 200.0;
  s.frame_interval = 0.5;
  const double a = s.species[0].radius, length = 1.0 - 2 * a, lambda = 1.0 * 8.0 / 2.0;
  std::vector<double> height, temperature;
  sim::Simulation simulation(s);
  simulation.run(test::on_frame([&](const Frame& f) {
    if (f.time <= s.warmup) return;
    double h = 0, e = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      h += f.position[i][1] - a;
      e += 0.5 * (f.velocity[i][0] * f.velocity[i][0] + f.velocity[i][1] * f.velocity[i][1]);  // mass 1
    }
    height.push_back(h / static_cast<double>(f.size()));
    temperature.push_back(e / static_cast<double>(f.size()));
  }));
  ASSERT_EQ(height.size(), 400u);
  const double barometric = 1 / lambda - length / std::expm1(lambda * length);
  const test::Estimate h = test::block_estimate(height, 8), t = test::block_estimate(temperature, 8);
  RecordProperty("mean height", std::to_string(h.mean) + " +- " + std::to_string(h.error) + " (barometric " +
                                    std::to_string(barometric) + ")");
  EXPECT_NEAR(h.mean, barometric, 4 * h.error);
  EXPECT_NEAR(h.mean, barometric, 0.02 * barometric);
  EXPECT_NEAR(t.mean, 2.0, 4 * t.error);
  EXPECT_NEAR(t.mean, 2.0, 0.04);
}

TEST(VibratingWalls, ElasticGasOnAShakenFloorStaysInsideAndGainsEnergy) {
  // An elastic gas under gravity on a floor shaken at Gamma = A omega^2 / g
  // from 0.1 to 100 and f from 10 Hz to 10 kHz: the floor's work is the gain
  // in E_kin + E_pot, no disk is ever found inside the floor.
  for (const auto& [gamma, frequency] :
       {std::pair{10.0, 500.0}, std::pair{0.1, 10.0}, std::pair{100.0, 100.0}, std::pair{100.0, 10000.0}}) {
    SCOPED_TRACE(testing::Message() << "Gamma " << gamma << ", f " << frequency << " Hz");
    sim::Scene s = test::monodisperse(200, 0.1, 1.0, 13);
    test::close_with_walls(s, false, true);
    const double omega = 2 * M_PI * frequency;
    test::wall(s, sim::WallSide::Bottom) = sim::WallSpec{1.0, gamma * 9.81 / (omega * omega), frequency, 0.0, {}};
    s.gravity = {0, -9.81};
    s.series_interval = 0.05;
    s.duration = 1.0;
    s.frame_interval = 0.01;
    sim::Simulation simulation(s);
    const double e0 = simulation.kinetic_energy() + potential_energy(simulation.frame(), s);
    double lowest = 1;
    const double a = s.species[0].radius;
    simulation.run(test::on_frame([&](const Frame& f) {
      for (const auto& r : f.position) lowest = std::min(lowest, r[1] - a - f.walls[0].offset);
    }));
    EXPECT_GE(lowest, -1e-12);
    const double e1 = simulation.kinetic_energy() + potential_energy(simulation.frame(), s);
    const auto& work = simulation.series().wall_work;
    EXPECT_GT(simulation.stats().wall_collisions, 300);  // 200 disks falling about 0.5 m for 1 s
    EXPECT_NEAR(e1 - e0, work[work.size() - 4], 1e-9 * std::abs(e0));
    EXPECT_NE(work[work.size() - 4], 0.0);
    EXPECT_GE(simulation.min_contact_ratio(), 1 - 1e-9);
  }
}

namespace {

// A bed settling under gravity on an inelastic floor: 150 disks at area
// fraction 0.15 of a unit box (x periodic), r = r_w = 0.7.
sim::Scene settling_bed(double tc) {
  sim::Scene s = test::monodisperse(150, 0.15, 0.7, 17);
  test::close_with_walls(s, false, true, sim::WallSpec{0.7, 0, 0, 0, {}});
  s.gravity = {0, -9.81};
  s.tc = tc;
  s.duration = 4.0;
  return s;
}

}  // namespace

TEST(RestingBeds, WithoutTcASettlingBedEndsAsACollapseAndNeverHangs) {
  // Infinitely many bounces in a finite time: the collapse watch (contacts
  // with the floor counted) stops the run long before its end.
  sim::Simulation simulation(settling_bed(0.0));
  const auto status = simulation.run();
  EXPECT_EQ(status, sim::RunStatus::Collapsed);
  EXPECT_LT(simulation.time(), 4.0);
  EXPECT_GT(simulation.stats().wall_collisions, 0);
  EXPECT_LT(simulation.collapse().free_path, 1e-6);
}

TEST(RestingBeds, WithTcASettlingBedComesToRestAtABoundedEventRate) {
  // With tc = 1e-3 s, contacts (with disks or the floor) less than tc after
  // the disk's previous one are elastic: the bed keeps a residual motion of
  // about g tc, and each disk collides a few times per tc (about 11 times at
  // tc = 1e-4 over 20 s: the rate scales with 1 / tc, never diverges).
  const double tc = 1e-3;
  sim::Simulation simulation(settling_bed(tc));
  const double e0 = simulation.kinetic_energy();
  const auto status = simulation.run();
  ASSERT_EQ(status, sim::RunStatus::Completed);
  const auto& stats = simulation.stats();
  EXPECT_GT(stats.tc_elastic, 0);
  EXPECT_GT(stats.wall_collisions, 1000);
  // Contacts per disk and second: bounded by some 1 / tc.
  const double rate = static_cast<double>(stats.collisions * 2 + stats.wall_collisions) / (150 * 4.0);
  EXPECT_LT(rate, 30.0 / tc);
  // At rest: the kinetic energy fell by orders of magnitude, the disks lie low.
  EXPECT_LT(simulation.kinetic_energy(), 1e-3 * e0);
  const Frame f = simulation.frame();
  double mean_height = 0;
  for (const auto& r : f.position) mean_height += r[1] / 150;
  EXPECT_LT(mean_height, 0.15);
}

TEST(Gravity, ADiskThatTurnsBelowALineNeverCrossesIt) {
  // Bouncing elastically on a floor under a reservoir line at z = 0.5: with
  // its peak at 0.45 it never crosses the line; with its peak at 0.55 it does,
  // at the parabola's time (it reaches 0.5 at t = (v0 - sqrt(v0^2 - 2 g 0.2)) / g).
  const double g = 9.81, a = 0.01, z0 = 0.3;
  for (const double peak : {0.45, 0.55}) {
    sim::Scene s = test::one_disk(1.0, 1.0, a);
    test::close_with_walls(s, false, true);
    s.gravity = {0, -g};
    s.reservoirs.push_back({0.5, 1.0, sim::SignMode::Keep, 0.0});
    const double v0 = std::sqrt(2 * g * (peak - z0));
    sim::Simulation simulation(s, {Vector2d(0.5, z0)}, {Vector2d(0.0, v0)}, {0});
    const double reach = (v0 - std::sqrt(v0 * v0 - 2 * g * std::min(0.2, peak - z0))) / g;
    simulation.run_until(peak < 0.5 ? 3.0 : reach * (1 - 1e-9));
    EXPECT_EQ(simulation.stats().reservoir_crossings, 0) << peak;
    if (peak > 0.5) {
      simulation.run_until(reach * (1 + 1e-9));
      EXPECT_EQ(simulation.stats().reservoir_crossings, 1) << peak;
    } else {
      EXPECT_GE(simulation.stats().wall_collisions, 4);  // a bounce every 0.6 s
    }
  }
}

TEST(RestingBeds, AnInelasticBedOnAVibratingFloorLocksWithoutTcAndRunsWithIt) {
  // The settling bed on a floor shaken at 30 Hz, Gamma = 3: without tc a
  // disk locks onto the floor (contacts at an ever faster rate as it rides
  // the plate: DynamO's "locked" oscillating wall), and the run stops as a
  // collapse; with tc = 1e-3 s the bed is driven for its 2 s.
  for (const double tc : {0.0, 1e-3}) {
    sim::Scene s = settling_bed(tc);
    const double omega = 2 * M_PI * 30;
    test::wall(s, sim::WallSide::Bottom) = sim::WallSpec{0.7, 3 * 9.81 / (omega * omega), 30.0, 0.0, {}};
    s.duration = 2.0;
    sim::Simulation simulation(s);
    const auto status = simulation.run();
    EXPECT_EQ(status, tc > 0 ? sim::RunStatus::Completed : sim::RunStatus::Collapsed) << tc;
    EXPECT_GT(simulation.stats().wall_collisions, 1000) << tc;
  }
}
