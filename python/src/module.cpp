// The compiled part of the Python package granmovie (python/granmovie/__init__.py
// adds the pictures for Jupyter). docs/python.md describes every name.

#include "bindings.hpp"
#include "granmovie/io/run_writer.hpp"
#include "observables.hpp"

PYBIND11_MODULE(_granmovie, m) {
  namespace gm = granmovie::python;
  m.doc() = "granmovie: event-driven 2D granular gases, their run files and pictures (docs/python.md)";
  m.attr("__version__") = granmovie::io::program_version();
  gm::bind_errors(m);
  gm::bind_scenes(m);
  gm::bind_frames(m);
  gm::bind_observables(m);
  gm::bind_simulations(m);
  gm::bind_run_files(m);
  gm::bind_images(m);
}
