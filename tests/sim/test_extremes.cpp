// The simulator at the edges of its range: inelastic collapse, the dilute and
// dense limits, huge temperature ratios and size ratios, the smallest systems,
// late clock values, a particle at rest meeting the reservoir rule. Each
// against theory or exact arithmetic; the largest cases are labelled long
// (test_sim_long).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "granmovie/sim/initial_state.hpp"
#include "granmovie/sim/simulation.hpp"
#include "scenes.hpp"
#include "statistics.hpp"

using namespace granmovie;
using Eigen::Vector2d;

namespace {

// Henderson's contact value of the pair correlation of hard disks,
// g = (Z - 1) / (2 nu) with Z = (1 + nu^2/8) / (1 - nu)^2.
double henderson_contact(double nu) { return ((1 + nu * nu / 8) / ((1 - nu) * (1 - nu)) - 1) / (2 * nu); }

// Enskog: collisions per unit time of N hard disks of diameter sigma, mass 1,
// at temperature T: (N/2) n (2 sigma) <|v_rel|> g — a disk sweeps a strip of
// width 2 sigma — with <|v_rel|> = sqrt(pi T / m) in 2D.
double enskog_collision_rate(double n_particles, double area, double sigma, double temperature, double nu) {
  return n_particles * (n_particles / area) * sigma * std::sqrt(std::numbers::pi * temperature) *
         henderson_contact(nu);
}

// Collision rate of an elastic monodisperse gas over a window of simulated time.
double measured_rate(sim::Simulation& simulation, double start, double window) {
  simulation.run_until(start);
  const auto before = simulation.stats().collisions;
  simulation.run_until(start + window);
  return static_cast<double>(simulation.stats().collisions - before) / window;
}

}  // namespace

TEST(Collapse, DetectedWithoutTcAndAvoidedWithIt) {
  for (double r : {0.0, 0.1, 0.3}) {
    SCOPED_TRACE("r = " + std::to_string(r));
    sim::Scene scene = test::monodisperse(1000, 0.2, r, 4);
    scene.duration = 2.0;  // about 200 mean free times of the initial gas
    sim::Simulation simulation(scene);
    EXPECT_EQ(simulation.run(), sim::RunStatus::Collapsed);
    const auto& c = simulation.collapse();
    EXPECT_LT(c.time, scene.duration);
    EXPECT_LT(c.free_path, 1e-6);
    EXPECT_GT(c.collisions, 1000);
    EXPECT_GT(c.initial_free_time, 0.005);  // about 0.01 s at T = 1
    EXPECT_LT(c.initial_free_time, 0.02);
    // The TC model at 1 % of the initial mean free time: the same gas cools
    // to the end of the run.
    scene.tc = 1e-4;
    sim::Simulation with_tc(scene);
    EXPECT_EQ(with_tc.run(), sim::RunStatus::Completed);
    EXPECT_DOUBLE_EQ(with_tc.time(), scene.duration);
    EXPECT_GT(with_tc.stats().collisions, 20 * 1000);
    EXPECT_GT(with_tc.stats().tc_elastic, 0);
    EXPECT_GE(with_tc.min_contact_ratio(), 1 - 1e-9);
  }
}

TEST(Collapse, HealthyDenseGasIsNotMistakenForOne) {
  // Elastic disks at area fraction 0.8 (a dense start), many collisions per
  // unit time but a mean free path of some hundredths of a diameter.
  sim::Scene scene = test::monodisperse(1000, 0.8, 1.0, 6);
  scene.duration = 0.05;
  sim::Simulation simulation(scene);
  EXPECT_EQ(simulation.run(), sim::RunStatus::Completed);
  EXPECT_GT(simulation.stats().collisions, 50 * 1000);
}

