// Elastic disks (r = 1) against equilibrium statistical mechanics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "granmovie/sim/initial_state.hpp"
#include "granmovie/sim/simulation.hpp"
#include "scenes.hpp"
#include "statistics.hpp"

using namespace granmovie;

TEST(Elastic, EnergyConservedNoOverlapsMaxwellKurtosisOverAMillionCollisions) {
  sim::Scene scene = test::monodisperse(1000, 0.2, 1.0, 3);
  sim::Simulation simulation(scene);
  const double e0 = simulation.kinetic_energy();
  const auto p0 = simulation.momentum();
  // Kurtosis <v^4>/<v^2>^2 of the speed distribution, over frames taken every
  // few collisions per particle (nearly independent samples).
  std::vector<double> kurtosis_per_frame;
  double t = 0;
  const double dt = 0.05;  // about 5 collisions per particle at T = 1
  while (simulation.stats().collisions < 1'000'000) {
    t += dt;
    simulation.run_until(t);
    const Frame f = simulation.frame();
    double v2 = 0, v4 = 0;
    for (const auto& v : f.velocity) {
      const double s = v[0] * v[0] + v[1] * v[1];
      v2 += s;
      v4 += s * s;
    }
    v2 /= static_cast<double>(f.size());
    v4 /= static_cast<double>(f.size());
    kurtosis_per_frame.push_back(v4 / (v2 * v2));
  }
  const double drift = std::abs(simulation.kinetic_energy() - e0) / e0;
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", drift);
  RecordProperty("energy_drift", text);
  EXPECT_LT(drift, 1e-10);
  EXPECT_LT((simulation.momentum() - p0).norm(), 1e-10);
  EXPECT_GE(simulation.min_contact_ratio(), 1.0 - 1e-9);
  EXPECT_EQ(simulation.stats().overlaps, 0);
  EXPECT_GT(simulation.stats().reorigins, 0);  // the long-run path was exercised
  const auto [mean, error] = test::estimate(kurtosis_per_frame);
  RecordProperty("kurtosis", std::to_string(mean) + " +- " + std::to_string(error));
  // 2D Maxwell: |v|^2 is exponential, <v^4>/<v^2>^2 = 2. Fixed total energy
  // and momentum shift it by O(1/N) = 0.002, below the tolerance.
  EXPECT_LT(error, 0.01);
  EXPECT_NEAR(mean, 2.0, 4 * error + 0.002);
}

TEST(Elastic, MixtureSpeciesShareOneTemperature) {
  // The paper's mixture without reservoirs, started with unequal species
  // temperatures: equipartition must bring T_L / T_S to 1 (the fixed total
  // momentum lowers it by m_L/M - m_S/M = 0.003, below the tolerance).
  sim::Scene scene = test::paper_mixture(1.0, 1.0, 5);
  scene.reservoirs.clear();
  scene.duration = 1e9;
  auto state = sim::make_initial_state(scene);
  Eigen::Vector2d momentum = Eigen::Vector2d::Zero();
  double mass = 0;
  for (std::size_t i = 0; i < state.velocity.size(); ++i) {
    const double m = scene.species_mass(static_cast<std::size_t>(state.species[i]));
    if (state.species[i] == 1) state.velocity[i] *= 2.0;  // T_L = 4 T_S at the start
    momentum += m * state.velocity[i];
    mass += m;
  }
  for (auto& v : state.velocity) v -= momentum / mass;
  sim::Simulation simulation(scene, state.position, state.velocity, state.species);
  const auto start = simulation.species_temperature();
  ASSERT_GT(start[1] / start[0], 3.0);
  simulation.run_until(0.2);  // equilibrate: about 300 collisions per particle
  std::vector<double> ratio;
  for (int k = 1; k <= 200; ++k) {
    simulation.run_until(0.2 + 0.01 * k);
    const auto t = simulation.species_temperature();
    ratio.push_back(t[1] / t[0]);
  }
  // T_L relaxes slowly (m_L = 8 m_S): errors from 10 blocks of 0.2 s.
  const auto [mean, error] = test::block_estimate(ratio, 10);
  RecordProperty("T_L/T_S", std::to_string(mean) + " +- " + std::to_string(error));
  EXPECT_LT(error, 0.02);
  EXPECT_NEAR(mean, 1.0, 4 * error + 0.003);
}

TEST(Elastic, EquationOfStateMatchesHenderson) {
  // Monodisperse, area fraction 0.2: Z = pA/(NT) = (1 + nu^2/8)/(1 - nu)^2 = 1.5703.
  sim::Scene scene = test::monodisperse(1000, 0.2, 1.0, 9);
  scene.duration = 40.0;
  scene.warmup = 1.0;
  scene.series_interval = 0.5;
  sim::Simulation simulation(scene);
  simulation.run();
  const auto& series = simulation.series();
  const double area = scene.width * scene.height;
  const double n = static_cast<double>(simulation.size());
  const double temperature = simulation.kinetic_energy() / n;  // exact: energy is conserved
  std::vector<double> z;
  for (double p : series.pressure) z.push_back(p * area / (n * temperature));
  const auto [mean, error] = test::estimate(z);
  const double nu = scene.area_fraction();
  const double henderson = (1 + nu * nu / 8) / ((1 - nu) * (1 - nu));
  RecordProperty("Z", std::to_string(mean) + " +- " + std::to_string(error) + " (Henderson " + std::to_string(henderson) + ")");
  ASSERT_EQ(z.size(), 80u);
  EXPECT_LT(error, 0.1 * 0.005 * henderson);  // statistics well below the tolerance
  EXPECT_NEAR(mean, henderson, 0.005 * henderson);
}
