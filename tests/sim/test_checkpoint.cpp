// Checkpoints of the engine: a simulation saved at any point between events
// and restored goes on exactly, to the bit, as the one never saved — frames,
// profiles and their blocks, series and every counter — and bytes that are
// not a state of the scene are refused.
#include <gtest/gtest.h>

#include <atomic>

#include "granmovie/sim/error.hpp"
#include "granmovie/sim/simulation.hpp"
#include "scenes.hpp"

using namespace granmovie;

namespace {

sim::Scene scene_with_everything() {
  sim::Scene s = test::paper_mixture(0.9, 3.0, 7);
  s.warmup = 0.05;
  s.duration = 0.25;
  s.tc = 1e-5;
  s.frame_interval = 0.02;
  s.profiles = sim::ProfileSpec{40, 0.002, 8};
  s.series_interval = 0.01;
  return s;
}

struct Outcome {
  std::vector<Frame> frames;
  sim::Profiles profiles;
  sim::Series series;
  sim::RunStats stats;
};

void expect_same(const Outcome& a, const Outcome& b) {
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t k = 0; k < a.frames.size(); ++k) {
    EXPECT_EQ(a.frames[k].time, b.frames[k].time) << k;
    EXPECT_EQ(a.frames[k].position, b.frames[k].position) << k;
    EXPECT_EQ(a.frames[k].velocity, b.frames[k].velocity) << k;
  }
  EXPECT_EQ(a.profiles.density, b.profiles.density);
  EXPECT_EQ(a.profiles.density_blocks, b.profiles.density_blocks);
  EXPECT_EQ(a.profiles.temperature, b.profiles.temperature);
  EXPECT_EQ(a.profiles.density_error, b.profiles.density_error);
  EXPECT_EQ(a.series.time, b.series.time);
  EXPECT_EQ(a.series.temperature, b.series.temperature);
  EXPECT_EQ(a.series.pressure, b.series.pressure);
  EXPECT_EQ(a.series.collisions, b.series.collisions);
  EXPECT_EQ(a.series.wall_collisions, b.series.wall_collisions);
  EXPECT_EQ(a.series.wall_work, b.series.wall_work);
  EXPECT_EQ(a.series.potential_energy, b.series.potential_energy);
  EXPECT_EQ(a.stats.wall_collisions, b.stats.wall_collisions);
  EXPECT_EQ(a.stats.wall_checks, b.stats.wall_checks);
  EXPECT_EQ(a.stats.events, b.stats.events);
  EXPECT_EQ(a.stats.collisions, b.stats.collisions);
  EXPECT_EQ(a.stats.cell_crossings, b.stats.cell_crossings);
  EXPECT_EQ(a.stats.reservoir_crossings, b.stats.reservoir_crossings);
  EXPECT_EQ(a.stats.band_kicks, b.stats.band_kicks);
  EXPECT_EQ(a.stats.stale_events, b.stats.stale_events);
  EXPECT_EQ(a.stats.tc_elastic, b.stats.tc_elastic);
  EXPECT_EQ(a.stats.reorigins, b.stats.reorigins);
}

Outcome finish(sim::Simulation& simulation, std::vector<Frame> frames) {
  sim::RunCallbacks callbacks;
  callbacks.frame = [&](const Frame& f) { frames.push_back(f); };
  EXPECT_EQ(simulation.run(callbacks), sim::RunStatus::Completed);
  return {frames, simulation.profiles(), simulation.series(), simulation.stats()};
}

}  // namespace

