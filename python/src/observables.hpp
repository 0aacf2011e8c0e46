#pragma once
// Profiles, time series and counters (sim/observables.hpp, run_stats.hpp)
// as Python objects: gm.Profiles and gm.Series hold the C++ value, their
// arrays views of its vectors shaped as docs/run-file.md lays them out.

#include "bindings.hpp"
#include "granmovie/sim/observables.hpp"
#include "granmovie/sim/run_stats.hpp"

namespace granmovie::python {

// None when the run has none (bins = 0; no sample).
py::object profiles_object(sim::Profiles profiles);
py::object series_object(sim::Series series);
py::dict stats_dict(const sim::RunStats& stats);
void bind_observables(py::module_& m);

}  // namespace granmovie::python
