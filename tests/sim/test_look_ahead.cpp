// The event loop's look-ahead (sim/src/look_ahead.hpp) only prefetches: a run
// gives the same bits at every depth, for every set of rules (the paper's
// box with reservoirs, a vibrated bed under gravity with the TC model, rough
// disks between thermal walls), and a large system, where it is on by
// default, runs and resumes from a checkpoint as with it off. Its counters
// show that it works ahead at all: most events were foreseen.
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include "granmovie/sim/simulation.hpp"
#include "scenes.hpp"

using namespace granmovie;

namespace {

struct Outcome {
  Frame frame;
  sim::RunStats stats;
  std::vector<std::int64_t> by_links;
};

// depth < 0: the engine's own choice.
Outcome run(const sim::Scene& scene, double until, int depth) {
  sim::Simulation simulation(scene);
  if (depth >= 0) simulation.set_look_ahead(static_cast<std::size_t>(depth));
  simulation.run_until(until);
  return {simulation.frame(), simulation.stats(), simulation.look_ahead_events()};
}

void expect_same(const Outcome& a, const Outcome& b, const std::string& what) {
  // Compared as numbers, bit for bit (== of doubles, none is NaN).
  EXPECT_EQ(a.frame.position, b.frame.position) << what;
  EXPECT_EQ(a.frame.velocity, b.frame.velocity) << what;
  EXPECT_EQ(a.frame.angular_velocity, b.frame.angular_velocity) << what;
  EXPECT_EQ(a.frame.orientation, b.frame.orientation) << what;
  EXPECT_EQ(a.stats.events, b.stats.events) << what;
  EXPECT_EQ(a.stats.collisions, b.stats.collisions) << what;
  EXPECT_EQ(a.stats.cell_crossings, b.stats.cell_crossings) << what;
  EXPECT_EQ(a.stats.stale_events, b.stats.stale_events) << what;
  EXPECT_EQ(a.stats.wall_collisions, b.stats.wall_collisions) << what;
  EXPECT_EQ(a.stats.reservoir_crossings, b.stats.reservoir_crossings) << what;
}

double foreseen_share(const std::vector<std::int64_t>& by_links) {
  const auto all = std::accumulate(by_links.begin(), by_links.end(), std::int64_t{0});
  return all > 0 ? 1.0 - static_cast<double>(by_links.front()) / static_cast<double>(all) : 0.0;
}

struct Case {
  std::string name;
  sim::Scene scene;
  double until;
};

std::vector<Case> cases() {
  std::vector<Case> all;
  all.push_back({"paper mixture with reservoirs", test::paper_mixture(0.9, 4.0, 3), 0.03});
  sim::Scene bed = test::monodisperse(600, 0.3, 0.8, 5);
  test::close_with_walls(bed, true, true, sim::WallSpec{0.9, 0, 0, 0, {}});
  test::wall(bed, sim::WallSide::Bottom) = sim::WallSpec{0.95, 0.004, 40.0, 0.0, {}};
  bed.gravity = {0, -5};
  bed.tc = 1e-5;
  all.push_back({"vibrated bed under gravity", bed, 1.0});
  sim::Scene rough = test::monodisperse(800, 0.25, 0.9, 7);
  rough.tangential_restitution = 0.4;
  rough.friction = 0.3;
  test::close_with_walls(rough, false, true, sim::WallSpec{1.0, 0, 0, 0, 1.0});
  all.push_back({"rough disks between thermal walls", rough, 2.0});
  return all;
}

}  // namespace

TEST(LookAhead, SameBitsAtEveryDepth) {
  for (const Case& c : cases()) {
    const Outcome off = run(c.scene, c.until, 0);
    ASSERT_GT(off.stats.collisions, 10000) << c.name;
    EXPECT_EQ(foreseen_share(off.by_links), 0.0) << c.name << ": depth 0 is off";
    for (const int depth : {1, 3, 8}) {
      const Outcome on = run(c.scene, c.until, depth);
      expect_same(off, on, c.name + ", depth " + std::to_string(depth));
      // In the benchmarks 92 % of the events were foreseen at depth 3
      // (docs/performance.md); far fewer would mean the queue's peek shows
      // the wrong slots.
      if (depth >= 3) {
        EXPECT_GT(foreseen_share(on.by_links), 0.6) << c.name << ", depth " << depth;
      }
    }
  }
}

// Past the engine's threshold the look-ahead is on by default; a checkpoint
// taken in the middle (its state has no look-ahead in it) resumes to the same
// bits as the uninterrupted run without it.
TEST(LookAhead, LargeSystemsUseItByDefaultAndResumeTheSame) {
  const sim::Scene scene = test::monodisperse(24000, 0.2, 0.95, 11);
  const double until = 0.01;
  const Outcome off = run(scene, until, 0);
  ASSERT_GT(off.stats.collisions, 20000);
  const Outcome automatic = run(scene, until, -1);
  expect_same(off, automatic, "default depth");
  EXPECT_GT(foreseen_share(automatic.by_links), 0.6);

  sim::Simulation first(scene);
  first.run_until(until / 2);
  const std::vector<std::byte> state = first.save_state();
  auto restored = sim::Simulation::restore(scene, state);
  restored->run_until(until);
  expect_same(off, {restored->frame(), restored->stats(), restored->look_ahead_events()}, "resumed");
  EXPECT_GT(foreseen_share(restored->look_ahead_events()), 0.6);
}

// Above 65,536 disks the particles are renumbered every second clock
// re-origin (renumber.cpp): the look-ahead forgets its events then (their
// numbers change) and goes on; the run stays the same bits as without it.
TEST(LookAhead, RenumberedSystemsRunTheSame) {
  const sim::Scene scene = test::monodisperse(66000, 0.2, 0.95, 13);
  const double until = 0.025;
  const Outcome off = run(scene, until, 0);
  // At least two re-origins (every 8 N + 4096 events), so at least one renumbering.
  ASSERT_GT(off.stats.events, 2 * (8 * 66000 + 4096));
  const Outcome automatic = run(scene, until, -1);
  expect_same(off, automatic, "renumbered, default depth");
  EXPECT_GT(foreseen_share(automatic.by_links), 0.6);
}
