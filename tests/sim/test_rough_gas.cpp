// Rough disks in whole simulations, against theory:
//  - an elastic, perfectly rough gas (r = 1, beta = 1) started without spin
//    conserves sum m v^2/2 + I w^2/2 and shares it out by equipartition,
//    T_tr = T_rot = (2/3) E/N (two translational degrees of freedom and one
//    rotational; T_rot = <I w^2>);
//  - homogeneous cooling of rough disks: the ratio R = T_rot / T_tr goes to
//    the fixed point of the two-temperature theory of Huthmann and Zippelius
//    (PRE 56, R6275, 1997) in 2D, as Luding, Huthmann, McNamara and Zippelius
//    (PRE 58, 3416, 1998) use it. Derived here for this rule in the Maxwellian
//    approximation with molecular chaos (docs/model.md): per collision, with
//    T = T_tr and T_rot = <I w^2>,
//      <dE_tr> = -2 (A T - B T_rot),  <dE_rot> = 2 (B T - C T_rot),
//      A = (1 - r^2)/2 + eta (1 - eta), B = eta^2 / q, C = (eta/q)(1 - eta/q),
//      eta = q (1 + beta) / (2 (1 + q)),
//    and since E_tr = N T and E_rot = N T_rot / 2, the fixed point solves
//    B R^2 + (2C - A) R - 2B = 0 (r = 1, beta = 1: R = 1, equipartition;
//    beta = -1: no exchange; the smooth limit's (1 - r^2) T per collision is
//    Haff's law of test_cooling.cpp). It is reached from either side;
//  - smooth disks (beta = -1) in a scene that names rotation keep no spin,
//    and run bit for bit as the scene without them;
//  - a checkpoint of rough disks resumes bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <utility>

#include "granmovie/sim/simulation.hpp"
#include "scenes.hpp"

using namespace granmovie;

namespace {

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// Runs until `collisions_per_particle` (2 collisions / N) is reached, then
// records T_tr and T_rot at `samples` steps up to `until` collisions per particle.
struct Temperatures {
  std::vector<double> translational, rotational;
};
Temperatures follow(sim::Simulation& simulation, double from, double until, int samples) {
  const double n = static_cast<double>(simulation.size());
  Temperatures out;
  double t = simulation.time(), dt = 1e-3;
  for (int k = 0; k <= samples; ++k) {
    const double target = k == 0 ? from : from + (until - from) * k / samples;
    while (2.0 * static_cast<double>(simulation.stats().collisions) / n < target) {
      const auto before = simulation.stats().collisions;
      t += dt;
      simulation.run_until(t);
      // Keep the steps at a few collisions per particle as the gas cools.
      if (2.0 * static_cast<double>(simulation.stats().collisions - before) / n < 0.2) dt *= 1.5;
    }
    if (k == 0) continue;
    out.translational.push_back(simulation.species_temperature()[0]);
    out.rotational.push_back(simulation.species_rotational_temperature()[0]);
  }
  return out;
}

double fixed_point(double r, double beta, double q) {
  const double eta = q * (1 + beta) / (2 * (1 + q));
  const double a = (1 - r * r) / 2 + eta * (1 - eta), b = eta * eta / q, c = eta / q * (1 - eta / q);
  return (a - 2 * c + std::sqrt((a - 2 * c) * (a - 2 * c) + 8 * b * b)) / (2 * b);
}

}  // namespace

