#pragma once
// Profiles, time series and counters (sim/observables.hpp, run_stats.hpp)
// as Python objects: gm.Profiles and gm.Series hold the C++ value, their
// arrays views of its vectors shaped as docs/run-file.md lays them out.

#include "bindings.hpp"
#include "granmovie/sim/observables.hpp"
#include "granmovie/sim/run_stats.hpp"

namespace granmovie::python {

// None when the run has none (profiles: bins = 0; series: not `present`,
// the scene has no [series] or the file no /series).
py::object profiles_object(sim::Profiles profiles);
py::object series_object(sim::Series series, bool present);
// The engine's counters, and wall_seconds.
py::dict stats_dict(const sim::RunStats& stats);
// Those a run file stores in /stats (the others are the engine's own).
py::dict stored_stats_dict(const sim::RunStats& stats);
void bind_observables(py::module_& m);

}  // namespace granmovie::python
