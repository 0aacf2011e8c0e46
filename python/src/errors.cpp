// Exception translation (errors.hpp has the table).

#include "errors.hpp"

#include <cerrno>
#include <sstream>

#include "bindings.hpp"
#include "granmovie/files/output_files.hpp"
#include "granmovie/io/error.hpp"
#include "granmovie/render/error.hpp"
#include "granmovie/scene/scene_file.hpp"
#include "granmovie/sim/error.hpp"

namespace granmovie::python {
namespace {

// The message of `granmovie run` for a collapse (tools/granmovie/run_job.cpp).
std::string collapse_message(const std::string& source, const sim::CollapseReport& c) {
  std::ostringstream msg;
  msg << source << ": inelastic collapse at t = " << c.time << " s: " << c.collisions << " collisions "
      << (c.window > 0 ? "in " + std::to_string(c.window) + " s of simulated time" : std::string("with the clock stalled"))
      << " (mean free path " << c.free_path << " of the smallest radius): collisions per unit time diverge and the run "
      << "cannot go on. Use the TC model: set [collisions] tc, the time after a collision during which "
      << "a disk's next collisions are elastic, e.g. tc = " << 0.02 * c.initial_free_time
      << " (2 % of the initial mean free time by Enskog, " << c.initial_free_time << " s)";
  return msg.str();
}

}  // namespace

Collapse::Collapse(const std::string& source, const sim::CollapseReport& r)
    : std::runtime_error(collapse_message(source, r)), report(r) {}

void require_file(const std::filesystem::path& path, const std::string& what) {
  std::error_code error;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, error))) throw FileMissing(path, what);
}

void bind_errors(py::module_& m) {
  // Made once and kept for the process: the translator below raises it.
  static py::handle collapse_error = [&] {
    py::object type = py::reinterpret_steal<py::object>(
        PyErr_NewExceptionWithDoc("granmovie.CollapseError",
                                  "Inelastic collapse: collisions per unit time diverge and the run cannot go on. "
                                  "Attributes: time (s), collisions, window (s), free_path (in smallest radii), "
                                  "initial_free_time (s), suggested_tc (s); the message names [collisions] tc.",
                                  PyExc_RuntimeError, nullptr));
    if (!type) throw py::error_already_set();
    m.attr("CollapseError") = type;
    return type.release();
  }();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Collapse& e) {
      py::object error = py::handle(collapse_error)(e.what());
      const auto& r = e.report;
      error.attr("time") = r.time;
      error.attr("collisions") = r.collisions;
      error.attr("window") = r.window;
      error.attr("free_path") = r.free_path;
      error.attr("initial_free_time") = r.initial_free_time;
      error.attr("suggested_tc") = 0.02 * r.initial_free_time;
      PyErr_SetObject(collapse_error.ptr(), error.ptr());
    } catch (const FileMissing& e) {
      // FileNotFoundError(errno, message, filename), as open() raises it.
      const py::tuple args = py::make_tuple(ENOENT, e.what(), e.path.string());
      PyErr_SetObject(PyExc_FileNotFoundError, args.ptr());
    } catch (const scene::SceneError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const sim::SimulationError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const io::IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const files::FileError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const FileFailure& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const render::RenderError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
}

}  // namespace granmovie::python
