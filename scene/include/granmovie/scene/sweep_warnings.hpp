#pragma once
// What a sweep would run, but likely not as meant: an axis listing a value
// twice (1 and 1.0 too: its points would run twice), an axis whose values
// change the species' names (sweep.h5 matches species by their order, under
// the first point's names). Warnings, not errors: the sweep still runs.

#include <string>
#include <vector>

#include "granmovie/scene/sweep_file.hpp"

namespace granmovie::scene {

// One line each, "SOURCE: axes.KEY ...", for the sweep to print as warnings.
// Loads the base scene once per axis value (never once per point); a scene
// that fails to load is left to the points' own checks.
std::vector<std::string> sweep_warnings(const SweepFile& sweep);

}  // namespace granmovie::scene
