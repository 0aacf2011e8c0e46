// gm.Frame: the plain value that crosses from a simulation or a run file to
// the renderer (granmovie/frame.hpp), its arrays NumPy views of its own
// vectors (bindings.hpp).

#include <sstream>

#include "bindings.hpp"

namespace granmovie::python {
namespace {

// Columns of an (N, 2) float64 array.
std::vector<std::array<double, 2>> pairs(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                                         const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 2) throw py::value_error(std::string(name) + ": expected an (N, 2) array");
  std::vector<std::array<double, 2>> out(static_cast<std::size_t>(a.shape(0)));
  const auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out[static_cast<std::size_t>(i)] = {r(i, 0), r(i, 1)};
  return out;
}

template <class T>
std::vector<T> values(const py::array_t<T, py::array::c_style | py::array::forcecast>& a, const char* name) {
  if (a.ndim() != 1) throw py::value_error(std::string(name) + ": expected a one-dimensional array");
  return {a.data(), a.data() + a.size()};
}

FrameHandle make_frame(double time, std::array<double, 2> box,
                       const py::array_t<double, py::array::c_style | py::array::forcecast>& position,
                       const py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>& species,
                       const py::array_t<double, py::array::c_style | py::array::forcecast>& species_radius,
                       const std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>>& velocity,
                       const std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>>& species_mass,
                       const std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>>& reservoir_z,
                       SceneHandle scene) {
  auto v = std::make_shared<FrameValue>();
  Frame& f = v->frame;
  f.time = time;
  f.box = box;
  f.position = pairs(position, "position");
  f.species = values(species, "species");
  f.species_radius = values(species_radius, "species_radius");
  if (velocity) f.velocity = pairs(*velocity, "velocity");
  if (species_mass) f.species_mass = values(*species_mass, "species_mass");
  if (reservoir_z) f.reservoir_z = values(*reservoir_z, "reservoir_z");
  if (f.species.size() != f.position.size())
    throw py::value_error("species: " + std::to_string(f.species.size()) + " values for " +
                          std::to_string(f.position.size()) + " positions");
  if (!f.velocity.empty() && f.velocity.size() != f.position.size())
    throw py::value_error("velocity: " + std::to_string(f.velocity.size()) + " rows for " +
                          std::to_string(f.position.size()) + " positions");
  if (!f.species_mass.empty() && f.species_mass.size() != f.species_radius.size())
    throw py::value_error("species_mass: one value per species (" + std::to_string(f.species_radius.size()) + ")");
  for (std::size_t i = 0; i < f.species.size(); ++i)
    if (f.species[i] < 0 || static_cast<std::size_t>(f.species[i]) >= f.species_radius.size())
      throw py::value_error("species[" + std::to_string(i) + "] = " + std::to_string(f.species[i]) +
                            ": expected an index into species_radius (0 to " +
                            std::to_string(static_cast<long long>(f.species_radius.size()) - 1) + ")");
  if (!(box[0] > 0) || !(box[1] > 0)) throw py::value_error("box: expected a positive width and height (m)");
  if (scene) f.walls = scene->file.physics.frame_walls(time);
  v->scene = std::move(scene);
  return v;
}

}  // namespace

py::object frame_object(Frame frame, SceneHandle scene) {
  return py::cast(std::make_shared<FrameValue>(FrameValue{std::move(frame), std::move(scene)}));
}

void bind_frames(py::module_& m) {
  py::class_<FrameValue, FrameHandle>(m, "Frame",
                                      "The disks at one simulated time: from Simulation.frame(), RunFile.frames[k], "
                                      "or made from arrays. Its arrays are read-only views; np.array(a) copies.")
      .def(py::init(&make_frame), py::arg("time"), py::arg("box"), py::arg("position"), py::arg("species"),
           py::arg("species_radius"), py::kw_only(), py::arg("velocity") = py::none(),
           py::arg("species_mass") = py::none(), py::arg("reservoir_z") = py::none(), py::arg("scene") = nullptr,
           "A frame from arrays: position (N, 2) m, species (N,) indices into species_radius (m); "
           "the walls, if any, are the scene's at that time.")
      .def_property_readonly("time", [](const FrameValue& v) { return v.frame.time; }, "s, simulated")
      .def_property_readonly("box", [](const FrameValue& v) { return v.frame.box; }, "(width, height) in m")
      .def_property_readonly("position", [](py::object self) { return view(self.cast<const FrameValue&>().frame.position, self); },
                             "(N, 2) float64, m: x, z in [0, width) x [0, height)")
      .def_property_readonly("velocity", [](py::object self) { return view(self.cast<const FrameValue&>().frame.velocity, self); },
                             "(N, 2) float64, m/s ((0, 2) when the frame has none)")
      .def_property_readonly(
          "angular_velocity",
          [](py::object self) -> py::object {
            const auto& f = self.cast<const FrameValue&>().frame;
            if (f.angular_velocity.empty()) return py::none();
            return view(f.angular_velocity, self);
          },
          "(N,) float64, rad/s counter-clockwise: rough disks' spins; None for smooth disks")
      .def_property_readonly(
          "orientation",
          [](py::object self) -> py::object {
            const auto& f = self.cast<const FrameValue&>().frame;
            if (f.orientation.empty()) return py::none();
            return view(f.orientation, self);
          },
          "(N,) float64, rad in [0, 2 pi): rough disks' orientations; None for smooth disks")
      .def_property_readonly("species", [](py::object self) { return view(self.cast<const FrameValue&>().frame.species, self); },
                             "(N,) int32: each disk's species, an index into species_radius")
      .def_property_readonly(
          "radius",
          [](const FrameValue& v) {
            std::vector<double> r(v.frame.size());
            for (std::size_t i = 0; i < r.size(); ++i) r[i] = v.frame.radius(i);
            return owned(std::move(r));
          },
          "(N,) float64, m: each disk's radius")
      .def_property_readonly("species_radius", [](py::object self) { return view(self.cast<const FrameValue&>().frame.species_radius, self); },
                             "(S,) float64, m")
      .def_property_readonly("species_mass", [](py::object self) { return view(self.cast<const FrameValue&>().frame.species_mass, self); },
                             "(S,) float64, mass units ((0,) when the frame has none)")
      .def_property_readonly("reservoir_z", [](py::object self) { return view(self.cast<const FrameValue&>().frame.reservoir_z, self); },
                             "(R,) float64, m: heights of the heat-reservoir lines")
      .def_property_readonly(
          "walls",
          [](const FrameValue& v) {
            py::list out;
            static const char* const sides[] = {"bottom", "top", "left", "right"};
            for (std::size_t k = 0; k < v.frame.walls.size() && k < 4; ++k) {
              const auto& w = v.frame.walls[k];
              if (!w.present) continue;
              py::dict d;
              d["side"] = sides[k];
              d["offset"] = w.offset;
              d["thermal"] = w.thermal;
              d["moving"] = w.moving;
              out.append(d);
            }
            return out;
          },
          "The walls present at this time: dicts of side, offset (m, inward), thermal, moving ([] for a periodic box).")
      .def_property_readonly("scene", [](const FrameValue& v) { return v.scene; },
                             "The scene the frame belongs to (its look for pictures), or None.")
      .def("__len__", [](const FrameValue& v) { return v.frame.size(); })
      .def("__repr__", [](const FrameValue& v) {
        std::ostringstream out;
        out << "<granmovie.Frame t = " << v.frame.time << " s, " << v.frame.size() << " disks>";
        return out.str();
      });
}

}  // namespace granmovie::python
