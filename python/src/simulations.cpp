// gm.Simulation: a scene's simulation, run to chosen times from Python.
//
// run() releases the GIL, so other Python threads go on while the event
// loop runs. Ctrl-C: Python's own SIGINT handler only notes the signal; the
// loop's wall-time hook (RunCallbacks::checkpoint, every 0.1 s of wall time
// between two events) takes the GIL back for a moment and asks Python
// (PyErr_CheckSignals); when a handler raised, the loop's stop flag ends the
// run between two events and the exception (KeyboardInterrupt) is raised
// from run(). The simulation is left between two events, where a later
// run() goes on exactly as an unstopped one would (the loop's pauses change
// nothing: docs/python.md).
//
// The frames: run(until=t) at a frame time stops after that frame's event
// (frames come before the end at equal times), so frame() is the frame
// `granmovie run` stores at t, bit for bit.

#include <atomic>
#include <sstream>

#include "bindings.hpp"
#include "errors.hpp"
#include "granmovie/sim/simulation.hpp"
#include "observables.hpp"
#include "scene_times.hpp"

namespace granmovie::python {
namespace {

struct SimulationValue {
  SceneHandle scene;
  std::unique_ptr<sim::Simulation> simulation;
  bool running = false;    // in run() (changed with the GIL held)
  bool collapsed = false;  // the run collapsed: it cannot go on

  explicit SimulationValue(SceneHandle s) : scene(std::move(s)) {
    const py::gil_scoped_release unlocked;  // placing many disks takes a while
    simulation = std::make_unique<sim::Simulation>(scene->file.physics);
  }
  // Between two runs only: a run in another thread owns the state.
  const sim::Simulation& idle() const {
    if (running) throw std::runtime_error("the simulation is running (Simulation.run in another thread)");
    return *simulation;
  }
};

void run(SimulationValue& v, std::optional<double> until) {
  v.idle();  // refused while another thread runs it
  const double end = v.scene->file.physics.end_time();
  if (v.collapsed) throw Collapse(v.scene->file.source, v.simulation->collapse());
  const double target = until ? snapped_to_frame(v.scene->file.physics, *until) : end;
  if (std::isnan(target)) throw py::value_error("until: expected a time (s), not NaN");
  if (target > end * (1 + 1e-12))
    throw py::value_error("until = " + py::repr(py::float_(target)).cast<std::string>() + " s: the scene ends at " +
                          py::repr(py::float_(end)).cast<std::string>() +
                          " s (run.warmup + run.duration); load it with set=[\"run.duration=...\"] to go further");
  if (target <= v.simulation->time()) return;

  std::atomic<bool> stop{false};
  bool interrupted = false;  // a Python signal handler raised (its error is set)
  sim::RunCallbacks callbacks;
  callbacks.stop = &stop;
  callbacks.checkpoint_interval = 0.1;  // s of wall time: a Ctrl-C is answered well within a second
  callbacks.checkpoint = [&] {
    const py::gil_scoped_acquire locked;
    if (PyErr_CheckSignals() != 0) {
      interrupted = true;
      stop = true;
    }
  };
  sim::RunStatus status;
  v.running = true;
  try {
    const py::gil_scoped_release unlocked;
    status = v.simulation->run_until(target, callbacks);
  } catch (...) {
    v.running = false;
    throw;
  }
  v.running = false;
  if (interrupted) throw py::error_already_set();
  if (status == sim::RunStatus::Collapsed) {
    v.collapsed = true;
    throw Collapse(v.scene->file.source, v.simulation->collapse());
  }
}

}  // namespace

void bind_simulations(py::module_& m) {
  py::class_<SimulationValue>(m, "Simulation",
                              "The event-driven simulation of a scene: Simulation(scene) makes its initial "
                              "state; run(until=t) advances it; frame() is its state now.")
      .def(py::init<SceneHandle>(), py::arg("scene"))
      .def("run", &run, py::arg("until") = py::none(),
           "Advances to simulated time `until` (s; default: the scene's end, warmup + duration). Releases the "
           "GIL; Ctrl-C raises KeyboardInterrupt within a second, the simulation left as it was between two "
           "events, ready to go on. A time within 1e-9 (relative) of a frame time is that frame's time. "
           "Raises CollapseError at an inelastic collapse.")
      .def_property_readonly("time", [](const SimulationValue& v) { return v.idle().time(); }, "s, simulated")
      .def_property_readonly("collisions", [](const SimulationValue& v) { return v.idle().stats().collisions; })
      .def_property_readonly("end_time", [](const SimulationValue& v) { return v.scene->file.physics.end_time(); })
      .def_property_readonly("scene", [](const SimulationValue& v) { return v.scene; })
      .def_property_readonly("stats", [](const SimulationValue& v) { return stats_dict(v.idle().stats()); },
                             "The engine's counters (as a run file's /stats), and wall_seconds.")
      .def_property_readonly("kinetic_energy", [](const SimulationValue& v) { return v.idle().kinetic_energy(); },
                             "sum m v^2 / 2, mass units (m/s)^2")
      .def_property_readonly("species_temperature",
                             [](const SimulationValue& v) { return owned(v.idle().species_temperature()); },
                             "(S,) <m v^2 / 2> per species now")
      .def_property_readonly("profiles", [](const SimulationValue& v) { return profiles_object(v.idle().profiles()); },
                             "The profiles so far (None without [profiles]).")
      .def_property_readonly("series", [](const SimulationValue& v) {
                               return series_object(v.idle().series(), v.scene->file.physics.series_interval.has_value());
                             },
                             "The time series so far (None without [series]).")
      .def("frame",
           [](const SimulationValue& v) {
             return frame_object(v.idle().frame(), v.scene);
           },
           "The disks now, as a Frame.")
      .def("__len__", [](const SimulationValue& v) { return v.simulation->size(); })
      .def("__repr__", [](const SimulationValue& v) {
        std::ostringstream out;
        out << "<granmovie.Simulation of " << v.simulation->size() << " disks at t = "
            << (v.running ? std::string("(running)") : std::to_string(v.simulation->time()) + " s") << " of "
            << v.scene->file.physics.end_time() << " s>";
        return out.str();
      });
}

}  // namespace granmovie::python