TEST(RoughGas, ElasticPerfectlyRoughGasReachesEquipartition) {
  sim::Scene scene = test::monodisperse(600, 0.1, 1.0, 41);
  scene.tangential_restitution = 1.0;
  scene.initial_rotational_temperature = 0.0;  // all the energy in translation at the start
  sim::Simulation simulation(scene);
  ASSERT_EQ(simulation.species_rotational_temperature().size(), 1u);
  EXPECT_EQ(simulation.species_rotational_temperature()[0], 0.0);
  const double energy_per_disk = simulation.species_temperature()[0];  // T_tr + T_rot / 2, T_rot = 0
  const Temperatures t = follow(simulation, 30, 130, 50);
  // Energy: conserved to rounding at every sample.
  for (std::size_t k = 0; k < t.translational.size(); ++k)
    EXPECT_NEAR(t.translational[k] + 0.5 * t.rotational[k], energy_per_disk, 1e-9 * energy_per_disk);
  // Equipartition: each mean over 50 samples (about 2 collisions per disk
  // apart, nearly independent) of N = 600 disks has a relative standard
  // error near sqrt(2/600)/sqrt(50) = 0.8 % for T_rot; 3 % is about 4 of them.
  const double expected = 2.0 / 3.0 * energy_per_disk;
  std::cout << "[ report ] T_tr / T_eq = " << mean(t.translational) / expected
            << ", T_rot / T_eq = " << mean(t.rotational) / expected << '\n';
  EXPECT_NEAR(mean(t.translational) / expected, 1.0, 0.015);
  EXPECT_NEAR(mean(t.rotational) / expected, 1.0, 0.03);
}

TEST(RoughGas, HomogeneousCoolingRatioGoesToTheFixedPointOfTheTheory) {
  // Dilute (area fraction 0.02), so that molecular chaos holds and no
  // clusters form within 40 collisions per disk. Measured over six seeds
  // (mean of C = 15..40, one run's spread about 2 %): r = 0.99, beta = 0:
  // R = 0.343 +- 0.003 against the theory's 0.3525 (the Maxwellian
  // approximation 3 % high); r = 0.9, beta = 1: 1.163 +- 0.009 against 1.157.
  // (At r = 0.9, beta = 0.5 the gas settles 5 % below the theory's 0.790.)
  // Here four runs per case, from R0 = 0 and R0 = 3 (the fixed point is
  // reached from either side), two seeds each: a standard error near 1 %.
  struct Case {
    double r, beta, tolerance;
  };
  for (const Case c : {Case{0.99, 0.0, 0.05}, Case{0.9, 1.0, 0.03}}) {
    const double expected = fixed_point(c.r, c.beta, 0.5);
    std::vector<double> means;
    for (const double start : {0.0, 3.0}) {
      for (const std::uint64_t seed : {43u, 44u}) {
        sim::Scene scene = test::monodisperse(2000, 0.02, c.r, seed);
        scene.tangential_restitution = c.beta;
        scene.initial_rotational_temperature = start;
        sim::Simulation simulation(scene);
        const Temperatures t = follow(simulation, 15, 40, 25);
        std::vector<double> ratio;
        for (std::size_t k = 0; k < t.translational.size(); ++k) ratio.push_back(t.rotational[k] / t.translational[k]);
        means.push_back(mean(ratio));
        std::cout << "[ report ] r = " << c.r << ", beta = " << c.beta << ", R0 = " << start << ", seed " << seed
                  << ": R = " << means.back() << ", theory " << expected << '\n';
      }
    }
    EXPECT_NEAR(mean(means) / expected, 1.0, c.tolerance) << "r = " << c.r << ", beta = " << c.beta;
  }
}

TEST(RoughGas, FixedPointFormulaLimits) {
  // Elastic and perfectly rough: equipartition. (The closed form checked
  // against its limit, so that the test above tests the code, not a typo.)
  EXPECT_NEAR(fixed_point(1.0, 1.0, 0.5), 1.0, 1e-15);
  EXPECT_NEAR(fixed_point(1.0, 1.0, 0.25), 1.0, 1e-15);
}

TEST(RoughGas, SmoothDisksKeepNoSpinAndRunAsBefore) {
  sim::Scene smooth = test::paper_mixture(0.9, 2.0, 5);
  sim::Scene named = smooth;
  named.tangential_restitution = -1.0;  // the default, named
  named.species[0].inertia = 0.4;       // read only for rough disks
  sim::Simulation a(smooth), b(named);
  a.run_until(0.05);
  b.run_until(0.05);
  EXPECT_TRUE(b.species_rotational_temperature().empty());
  EXPECT_TRUE(b.frame().angular_velocity.empty());
  EXPECT_EQ(a.stats().collisions, b.stats().collisions);
  EXPECT_EQ(a.frame().position, b.frame().position);
  EXPECT_EQ(a.frame().velocity, b.frame().velocity);
}

