// gm.Scene: a scene file loaded and validated by the scene library, as
// `granmovie run` loads it (--set overrides, --quality).

#include <cmath>
#include <sstream>

#include "bindings.hpp"
#include "errors.hpp"
#include "granmovie/io/run_reader.hpp"
#include "scene_times.hpp"

namespace granmovie::python {

std::shared_ptr<SceneValue> SceneValue::with(const std::vector<std::string>& more) const {
  auto next = std::make_shared<SceneValue>(*this);
  next->overrides.insert(next->overrides.end(), more.begin(), more.end());
  next->file = path ? scene::load_scene_file(*path, next->overrides, quality)
                    : scene::parse_scene(file.text, file.source, more);

  return next;
}

std::vector<double> frame_times(const sim::Scene& s) {
  std::vector<double> times;
  if (!s.frame_interval) return times;
  const double end = s.end_time();
  for (std::int64_t k = 0;; ++k) {
    const double t = s.warmup + static_cast<double>(k) * *s.frame_interval;
    if (!(t <= end * (1 + 1e-12))) break;
    times.push_back(std::min(t, end));
  }
  return times;
}

double snapped_to_frame(const sim::Scene& s, double time) {
  if (!s.frame_interval || !std::isfinite(time)) return time;
  const double k = std::round((time - s.warmup) / *s.frame_interval);
  if (k < 0) return time;
  const double t = std::min(s.warmup + k * *s.frame_interval, s.end_time());
  return std::abs(t - time) <= 1e-9 * std::max(1.0, std::abs(time)) ? t : time;
}

namespace {

scene::Quality quality_of(const std::string& name) {
  const auto q = scene::parse_quality(name);
  if (!q) throw py::value_error("quality \"" + name + "\": expected \"draft\", \"standard\" or \"paper\"");
  return *q;
}

py::list species_list(const scene::SceneFile& f) {
  py::list out;
  const auto& s = f.physics;
  for (std::size_t k = 0; k < s.species.size(); ++k) {
    py::dict d;
    d["name"] = s.species[k].name;
    d["radius"] = s.species[k].radius;
    d["mass"] = s.species_mass(k);
    d["count"] = s.species[k].count;
    out.append(d);
  }
  return out;
}

}  // namespace

void bind_scenes(py::module_& m) {
  // A run file as `[initial] state`: the reader lives in io, above scene.
  scene::set_run_state_reader(io::read_run_state);

  py::class_<SceneValue, SceneHandle>(m, "Scene",
                                      "A scene file (TOML, docs/scene-format.md), every key validated. "
                                      "Scene.load(path, set=[...]) or Scene.parse(text).")
      .def_static(
          "load",
          [](const std::filesystem::path& path, const std::vector<std::string>& set, const std::string& quality) {
            require_file(path, "scene file");
            auto v = std::make_shared<SceneValue>();
            v->path = path;
            v->overrides = set;
            v->quality = quality_of(quality);
            v->file = scene::load_scene_file(path, set, v->quality);
            return v;
          },
          py::arg("path"), py::arg("set") = std::vector<std::string>{}, py::arg("quality") = "paper",
          "Reads and validates a scene file; set: overrides \"table.key=value\" as granmovie run --set; "
          "quality: \"paper\" (as written), \"standard\" or \"draft\" as granmovie run --quality.")
      .def_static(
          "parse",
          [](const std::string& text, const std::vector<std::string>& set, const std::string& source) {
            auto v = std::make_shared<SceneValue>();
            v->overrides = set;
            v->file = scene::parse_scene(text, source, set);
            return v;
          },
          py::arg("text"), py::arg("set") = std::vector<std::string>{}, py::arg("source") = "<text>",
          "Parses scene text (TOML); source names it in messages. A state file it names is not read.")
      .def("with_set", &SceneValue::with, py::arg("set"),
           "This scene with more overrides (\"table.key=value\"), validated like the file.")
      .def_property_readonly("text", [](const SceneValue& v) { return v.file.text; },
                             "The scene as run (TOML, overrides applied): what a run file stores.")
      .def_property_readonly("title", [](const SceneValue& v) { return v.file.title; })
      .def_property_readonly("source", [](const SceneValue& v) { return v.file.source; },
                             "Where the scene came from (a path, or the name given to parse).")
      .def_property_readonly("box", [](const SceneValue& v) { return std::array{v.file.physics.width, v.file.physics.height}; },
                             "(width, height) in m.")
      .def_property_readonly("particles", [](const SceneValue& v) { return v.file.physics.particle_count(); },
                             "The number of disks.")
      .def_property_readonly("species", [](const SceneValue& v) { return species_list(v.file); },
                             "Per species a dict: name, radius (m), mass, count.")
      .def_property_readonly("restitution", [](const SceneValue& v) { return v.file.physics.restitution; })
      .def_property_readonly("seed", [](const SceneValue& v) { return v.file.physics.seed; })
      .def_property_readonly("warmup", [](const SceneValue& v) { return v.file.physics.warmup; }, "s")
      .def_property_readonly("duration", [](const SceneValue& v) { return v.file.physics.duration; }, "s")
      .def_property_readonly("end_time", [](const SceneValue& v) { return v.file.physics.end_time(); },
                             "warmup + duration (s): where Simulation.run() stops.")
      .def_property_readonly("frame_interval", [](const SceneValue& v) { return v.file.physics.frame_interval; },
                             "s between frames, or None without [frames].")
      .def_property_readonly("frame_times", [](const SceneValue& v) { return owned(frame_times(v.file.physics)); },
                             "The times (s) of the frames granmovie run stores, as NumPy array.")
      .def("__repr__", [](const SceneValue& v) {
        std::ostringstream out;
        out << "<granmovie.Scene " << py::repr(py::str(v.file.source)).cast<std::string>() << ": "
            << v.file.physics.particle_count() << " disks, " << v.file.physics.width << " x " << v.file.physics.height
            << " m, until t = " << v.file.physics.end_time() << " s>";
        return out.str();
      });
}

}  // namespace granmovie::python