TEST(DenseStart, AreaFractionsUpTo083AreReachedWithoutOverlaps) {
  for (double nu : {0.6, 0.7, 0.8, 0.83}) {
    SCOPED_TRACE("nu = " + std::to_string(nu));
    sim::Scene scene = test::paper_mixture(1.0, 1.0, 2);
    scene.reservoirs.clear();
    for (auto& s : scene.species) s.radius *= std::sqrt(nu / 0.2032);
    EXPECT_NEAR(scene.area_fraction(), nu, 1e-3);
    const auto state = sim::make_initial_state(scene);
    sim::Simulation simulation(scene, state.position, state.velocity, state.species);
    EXPECT_GE(simulation.min_contact_ratio(), 1.0);
    const double e0 = simulation.kinetic_energy();
    simulation.run_until(0.002);  // some tens of collisions per particle
    EXPECT_GT(simulation.stats().collisions, 10 * 1296);
    EXPECT_EQ(simulation.stats().overlaps, 0);
    EXPECT_GE(simulation.min_contact_ratio(), 1 - 1e-9);
    EXPECT_NEAR(simulation.kinetic_energy(), e0, 1e-10 * e0);
  }
  sim::Scene scene = test::monodisperse(100, 0.86, 1.0);
  EXPECT_THROW(sim::make_initial_state(scene), sim::SimulationError);
}

TEST(DiluteAndModerate, CollisionRateMatchesEnskogWithHendersonContactValue) {
  // Exact for hard disks in equilibrium: rate = (N/2) n sigma sqrt(pi T/m) g(sigma).
  // Henderson's g is accurate to about 0.1 % at these densities.
  struct Case {
    double nu, warmup, window, tolerance;
  };
  for (const Case c : {Case{0.001, 20.0, 60.0, 0.03}, Case{0.2, 0.2, 4.0, 0.01}}) {
    SCOPED_TRACE("nu = " + std::to_string(c.nu));
    sim::Scene scene = test::monodisperse(1000, c.nu, 1.0, 12);
    sim::Simulation simulation(scene);
    const double temperature = simulation.kinetic_energy() / 1000.0;
    const double rate = measured_rate(simulation, c.warmup, c.window);
    const double theory = enskog_collision_rate(1000, 1.0, 2 * scene.species[0].radius, temperature, c.nu);
    RecordProperty("rate_over_enskog_" + std::to_string(c.nu), std::to_string(rate / theory));
    EXPECT_NEAR(rate / theory, 1.0, c.tolerance);
  }
}

TEST(TwoDisks, HeadOnThroughThePeriodicBoundaryAtExactTimes) {
  // Relative coordinate on a circle of circumference 1 at relative speed 2:
  // first contact after (0.5 - sigma)/2, then every (1 - 2 sigma)/2, the same
  // pair again and again with nothing in between (the rule that ignores a
  // pair's rounding re-collision must not hide these).
  sim::Scene scene = test::monodisperse(2, 0.001, 1.0);
  const double a = 0.01, sigma = 2 * a;
  scene.species[0].radius = a;
  sim::Simulation simulation(scene, {Vector2d(0.25, 0.5), Vector2d(0.75, 0.5)}, {Vector2d(1, 0), Vector2d(-1, 0)},
                             {0, 0});
  const double first = (0.5 - sigma) / 2, period = (1 - 2 * sigma) / 2;
  for (int k = 0; k < 200; ++k) {
    const double t = first + k * period;
    simulation.run_until(t - 1e-9);
    ASSERT_EQ(simulation.stats().collisions, k);
    simulation.run_until(t + 1e-9);
    ASSERT_EQ(simulation.stats().collisions, k + 1);
  }
  EXPECT_DOUBLE_EQ(simulation.kinetic_energy(), 1.0);
}

TEST(SizeRatio, TenToOneConservesEnergyWithoutOverlaps) {
  // Cells sized for the largest pair; small disks fill them by the hundred.
  sim::Scene scene = test::monodisperse(4000, 0.1, 1.0, 3);
  scene.species[0].radius = 0.002;
  scene.species.push_back({"large", 0.02, 40, {}, {}});
  const auto state = sim::make_initial_state(scene);
  sim::Simulation simulation(scene, state.position, state.velocity, state.species);
  const double e0 = simulation.kinetic_energy();
  simulation.run_until(1.0);
  EXPECT_GT(simulation.stats().collisions, 100000);
  EXPECT_EQ(simulation.stats().overlaps, 0);
  EXPECT_GE(simulation.min_contact_ratio(), 1 - 1e-9);
  EXPECT_NEAR(simulation.kinetic_energy(), e0, 1e-10 * e0);
}

