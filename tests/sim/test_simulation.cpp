// Engine behaviour: determinism, observables' normalisation, TC model,
// degenerate placements, the stable overlap rule.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "granmovie/sim/initial_state.hpp"
#include "granmovie/sim/simulation.hpp"
#include "scenes.hpp"
#include "statistics.hpp"

using namespace granmovie;
using Eigen::Vector2d;

TEST(Simulation, SameSeedGivesBitIdenticalResults) {
  auto run = [](std::uint64_t seed) {
    sim::Scene scene = test::paper_mixture(0.9, 3.0, seed);
    scene.duration = 0.1;
    scene.frame_interval = 0.05;
    scene.profiles = sim::ProfileSpec{40, 0.005, 4};
    scene.series_interval = 0.02;
    sim::Simulation simulation(scene);
    std::vector<Frame> frames;
    simulation.run(test::on_frame([&](const Frame& f) { frames.push_back(f); }));
    return std::tuple{frames, simulation.profiles(), simulation.series(), simulation.stats().events};
  };
  const auto [f1, p1, s1, e1] = run(4);
  const auto [f2, p2, s2, e2] = run(4);
  const auto [f3, p3, s3, e3] = run(5);
  ASSERT_EQ(f1.size(), 3u);
  for (std::size_t k = 0; k < f1.size(); ++k) {
    EXPECT_EQ(f1[k].time, f2[k].time);
    EXPECT_EQ(f1[k].position, f2[k].position);
    EXPECT_EQ(f1[k].velocity, f2[k].velocity);
  }
  EXPECT_EQ(p1.density, p2.density);
  EXPECT_EQ(p1.temperature, p2.temperature);
  EXPECT_EQ(s1.pressure, s2.pressure);
  EXPECT_EQ(e1, e2);
  EXPECT_NE(f1.back().position, f3.back().position);  // and the seed matters
}

TEST(Simulation, FramesAtExactTimesAndProfilesNormalised) {
  sim::Scene scene = test::paper_mixture(0.95, 1.0, 2);
  scene.warmup = 0.05;
  scene.duration = 0.1;
  scene.frame_interval = 0.025;
  scene.profiles = sim::ProfileSpec{20, 0.002, 5};
  sim::Simulation simulation(scene);
  std::vector<double> times;
  simulation.run(test::on_frame([&](const Frame& f) {
    times.push_back(f.time);
    ASSERT_EQ(f.species_mass.size(), 2u);  // the scene's masses, for kinetic energies drawn from frames
    EXPECT_DOUBLE_EQ(f.species_mass[1], scene.species_mass(1));
    for (const auto& r : f.position) {
      ASSERT_GE(r[0], 0);
      ASSERT_LT(r[0], scene.width);
      ASSERT_GE(r[1], 0);
      ASSERT_LT(r[1], scene.height);
    }
  }));
  ASSERT_EQ(times.size(), 5u);
  for (std::size_t k = 0; k < times.size(); ++k) EXPECT_NEAR(times[k], 0.05 + 0.025 * static_cast<double>(k), 1e-15);
  const auto p = simulation.profiles();
  EXPECT_EQ(p.samples, 51);
  for (int k = 0; k < 2; ++k) {
    double mean = 0;
    for (int b = 0; b < p.bins; ++b) mean += p.density[k * p.bins + b];
    EXPECT_NEAR(mean / p.bins, 1.0, 1e-12);  // <n_k>/N_k * B averages to 1 over the bins
  }
  EXPECT_EQ(simulation.stats().profile_samples, 51);
  // The stored blocks are the pieces the profile and its error are made of:
  // 51 samples in 5 blocks of 10 or 11, so the pooled mean is the blocks' mean
  // weighted by w_b in {10/51, 11/51}: it differs from the plain mean by
  // sum (w_b - 1/5)(d_b - mean), at most (0.8/51) sum |d_b - mean|. The error
  // is the blocks' standard error.
  ASSERT_EQ(p.density_blocks.size(), static_cast<std::size_t>(5 * 2 * p.bins));
  for (int k = 0; k < 2; ++k)
    for (int b = 0; b < p.bins; ++b) {
      std::array<double, 5> d{};
      for (int blk = 0; blk < 5; ++blk) d[static_cast<std::size_t>(blk)] = p.density_blocks[static_cast<std::size_t>((blk * 2 + k) * p.bins + b)];
      double mean = 0, var = 0, spread = 0;
      for (double v : d) mean += v / 5;
      for (double v : d) {
        var += (v - mean) * (v - mean) / 4;
        spread += std::abs(v - mean);
      }
      const std::size_t at = static_cast<std::size_t>(k * p.bins + b);
      EXPECT_NEAR(mean, p.density[at], 0.8 / 51 * spread + 1e-12);
      EXPECT_NEAR(std::sqrt(std::max(var, 0.0) / 5), p.density_error[at], 1e-9 + 1e-6 * p.density_error[at]);
    }
}

TEST(Simulation, NothingModelledThatTheSceneDoesNotAskFor) {
  sim::Scene scene = test::monodisperse(500, 0.2, 1.0);
  scene.duration = 0.5;
  sim::Simulation simulation(scene);
  int frames = 0;
  simulation.run(test::on_frame([&](const Frame&) { ++frames; }));
  const auto& s = simulation.stats();
  EXPECT_EQ(frames, 0);
  EXPECT_EQ(s.frames + s.profile_samples + s.series_samples, 0);
  EXPECT_EQ(s.reservoir_crossings + s.band_kicks, 0);
  EXPECT_EQ(simulation.profiles().bins, 0);
  EXPECT_TRUE(simulation.series().time.empty());
  // Every event is a collision, a cell crossing, a stale prediction or the end.
  EXPECT_EQ(s.events, s.collisions + s.cell_crossings + s.stale_events + 1);
  EXPECT_DOUBLE_EQ(simulation.time(), 0.5);
}