TEST(RoughGas, RoughCheckpointResumesBitForBit) {
  sim::Scene scene = test::paper_mixture(0.9, 2.0, 6);
  scene.tangential_restitution = 0.4;
  scene.friction = 0.3;
  scene.series_interval = 0.01;
  scene.profiles = sim::ProfileSpec{8, 0.005, 4};
  scene.duration = 0.1;
  sim::Simulation a(scene);
  a.run_until(0.02);
  const auto state = a.save_state();
  auto b = sim::Simulation::restore(scene, state);
  a.run_until(0.06);
  b->run_until(0.06);
  EXPECT_EQ(a.frame().position, b->frame().position);
  EXPECT_EQ(a.frame().angular_velocity, b->frame().angular_velocity);
  EXPECT_EQ(a.frame().orientation, b->frame().orientation);
  EXPECT_EQ(a.series().rotational_temperature, b->series().rotational_temperature);
  EXPECT_EQ(a.profiles().rotational_temperature, b->profiles().rotational_temperature);
  EXPECT_EQ(a.profiles().rotational_temperature.size(), 2u * 8u);
  EXPECT_FALSE(a.series().rotational_temperature.empty());
  // Momentum is conserved by the rule; the reservoirs redraw speeds.
  for (double w : a.frame().angular_velocity) EXPECT_TRUE(std::isfinite(w));
}

TEST(RoughGas, ElasticRoughWallsConserveEnergy) {
  sim::Scene scene = test::monodisperse(300, 0.1, 1.0, 44);
  sim::WallSpec wall;
  wall.tangential_restitution = 1.0;
  test::close_with_walls(scene, true, true, wall);
  scene.tangential_restitution = 1.0;  // no friction: sliding contacts would dissipate
  sim::Simulation simulation(scene);
  const double e0 = simulation.species_temperature()[0] + 0.5 * simulation.species_rotational_temperature()[0];
  const Temperatures t = follow(simulation, 5, 40, 10);
  for (std::size_t k = 0; k < t.translational.size(); ++k)
    EXPECT_NEAR(t.translational[k] + 0.5 * t.rotational[k], e0, 1e-9 * e0);
  EXPECT_GT(simulation.stats().wall_collisions, 500);
}

TEST(RoughGas, ThermalWallsBringSpinToTheirTemperature) {
  // Elastic, perfectly rough disks between thermal walls at T = 2, started
  // at T = 1 without spin: in equilibrium both temperatures are the walls'.
  // The pairs alone conserve energy; only the walls set the level, and they
  // draw w from the Maxwellian at their temperature.
  sim::Scene scene = test::monodisperse(300, 0.1, 1.0, 45);
  sim::WallSpec wall;
  wall.temperature = 2.0;
  test::close_with_walls(scene, true, true, wall);
  scene.tangential_restitution = 1.0;
  scene.initial_rotational_temperature = 0.0;
  sim::Simulation simulation(scene);
  const Temperatures t = follow(simulation, 300, 700, 100);
  std::cout << "[ report ] thermal walls at T = 2: T_tr = " << mean(t.translational)
            << ", T_rot = " << mean(t.rotational) << '\n';
  // After 300 collisions per disk (some 30 wall contacts each; over
  // 60..260 the gas was still 3 % short of the walls' temperature); means of
  // 100 samples of 300 disks: standard errors near 1 %.
  EXPECT_NEAR(mean(t.translational) / 2.0, 1.0, 0.03);
  EXPECT_NEAR(mean(t.rotational) / 2.0, 1.0, 0.03);
}

