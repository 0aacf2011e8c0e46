#pragma once
// A scene's frame times, as the simulation's schedule computes them
// (sim/src/schedule.hpp: the k-th at warmup + k * interval, from k, the last
// within rounding of the end kept at the end).

#include <vector>

#include "granmovie/sim/scene.hpp"

namespace granmovie::python {

std::vector<double> frame_times(const sim::Scene& scene);
// `time`, or the frame time it is within a billionth (relative) of: so that
// Simulation.run(until=1.5) stops exactly where the run's frame at 1.5 s is.
double snapped_to_frame(const sim::Scene& scene, double time);

}  // namespace granmovie::python
