// gm.RunFile: a run file (docs/run-file.md) through io::RunReader, which
// checks every dataset against the stored scene before it is used: a damaged
// file is an OSError naming the dataset, never a wrong array. Frames are
// read when asked for (run.frames[k]); the rest when first asked for.
//
// HDF5 (Debian's, not thread-safe) is called with the GIL held.

#include <sstream>

#include "bindings.hpp"
#include "errors.hpp"
#include "granmovie/io/run_reader.hpp"
#include "granmovie/render/frame_history.hpp"
#include "granmovie/render/renderer.hpp"
#include "images.hpp"
#include "observables.hpp"

namespace granmovie::python {
namespace {

struct RunFileValue {
  std::filesystem::path path;
  std::unique_ptr<io::RunReader> reader;
  SceneHandle scene;

  RunFileValue(const std::filesystem::path& p, const std::vector<std::string>& set) : path(p) {
    require_file(p, "run file");
    check_look_overrides(set);  // the physics is what the run stored
    reader = std::make_unique<io::RunReader>(p, set);
    scene = std::make_shared<SceneValue>();
    scene->file = reader->scene();
    scene->overrides = set;
  }
  std::size_t frame_count() const { return reader->frame_times().size(); }
  // Index k of the frames, Python's way (negative from the end).
  std::size_t index(py::ssize_t k) const {
    const auto n = static_cast<py::ssize_t>(frame_count());
    if (k < -n || k >= n)
      throw py::index_error("frame " + std::to_string(k) + ": " + path.string() + " has " + std::to_string(n) +
                            " frames");
    return static_cast<std::size_t>(k < 0 ? k + n : k);
  }
  py::object frame(py::ssize_t k) const { return frame_object(reader->frame(index(k)), scene); }
};
using RunFileHandle = std::shared_ptr<RunFileValue>;

// run.frames: a sequence over the stored frames.
struct FrameList {
  RunFileHandle run;
};

// Stored frame k drawn as `granmovie render --frame k` draws it: the frames
// before it taken into the history first, as far as the style needs them.
py::array render_stored(const RunFileValue& run, py::ssize_t k, const std::vector<std::string>& set) {
  const std::size_t which = run.index(k);
  std::unique_ptr<io::RunReader> reread;
  const io::RunReader* reader = run.reader.get();
  if (!set.empty()) {
    check_look_overrides(set);
    reread = std::make_unique<io::RunReader>(run.path, set);
    reader = reread.get();
  }
  const auto& style = reader->scene().style;
  render::FrameHistory history;
  const auto need = render::history_need(style);
  const std::size_t before = need == render::HistoryNeed::EveryFrame   ? which
                             : need == render::HistoryNeed::FirstFrame ? std::min<std::size_t>(1, which)
                                                                       : 0;
  for (std::size_t j = 0; j < before; ++j) history.observe(reader->frame(j), style);
  return render_image(reader->frame(which), style, &history);
}

}  // namespace

void bind_run_files(py::module_& m) {
  py::class_<FrameList>(m, "FrameList", "The stored frames of a run file: len(), [k] (negative from the end), iteration.")
      .def("__len__", [](const FrameList& f) { return f.run->frame_count(); })
      .def("__getitem__", [](const FrameList& f, py::ssize_t k) { return f.run->frame(k); })
      .def("__getitem__",
           [](const FrameList& f, const py::slice& s) {
             std::size_t start = 0, stop = 0, step = 0, count = 0;
             if (!s.compute(f.run->frame_count(), &start, &stop, &step, &count)) throw py::error_already_set();
             py::list out;
             for (std::size_t i = 0; i < count; ++i) out.append(f.run->frame(static_cast<py::ssize_t>(start + i * step)));
             return out;
           })
      .def_property_readonly("times", [](const FrameList& f) { return owned(std::vector<double>(f.run->reader->frame_times())); },
                             "(F,) the frames' times, s")
      .def("__repr__", [](const FrameList& f) {
        return "<granmovie.FrameList of " + std::to_string(f.run->frame_count()) + " frames>";
      });

  py::class_<RunFileValue, RunFileHandle>(m, "RunFile",
                                          "A run file written by granmovie run (docs/run-file.md). "
                                          "Missing: FileNotFoundError; damaged: OSError.")
      .def(py::init<const std::filesystem::path&, const std::vector<std::string>&>(), py::arg("path"),
           py::arg("set") = std::vector<std::string>{},
           "Opens a run file; set: overrides of the stored scene's look (\"render.color_by=...\"), as granmovie "
           "render --set.")
      .def_property_readonly("path", [](const RunFileValue& r) { return r.path; })
      .def_property_readonly("scene", [](const RunFileValue& r) { return r.scene; },
                             "The scene as run, parsed from the text the file stores.")
      .def_property_readonly("complete", [](const RunFileValue& r) { return r.reader->complete(); },
                             "False for the .partial file of a stopped or collapsed run.")
      .def_property_readonly("frames", [](const RunFileHandle& r) { return FrameList{r}; })
      .def_property_readonly("frame_times", [](const RunFileValue& r) { return owned(std::vector<double>(r.reader->frame_times())); },
                             "(F,) s")
      .def_property_readonly("profiles", [](const RunFileValue& r) { return profiles_object(r.reader->profiles()); },
                             "gm.Profiles, or None without [profiles]")
      .def_property_readonly("series", [](const RunFileValue& r) { return series_object(r.reader->series(), r.reader->has("series")); },
                             "gm.Series, or None without [series]")
      .def_property_readonly("stats", [](const RunFileValue& r) { return stored_stats_dict(r.reader->stats()); },
                             "The run's counters (/stats; zeros in a run that failed)")
      .def_property_readonly("particles", [](const RunFileValue& r) { return r.reader->particle_count(); })
      .def("has", [](const RunFileValue& r, const std::string& name) { return r.reader->has(name); }, py::arg("name"),
           "Whether the file holds this group or dataset (\"profiles/density\").")
      .def("render", &render_stored, py::arg("frame") = -1, py::arg("set") = std::vector<std::string>{},
           "Stored frame k as granmovie render --frame k draws it (with the frames before it where the look "
           "needs them): uint8 (H, W, 3).")
      .def("__len__", [](const RunFileValue& r) { return r.frame_count(); })
      .def("__repr__", [](const RunFileValue& r) {
        std::ostringstream out;
        out << "<granmovie.RunFile " << py::repr(py::str(r.path.string())).cast<std::string>() << ": "
            << r.reader->particle_count() << " disks, " << r.frame_count() << " frames"
            << (r.reader->complete() ? "" : ", incomplete") << ">";
        return out.str();
      });
}

}  // namespace granmovie::python