TEST(RoughGas, ProfilesOfAnElasticRoughGasAreFlatAtEquipartition) {
  // The gas of the equipartition test, sampled after it has shared its
  // energy out: in each of 4 bins the rotational temperature <I w^2> is the
  // translational one and (2/3) E/N, within 4 block errors (about 0.7 %
  // each: 800 samples of some 150 disks a bin, 16 blocks) and 4 %.
  sim::Scene scene = test::monodisperse(600, 0.1, 1.0, 46);
  scene.tangential_restitution = 1.0;
  scene.initial_rotational_temperature = 0.0;
  scene.warmup = 3.0;
  scene.duration = 16.0;
  scene.profiles = sim::ProfileSpec{4, 0.02, 16};
  sim::Simulation simulation(scene);
  const double expected = 2.0 / 3.0 * simulation.species_temperature()[0];
  simulation.run();
  const sim::Profiles p = simulation.profiles();
  ASSERT_EQ(p.rotational_temperature.size(), 4u);
  ASSERT_EQ(p.rotational_temperature_error.size(), 4u);
  for (std::size_t b = 0; b < 4; ++b) {
    std::cout << "[ report ] bin " << b << ": T_rot / T_eq = " << p.rotational_temperature[b] / expected << " +- "
              << p.rotational_temperature_error[b] / expected << ", T_tr / T_eq = " << p.temperature[b] / expected
              << " +- " << p.temperature_error[b] / expected << '\n';
    EXPECT_NEAR(p.rotational_temperature[b], expected, std::min(0.04 * expected, 4 * p.rotational_temperature_error[b]))
        << "bin " << b;
    EXPECT_NEAR(p.temperature[b], expected, std::min(0.04 * expected, 4 * p.temperature_error[b])) << "bin " << b;
    EXPECT_GT(p.rotational_temperature_error[b], 0.0);
  }
}

TEST(RoughGas, ElasticRoughGasUnderGravityConservesItsEnergy) {
  // Walls all round, gravity tilted, pairs and walls elastic and perfectly
  // rough: sum m v^2/2 + I w^2/2 - m g.r is constant at every series sample
  // (the rough loop with walls and gravity, parabolic flight and spins).
  sim::Scene scene = test::monodisperse(300, 0.1, 1.0, 47);
  sim::WallSpec wall;
  wall.tangential_restitution = 1.0;
  test::close_with_walls(scene, true, true, wall);
  scene.tangential_restitution = 1.0;
  scene.gravity = {0.3, -2.0};
  scene.series_interval = 0.05;
  scene.duration = 2.0;
  sim::Simulation simulation(scene);
  simulation.run();
  const auto& s = simulation.series();
  ASSERT_GT(s.time.size(), 30u);
  ASSERT_EQ(s.rotational_temperature.size(), s.time.size());
  const double n = 300;
  std::vector<double> energy;
  for (std::size_t k = 0; k < s.time.size(); ++k)
    energy.push_back(n * (s.temperature[k] + 0.5 * s.rotational_temperature[k]) + s.potential_energy[k]);
  for (double e : energy) EXPECT_NEAR(e, energy.front(), 1e-9 * std::abs(energy.front()));
  EXPECT_GT(simulation.stats().wall_collisions, 1000);
  // The spins took their share from the start (I w^2 = T on average): not lost, not frozen.
  EXPECT_GT(s.rotational_temperature.back(), 0.0);
}

TEST(RoughGas, SpinsStayWithTheirDisksWhenRenumbered) {
  // Above the renumbering threshold (65536 disks), rough disks followed by
  // their numbers outside across the step in which the engine renumbers
  // them (0.2 ms, a few per cent of the disks collide): a disk that did not
  // collide keeps its w and turned by w dt. A spin left with another disk
  // would fail both for nearly every disk.
  sim::Scene scene = test::monodisperse(66000, 0.3, 0.9, 12);
  scene.tangential_restitution = 0.5;
  sim::Simulation simulation(scene);
  Frame before = simulation.frame();
  const double dt = 2e-4;
  while (simulation.stats().renumberings == 0 && simulation.time() < 0.1) {
    before = simulation.frame();
    simulation.run_until(simulation.time() + dt);
  }
  ASSERT_EQ(simulation.stats().renumberings, 1);
  const Frame after = simulation.frame();
  const double step = after.time - before.time;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < after.size(); ++i) {
    if (after.angular_velocity[i] != before.angular_velocity[i]) continue;  // it collided
    ++kept;
    const double turned = std::remainder(after.orientation[i] - before.orientation[i] - before.angular_velocity[i] * step,
                                         2 * std::numbers::pi);
    ASSERT_NEAR(turned, 0.0, 1e-9) << "disk " << i;
  }
  EXPECT_GT(kept, after.size() / 2);
}
