// Renumbering at large N (EventLoop::renumber): particles renumbered along the
// cells every few re-origins keep their identity outside (frames in the same
// order, species, continuous trajectories), the dynamics stays exact (energy
// conserved, no overlaps) and deterministic, and a checkpoint across
// renumberings restores bit for bit.
#include <gtest/gtest.h>

#include <cmath>

#include "granmovie/sim/simulation.hpp"
#include "scenes.hpp"

using namespace granmovie;

namespace {

sim::Scene large_gas() {
  sim::Scene s = test::monodisperse(70000, 0.3, 1.0, 11);  // above the renumbering threshold
  s.duration = 1e9;
  return s;
}

}  // namespace

TEST(Renumber, ParticlesKeepTheirIdentityAndTheDynamicsStaysExact) {
  sim::Simulation simulation(large_gas());
  const double e0 = simulation.kinetic_energy();
  Frame before = simulation.frame();
  double t0 = simulation.time();
  int renumberings = 0;
  // Frames a little apart across several renumberings (one every 16 events
  // per particle): every disk, by its number, moved no further than its
  // speed allows.
  for (int step = 0; step < 8; ++step) {
    simulation.run_until(simulation.time() + 6e-3);
    const Frame after = simulation.frame();
    ASSERT_EQ(after.species, before.species);
    const double dt = simulation.time() - t0;
    for (std::size_t i = 0; i < after.size(); i += 97) {
      double dx = after.position[i][0] - before.position[i][0], dz = after.position[i][1] - before.position[i][1];
      dx -= std::nearbyint(dx);
      dz -= std::nearbyint(dz);
      const double vmax = 10.0;  // m/s: far above any speed at T = 1 in this gas (the fastest of 70000 is about 5)
      ASSERT_LE(std::hypot(dx, dz), vmax * dt) << "disk " << i << " jumped";
    }
    before = after;
    t0 = simulation.time();
    renumberings = static_cast<int>(simulation.stats().renumberings);
  }
  EXPECT_GE(renumberings, 2);
  EXPECT_NEAR(simulation.kinetic_energy(), e0, 1e-9 * e0);
  EXPECT_EQ(simulation.stats().overlaps, 0);
}

TEST(Renumber, DeterministicAndCheckpointedBitForBit) {
  const sim::Scene scene = large_gas();
  sim::Simulation a(scene), b(scene);
  a.run_until(0.02);
  b.run_until(0.02);
  ASSERT_GE(a.stats().renumberings, 1);
  EXPECT_EQ(a.frame().position, b.frame().position);
  auto restored = sim::Simulation::restore(scene, a.save_state());
  a.run_until(0.035);
  restored->run_until(0.035);
  ASSERT_GT(a.stats().renumberings, 1);
  EXPECT_EQ(a.frame().position, restored->frame().position);
  EXPECT_EQ(a.frame().velocity, restored->frame().velocity);
  EXPECT_EQ(a.stats().collisions, restored->stats().collisions);
}
