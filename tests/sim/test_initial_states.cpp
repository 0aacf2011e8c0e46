// Initial states beside walls: random placement clear of the walls' surfaces
// and inside species regions; given states used as they are, or refused disk
// by disk with the disk and its row named.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "granmovie/sim/error.hpp"
#include "granmovie/sim/initial_state.hpp"
#include "granmovie/sim/simulation.hpp"
#include "scenes.hpp"

using namespace granmovie;

TEST(InitialStates, SpeciesRegionsAndWallsBoundThePlacement) {
  // An intruder held to the bottom strip of a bed with a vibrating floor:
  // every disk clear of the floor's surface at t = 0 and of the walls, the
  // intruder wholly inside its region.
  sim::Scene s = test::monodisperse(300, 0.15, 0.9, 3);
  test::close_with_walls(s, true, true);
  test::wall(s, sim::WallSide::Bottom) = sim::WallSpec{0.9, 0.01, 10.0, M_PI / 2, {}};  // at 2A = 0.02 m at t = 0
  s.species.push_back({"intruder", 0.05, 1, 8.0, std::array<double, 4>{0.2, 0.0, 0.8, 0.2}});
  const sim::InitialState state = sim::make_initial_state(s);
  ASSERT_EQ(state.position.size(), 301u);
  for (std::size_t i = 0; i < state.position.size(); ++i) {
    const double a = s.species[static_cast<std::size_t>(state.species[i])].radius;
    const auto& r = state.position[i];
    EXPECT_GE(r.y() - a, 0.02 - 1e-15);
    EXPECT_LE(r.y() + a, 1.0);
    EXPECT_GE(r.x() - a, 0.0);
    EXPECT_LE(r.x() + a, 1.0);
    if (state.species[i] == 1) {
      EXPECT_GE(r.x() - a, 0.2);
      EXPECT_LE(r.x() + a, 0.8);
      EXPECT_LE(r.y() + a, 0.2);
    }
  }
  // A region too small for its disk is refused, naming the species.
  s.species[1].region = std::array<double, 4>{0.2, 0.0, 0.25, 0.2};
  try {
    sim::make_initial_state(s);
    ADD_FAILURE() << "no error";
  } catch (const sim::SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("intruder"), std::string::npos) << e.what();
  }
}

TEST(InitialStates, AGivenStateIsUsedAsItIsAndCheckedDiskByDisk) {
  sim::Scene s = test::one_disk(1.0, 1.0, 0.05);
  s.species[0].count = 3;
  test::close_with_walls(s, false, true);
  s.gravity = {0, -9.81};
  sim::GivenState given;
  given.position = {{0.5, 0.06}, {0.2, 0.5}, {0.99, 0.3}};  // the last one across the periodic side
  given.velocity = {{0.0, 0.0}, {1.0, -2.0}, {0.5, 0.5}};
  given.species = {0, 0, 0};
  s.initial_state = given;
  sim::Simulation simulation(s);
  const Frame f = simulation.frame();
  ASSERT_EQ(f.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {  // in its order, as given
    EXPECT_EQ(f.position[i], given.position[i]);
    EXPECT_EQ(f.velocity[i], given.velocity[i]);
  }
  auto refused = [&](sim::GivenState state, const std::string& words) {
    sim::Scene bad = s;
    bad.initial_state = std::move(state);
    try {
      sim::Simulation simulation_of_bad(bad);
      ADD_FAILURE() << "no error for " << words;
    } catch (const sim::SimulationError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  sim::GivenState overlap = given;
  overlap.position[2] = {0.25, 0.52};
  refused(overlap, "disk 1 (row 2 of the state) overlaps disk 2 (row 3)");
  sim::GivenState through_the_side = given;  // 0.99 and 0.03 are 0.04 apart across the periodic side
  through_the_side.position[1] = {0.03, 0.3};
  refused(through_the_side, "overlaps disk 2");
  sim::GivenState in_the_floor = given;
  in_the_floor.position[0] = {0.5, 0.04};
  refused(in_the_floor, "disk 0 (row 1 of the state) at (0.5, 0.04) reaches into the floor");
  sim::GivenState outside = given;
  outside.position[2] = {1.5, 0.3};
  refused(outside, "disk 2 (row 3 of the state) at (1.5, 0.3) lies outside the box");
  sim::GivenState short_one = given;
  short_one.position.pop_back();
  short_one.velocity.pop_back();
  short_one.species.pop_back();
  refused(short_one, "2 disks, but the species count 3");
}