TEST(Checkpoint, RestoredRunsAreBitIdenticalWhereverTheyWereSaved) {
  const sim::Scene scene = scene_with_everything();
  sim::Simulation whole(scene);
  const Outcome reference = finish(whole, {});
  ASSERT_GT(reference.stats.reorigins, 2);  // saves land between re-origins too

  // Saved at a frame, at a stop between events, and before the warm-up ends.
  for (int at : {0, 3, 7, 11}) {
    sim::Simulation first(scene);
    std::vector<Frame> frames;
    std::vector<std::byte> state;
    std::atomic<bool> stop{false};
    sim::RunCallbacks callbacks;
    callbacks.frame = [&](const Frame& f) {
      frames.push_back(f);
      if (static_cast<int>(frames.size()) == at) {
        state = first.save_state();
        stop = true;  // and stop a little later, between two particle events
      }
    };
    callbacks.stop = &stop;
    if (at == 0) {
      first.run_until(0.01);
      state = first.save_state();
    } else {
      ASSERT_EQ(first.run(callbacks), sim::RunStatus::Stopped);
      // Restart from the state saved at the frame, not where it stopped.
      frames.resize(static_cast<std::size_t>(at));
    }
    auto restored = sim::Simulation::restore(scene, state);
    expect_same(finish(*restored, frames), reference);
    // And from where it stopped: saved after run() returned.
    if (at > 0) {
      auto again = sim::Simulation::restore(scene, first.save_state());
      std::vector<Frame> upto(frames.begin(), frames.begin() + at);
      (void)upto;
      const Outcome continued = finish(*again, {});
      const auto stopped_frames = first.stats().frames;
      ASSERT_LE(static_cast<std::size_t>(stopped_frames), reference.frames.size());
      std::vector<Frame> all(reference.frames.begin(), reference.frames.begin() + stopped_frames);
      all.insert(all.end(), continued.frames.begin(), continued.frames.end());
      expect_same({all, continued.profiles, continued.series, continued.stats}, reference);
    }
  }
}

TEST(Checkpoint, WallsAndGravityResumeBitIdentically) {
  // The paper's lines in a box with walls: a floor vibrating at 200 Hz, a
  // thermal ceiling, inelastic side walls, gravity, tc; saved at frames
  // before and after re-origins (the floor's phase follows the origin).
  sim::Scene scene = scene_with_everything();
  scene.boundary_x = scene.boundary_z = sim::Boundary::Walls;
  scene.walls[0] = sim::WallSpec{0.9, 2e-4, 200.0, 0.5, {}};
  scene.walls[1] = sim::WallSpec{1.0, 0, 0, 0, 2.0};
  scene.walls[2] = scene.walls[3] = sim::WallSpec{0.8, 0, 0, 0, {}};
  scene.gravity = {0.5, -5.0};
  sim::Simulation whole(scene);
  const Outcome reference = finish(whole, {});
  ASSERT_GT(reference.stats.reorigins, 2);
  ASSERT_GT(reference.stats.wall_collisions, 1000);
  ASSERT_EQ(reference.series.potential_energy.size(), reference.series.time.size());
  for (int at : {2, 9}) {
    sim::Simulation first(scene);
    std::vector<Frame> frames;
    std::vector<std::byte> state;
    std::atomic<bool> stop{false};
    sim::RunCallbacks callbacks;
    callbacks.frame = [&](const Frame& f) {
      frames.push_back(f);
      if (static_cast<int>(frames.size()) == at) {
        state = first.save_state();
        stop = true;
      }
    };
    callbacks.stop = &stop;
    ASSERT_EQ(first.run(callbacks), sim::RunStatus::Stopped);
    frames.resize(static_cast<std::size_t>(at));
    auto restored = sim::Simulation::restore(scene, state);
    expect_same(finish(*restored, frames), reference);
    for (std::size_t k = 0; k < reference.frames.size(); ++k)
      ASSERT_EQ(reference.frames[k].walls.size(), 4u);
  }
  // A state of the walled scene is not one of the periodic scene.
  sim::Simulation simulation(scene);
  simulation.run_until(0.06);
  EXPECT_THROW(sim::Simulation::restore(scene_with_everything(), simulation.save_state()), sim::SimulationError);
}

TEST(Checkpoint, BytesThatAreNotAStateOfTheSceneAreRefused) {
  const sim::Scene scene = scene_with_everything();
  sim::Simulation simulation(scene);
  simulation.run_until(0.06);
  const std::vector<std::byte> state = simulation.save_state();
  EXPECT_THROW(sim::Simulation::restore(scene, {}), sim::SimulationError);
  auto truncated = state;
  truncated.resize(state.size() / 2);
  EXPECT_THROW(sim::Simulation::restore(scene, truncated), sim::SimulationError);
  auto longer = state;
  longer.push_back(std::byte{0});
  EXPECT_THROW(sim::Simulation::restore(scene, longer), sim::SimulationError);
  sim::Scene other = scene;
  other.species[0].count -= 1;
  EXPECT_THROW(sim::Simulation::restore(other, state), sim::SimulationError);
  // Flipping bytes anywhere is refused or restores something (checksums are the file's job), never a crash.
  for (std::size_t at = 0; at < state.size(); at += state.size() / 97 + 1) {
    auto flipped = state;
    flipped[at] ^= std::byte{0xff};
    try {
      sim::Simulation::restore(scene, flipped);
    } catch (const sim::SimulationError&) {
    }
  }
}