TEST(Simulation, TcModelMakesRecentCollisionsElastic) {
  // With tc longer than the run, a collision dissipates only if neither partner
  // has collided before: at most N/2 inelastic collisions in all.
  sim::Scene scene = test::monodisperse(400, 0.2, 0.8, 8);
  scene.tc = 1e9;
  scene.duration = 1.0;
  sim::Simulation simulation(scene);
  const double e0 = simulation.kinetic_energy();
  simulation.run();
  const auto& s = simulation.stats();
  EXPECT_GT(s.collisions, 5000);
  EXPECT_LE(s.collisions - s.tc_elastic, 200);
  EXPECT_GT(simulation.kinetic_energy(), 0.5 * e0);
  // Without TC the same gas cools by Haff's law, T(1 s) ~ 0.03 T0.
  scene.tc = 0;
  sim::Simulation cold(scene);
  cold.run();
  EXPECT_EQ(cold.stats().tc_elastic, 0);
  EXPECT_LT(cold.kinetic_energy(), 0.2 * e0);
}

TEST(Simulation, ReservoirLinesHeatAColdGas) {
  // A gas started almost at rest next to one line at T = 1 heats up to the
  // order of T; momentum is not conserved (the lines are external).
  sim::Scene scene = test::paper_mixture(1.0, 1.0, 3);
  scene.reservoirs.resize(1);
  scene.initial_temperature = 1e-4;
  scene.duration = 0.5;
  sim::Simulation simulation(scene);
  simulation.run();
  const auto t = simulation.species_temperature();
  EXPECT_GT(simulation.stats().reservoir_crossings, 1000);
  EXPECT_GT(t[0], 0.3);
  EXPECT_LT(t[0], 2.0);
}

TEST(Simulation, StableRuleForOverlappingPairs) {
  // Two disks overlapping by 1e-6 of their contact distance: approaching, they
  // collide at once (counted); receding, they fly apart. No crash, no hang.
  sim::Scene scene = test::monodisperse(2, 0.01, 1.0);
  scene.duration = 1.0;
  const double a = scene.species[0].radius;
  for (double direction : {-1.0, 1.0}) {
    std::vector<Vector2d> r{Vector2d(0.5, 0.5), Vector2d(0.5 + 2 * a * (1 - 1e-6), 0.5)};
    std::vector<Vector2d> v{Vector2d(-direction, 0), Vector2d(direction, 0)};
    sim::Simulation simulation(scene, r, v, {0, 0});
    simulation.run_until(1e-6);
    if (direction < 0) {  // approaching
      EXPECT_EQ(simulation.stats().overlaps, 1);
      EXPECT_EQ(simulation.stats().collisions, 1);
    } else {
      EXPECT_EQ(simulation.stats().collisions, 0);
    }
    EXPECT_NEAR(simulation.kinetic_energy(), 1.0, 1e-12);
  }
}

TEST(Simulation, DegeneratePlacements) {
  // On a reservoir line, on cell boundaries, in contact, at rest.
  sim::Scene scene = test::monodisperse(4, 0.05, 0.9);
  scene.reservoirs.push_back({0.5, 1.0, sim::SignMode::Random, {}});
  scene.duration = 2.0;
  const double a = scene.species[0].radius;
  std::vector<Vector2d> r{Vector2d(0.25, 0.5), Vector2d(0.0, 0.0), Vector2d(0.7, 0.2), Vector2d(0.7 + 2 * a, 0.2)};
  std::vector<Vector2d> v{Vector2d(0, 0), Vector2d(0.3, -0.2), Vector2d(0.5, 0), Vector2d(-0.5, 0)};
  sim::Simulation simulation(scene, r, v, {0, 0, 0, 0});
  simulation.run();
  EXPECT_DOUBLE_EQ(simulation.time(), 2.0);
  EXPECT_GE(simulation.stats().collisions, 1);  // the touching pair collides at once
  EXPECT_GE(simulation.min_contact_ratio(), 1 - 1e-9);
  // The resting particle on the line never moves: nothing touches it in time.
  EXPECT_GT(simulation.kinetic_energy(), 0);
}

TEST(InitialState, RandomInsertionIsFastDenseAndRefusesTheImpossible) {
  sim::Scene scene = test::monodisperse(20000, 0.5, 1.0);
  sim::Rng rng(1);
  const auto species = sim::species_list(scene);
  const auto r = sim::random_positions(scene, species, rng);
  EXPECT_EQ(r.size(), 20000u);
  sim::Simulation simulation(scene, r, std::vector<Vector2d>(r.size(), Vector2d::Zero()), species);
  EXPECT_EQ(simulation.stats().overlaps, 0);
  scene = test::monodisperse(1000, 0.6, 1.0);
  EXPECT_THROW(sim::random_positions(scene, sim::species_list(scene), rng), sim::SimulationError);
}

TEST(InitialState, MaxwellianHasZeroMomentumAndExactTemperature) {
  std::vector<double> mass(1000, 1.0);
  for (std::size_t i = 0; i < 100; ++i) mass[i] = 8.0;
  sim::Rng rng(2);
  const auto v = sim::maxwellian_velocities(mass, 2.5, rng);
  Vector2d p = Vector2d::Zero();
  double e = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    p += mass[i] * v[i];
    e += 0.5 * mass[i] * v[i].squaredNorm();
  }
  EXPECT_LT(p.norm(), 1e-12);
  EXPECT_NEAR(e, 1000 * 2.5, 1e-9);
}
