// Long validations (ctest label "long", tools/test --long): 10^8 elastic
// collisions, and a million disks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "granmovie/sim/simulation.hpp"
#include "scenes.hpp"

using namespace granmovie;

TEST(Long, ElasticEnergyDriftOverAHundredMillionCollisions) {
  sim::Scene scene = test::monodisperse(1000, 0.2, 1.0, 17);
  sim::Simulation simulation(scene);
  const double e0 = simulation.kinetic_energy();
  double worst = 0;
  for (double t = 1.0; simulation.stats().collisions < 100'000'000; t += 1.0) {
    simulation.run_until(t);
    worst = std::max(worst, std::abs(simulation.kinetic_energy() - e0) / e0);
  }
  char text[64];
  std::snprintf(text, sizeof text, "%.3g (largest on the way %.3g)", std::abs(simulation.kinetic_energy() - e0) / e0, worst);
  RecordProperty("energy_drift", text);
  std::printf("energy drift over %lld collisions: %s\n", static_cast<long long>(simulation.stats().collisions), text);
  EXPECT_LE(worst, 1e-9);
  EXPECT_EQ(simulation.stats().overlaps, 0);
  EXPECT_GE(simulation.min_contact_ratio(), 1 - 1e-9);
}

TEST(Long, AMillionDisksCollideAtEnskogsRate) {
  // Elastic, area fraction 0.2: rate = N n sigma sqrt(pi T) g, Henderson's
  // g = 1.4258 (see test_extremes.cpp), with 2 x 10^6 collisions counted.
  sim::Scene scene = test::monodisperse(1'000'000, 0.2, 1.0, 5);
  sim::Simulation simulation(scene);
  const double e0 = simulation.kinetic_energy();
  const double n = 1e6, sigma = 2 * scene.species[0].radius, nu = 0.2;
  const double g = ((1 + nu * nu / 8) / ((1 - nu) * (1 - nu)) - 1) / (2 * nu);
  const double rate = n * n * sigma * std::sqrt(std::numbers::pi * e0 / n) * g;
  const double start = 1.0 / (rate / n);  // one collision per particle
  simulation.run_until(start);
  const auto before = simulation.stats().collisions;
  simulation.run_until(3 * start);
  const double measured = static_cast<double>(simulation.stats().collisions - before) / (2 * start);
  std::printf("N = 10^6: collision rate / Enskog = %.5f\n", measured / rate);
  EXPECT_NEAR(measured / rate, 1.0, 0.005);
  EXPECT_EQ(simulation.stats().overlaps, 0);
  EXPECT_NEAR(simulation.kinetic_energy(), e0, 1e-10 * e0);
}
