#pragma once
// SimulationError: every failure of granmovie::sim — a request the model
// cannot meet (an initial state that cannot be placed) or inputs that do not
// fit together (positions, velocities and species of different lengths).

#include <stdexcept>

namespace granmovie::sim {

struct SimulationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace granmovie::sim
