#pragma once
// Errors as a Python user expects them. Every error type the libraries throw
// is turned into a Python exception (errors.cpp), so that no input — also
// none the fuzzers found — ends the interpreter:
//   scene::SceneError, sim::SimulationError   ValueError (file, line and key in the message)
//   io::IoError, files::FileError, FileFailure OSError (a damaged run file, a PNG that cannot be read)
//   FileMissing                               FileNotFoundError (errno ENOENT, filename set)
//   render::RenderError                       RuntimeError (OpenGL, fonts)
//   Collapse                                  gm.CollapseError (a RuntimeError), naming tc
//   std::bad_alloc, other std::exception      MemoryError, RuntimeError (pybind11's own)

#include <filesystem>
#include <stdexcept>
#include <string>

#include "granmovie/sim/simulation.hpp"

namespace granmovie::python {

struct FileMissing : std::runtime_error {
  FileMissing(const std::filesystem::path& file, const std::string& what)
      : std::runtime_error(what + " " + file.string() + ": no such file"), path(file) {}
  std::filesystem::path path;
};

// A file of the render library's (PNG, movie) that could not be read or
// written: an OSError rather than the RuntimeError of other RenderErrors.
struct FileFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Inelastic collapse, with what the run reported and the message of
// `granmovie run` (which names [collisions] tc and a value for it).
struct Collapse : std::runtime_error {
  Collapse(const std::string& source, const sim::CollapseReport& report);
  sim::CollapseReport report;
};

// Throws FileMissing when nothing (not even a dangling link) is at `path`;
// `what` names it in the message ("scene file").
void require_file(const std::filesystem::path& path, const std::string& what);

// Runs f, turning a RenderError into a FileFailure (for the file functions).
template <class F>
auto as_file_failure(F&& f) -> decltype(f());

}  // namespace granmovie::python

#include "granmovie/render/error.hpp"

template <class F>
auto granmovie::python::as_file_failure(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const render::RenderError& e) {
    throw FileFailure(e.what());
  }
}
