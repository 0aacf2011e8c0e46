// Smooth disks run as they ran before rough disks existed: a hash of the
// state (positions, velocities, collisions) of two smooth scenes — the
// paper's mixture with reservoirs, and a walled bed under gravity with the TC
// model — after a fixed simulated time, against the value the build of
// commit 1d9a477 (the last one without rotation) gives for this same code.
// A change of any bit of a smooth run fails it; an intended change of the
// smooth engine updates the value, saying why.
#include <gtest/gtest.h>

#include <cstdint>

#include "granmovie/sim/simulation.hpp"
#include "scenes.hpp"

using namespace granmovie;

namespace {

std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t bytes) {
  const auto* b = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) {
    h ^= b[i];
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace

TEST(SmoothRegression, SameBitsAsTheBuildBeforeRotation) {
  std::uint64_t h = 1469598103934665603ULL;
  for (int which = 0; which < 2; ++which) {
    sim::Scene s = which == 0 ? test::paper_mixture(0.9, 2.0, 5) : test::monodisperse(500, 0.3, 0.8, 9);
    if (which == 1) {
      test::close_with_walls(s, false, true, sim::WallSpec{0.9, 0, 0, 0, {}});
      s.gravity = {0, -5};
      s.tc = 1e-5;
    }
    sim::Simulation simulation(s);
    simulation.run_until(which == 0 ? 0.05 : 0.2);
    const Frame f = simulation.frame();
    EXPECT_TRUE(f.angular_velocity.empty());
    h = fnv1a(h, f.position.data(), f.position.size() * sizeof(f.position[0]));
    h = fnv1a(h, f.velocity.data(), f.velocity.size() * sizeof(f.velocity[0]));
    const std::int64_t collisions = simulation.stats().collisions;
    h = fnv1a(h, &collisions, sizeof collisions);
  }
  EXPECT_EQ(h, 0x786057da70c38b5aULL);
}