TEST(TemperatureRatio, FromOneTenThousandthToTenThousand) {
  // The paper's geometry at r = 0.99 with the hot line 1e4 times hotter (or
  // colder) than the other: the run completes, the gas near each line is near
  // that line's temperature scale, and no region exceeds the hottest line
  // (Eq. 2 gives mean energy T_j; collisions only dissipate).
  for (double ratio : {1e4, 1e-4}) {
    SCOPED_TRACE("T2/T1 = " + std::to_string(ratio));
    sim::Scene scene = test::paper_mixture(0.99, ratio, 7);
    const double hottest = std::max(1.0, ratio), coldest = std::min(1.0, ratio);
    scene.initial_temperature = hottest;
    scene.warmup = 0.2 * std::sqrt(1.0 / hottest);  // about 20 box crossings at the hot speed
    scene.duration = scene.warmup;
    scene.profiles = sim::ProfileSpec{8, scene.duration / 200, 4};
    sim::Simulation simulation(scene);
    ASSERT_EQ(simulation.run(), sim::RunStatus::Completed);
    EXPECT_EQ(simulation.stats().overlaps, 0);
    const auto p = simulation.profiles();
    // Bins of 10 a_L: the hot line at Z = 15 is in bin 1, the other at 55 in bin 5.
    const double near_hot = ratio > 1 ? p.temperature[1] : p.temperature[5];
    const double near_cold = ratio > 1 ? p.temperature[5] : p.temperature[1];
    for (double t : p.temperature) EXPECT_LT(t, 1.05 * hottest);
    EXPECT_GT(near_hot, 0.2 * hottest);
    EXPECT_GT(near_hot, 3 * near_cold);
    EXPECT_GT(near_cold, coldest);  // hot particles reach the cold line
  }
}

TEST(LateTimes, AWindowAfterAMillionMeanFreeTimesMatchesAnEarlyOne) {
  // 16 disks at area fraction 0.3: a mean free time of 0.08 s, so 10^6 of
  // them take 8e6 collisions. The collision rate and the energy in a window
  // at t ~ 8e4 s agree with a window at the start; the clock re-origins keep
  // the precision (double time alone would have lost 11 digits of 16 there).
  sim::Scene scene = test::monodisperse(16, 0.3, 1.0, 21);
  sim::Simulation simulation(scene);
  const double e0 = simulation.kinetic_energy();
  const double early = measured_rate(simulation, 10.0, 2000.0);
  const double mean_free_time = 16.0 / (2.0 * early);
  const double late_start = 1.0e6 * mean_free_time;
  const double late = measured_rate(simulation, late_start, 2000.0);
  RecordProperty("late_clock_in_mean_free_times", std::to_string(late_start / mean_free_time));
  EXPECT_GE(simulation.time() / mean_free_time, 1.0e6);
  EXPECT_GT(simulation.stats().reorigins, 1000);
  // Each window holds about 2e5 collisions: a statistical error near 0.3 %.
  EXPECT_NEAR(late / early, 1.0, 0.02);
  EXPECT_NEAR(simulation.kinetic_energy(), e0, 1e-9 * e0);
  EXPECT_GE(simulation.min_contact_ratio(), 1 - 1e-9);
}

TEST(ReservoirRule, AParticleBroughtToRestInTheBandGetsARandomDirection) {
  // Equal masses, elastic, head-on inside the collision band of a line: the
  // incoming disk stops dead, then Eq. (2) gives it a speed and, as it has
  // no direction to keep, a random one. It must move away, never stay at rest.
  sim::Scene scene = test::monodisperse(2, 0.001, 1.0);
  scene.species[0].radius = 0.01;
  scene.reservoirs.push_back({0.5, 1.0, sim::SignMode::Random, {}});  // band: the radius, 0.01
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    scene.seed = seed;
    sim::Simulation simulation(scene, {Vector2d(0.3, 0.505), Vector2d(0.5, 0.505)}, {Vector2d(1, 0), Vector2d(0, 0)},
                               {0, 0});
    simulation.run_until(0.18 + 1e-12);  // contact at 0.18 (a kick may send them at once into a second one)
    ASSERT_GE(simulation.stats().collisions, 1);
    ASSERT_GE(simulation.stats().band_kicks, 2);
    const Frame f = simulation.frame();
    for (const auto& v : f.velocity) {
      EXPECT_GT(std::hypot(v[0], v[1]), 0.0);
      EXPECT_TRUE(std::isfinite(v[0]) && std::isfinite(v[1]));
    }
  }
}
