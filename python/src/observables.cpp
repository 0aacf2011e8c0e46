// gm.Profiles, gm.Series and the counters as a dict (observables.hpp).

#include "observables.hpp"

namespace granmovie::python {
namespace {

using ProfilesHandle = std::shared_ptr<sim::Profiles>;
using SeriesHandle = std::shared_ptr<sim::Series>;

// A [rows][columns] vector as a (rows, columns) view; None when empty (a
// dataset the run does not have).
template <class T>
py::object table(const std::vector<T>& v, py::ssize_t columns, py::handle owner) {
  if (v.empty() || columns <= 0) return py::none();
  return shaped(v, {static_cast<py::ssize_t>(v.size()) / columns, columns}, owner);
}

template <class Value, class T>
auto profile_table(std::vector<T> Value::*field) {
  return [field](py::object self) {
    const auto& p = self.cast<const sim::Profiles&>();
    return shaped(p.*field, {p.species, p.bins}, self);
  };
}

// The rough disks' profiles: None for smooth ones.
auto rotational_table(std::vector<double> sim::Profiles::*field) {
  return [field](py::object self) -> py::object {
    const auto& p = self.cast<const sim::Profiles&>();
    if ((p.*field).empty()) return py::none();
    return shaped(p.*field, {p.species, p.bins}, self);
  };
}

}  // namespace

py::object profiles_object(sim::Profiles profiles) {
  if (profiles.bins == 0) return py::none();
  return py::cast(std::make_shared<sim::Profiles>(std::move(profiles)));
}

py::object series_object(sim::Series series, bool present) {
  if (!present) return py::none();
  return py::cast(std::make_shared<sim::Series>(std::move(series)));
}

py::dict stats_dict(const sim::RunStats& s) {
  py::dict d;
  d["events"] = s.events;
  d["collisions"] = s.collisions;
  d["cell_crossings"] = s.cell_crossings;
  d["reservoir_crossings"] = s.reservoir_crossings;
  d["band_kicks"] = s.band_kicks;
  d["stale_events"] = s.stale_events;
  d["overlaps"] = s.overlaps;
  d["tc_elastic"] = s.tc_elastic;
  d["reorigins"] = s.reorigins;
  d["renumberings"] = s.renumberings;
  d["frames"] = s.frames;
  d["profile_samples"] = s.profile_samples;
  d["series_samples"] = s.series_samples;
  d["wall_collisions"] = s.wall_collisions;
  d["wall_checks"] = s.wall_checks;
  d["wall_seconds"] = s.wall_seconds;
  return d;
}

py::dict stored_stats_dict(const sim::RunStats& s) {
  const py::dict all = stats_dict(s);
  py::dict d;
  for (const char* key : {"events", "collisions", "cell_crossings", "reservoir_crossings", "band_kicks", "stale_events",
                          "overlaps", "tc_elastic", "wall_seconds"})
    d[key] = all[key];
  return d;
}

void bind_observables(py::module_& m) {
  py::class_<sim::Profiles, ProfilesHandle>(m, "Profiles",
                                            "Density and temperature profiles over horizontal bins, per species: "
                                            "arrays (species, bins), z (bins,).")
      .def_property_readonly("z", [](py::object self) { return view(self.cast<const sim::Profiles&>().z, self); },
                             "(bins,) bin centres, m")
      .def_property_readonly("density", profile_table(&sim::Profiles::density),
                             "(species, bins) <n_k(bin)> / N_k * bins (1 = uniform)")
      .def_property_readonly("density_error", profile_table(&sim::Profiles::density_error),
                             "(species, bins) standard errors by block averaging")
      .def_property_readonly("temperature", profile_table(&sim::Profiles::temperature),
                             "(species, bins) <m_k |v|^2 / 2> in the bin")
      .def_property_readonly("temperature_error", profile_table(&sim::Profiles::temperature_error))
      .def_property_readonly("rotational_temperature", rotational_table(&sim::Profiles::rotational_temperature),
                             "(species, bins) <I w^2> in the bin with rough disks; None without")
      .def_property_readonly("rotational_temperature_error", rotational_table(&sim::Profiles::rotational_temperature_error),
                             "(species, bins) standard errors with rough disks; None without")
      .def_property_readonly(
          "density_blocks",
          [](py::object self) -> py::object {
            const auto& p = self.cast<const sim::Profiles&>();
            if (p.density_blocks.empty()) return py::none();
            return shaped(p.density_blocks,
                          {static_cast<py::ssize_t>(p.density_blocks.size()) / (p.species * p.bins), p.species, p.bins}, self);
          },
          "(blocks, species, bins) the density of each block, or None")
      .def_readonly("samples", &sim::Profiles::samples)
      .def_readonly("blocks", &sim::Profiles::blocks)
      .def_readonly("species", &sim::Profiles::species)
      .def_readonly("bins", &sim::Profiles::bins)
      .def("__repr__", [](const sim::Profiles& p) {
        return "<granmovie.Profiles of " + std::to_string(p.species) + " species in " + std::to_string(p.bins) +
               " bins, " + std::to_string(p.samples) + " samples>";
      });

  py::class_<sim::Series, SeriesHandle>(m, "Series", "Time series, one row per [series] interval.")
      .def_property_readonly("time", [](py::object self) { return view(self.cast<const sim::Series&>().time, self); }, "(M,) s")
      .def_property_readonly(
          "temperature",
          [](py::object self) {
            const auto& s = self.cast<const sim::Series&>();
            return shaped(s.temperature, {static_cast<py::ssize_t>(s.time.size()), s.species}, self);
          },
          "(M, species) at the sample time")
      .def_property_readonly(
          "rotational_temperature",
          [](py::object self) -> py::object {
            const auto& s = self.cast<const sim::Series&>();
            if (s.rotational_temperature.empty()) return py::none();
            return shaped(s.rotational_temperature, {static_cast<py::ssize_t>(s.time.size()), s.species}, self);
          },
          "(M, species) <I w^2> at the sample time with rough disks; None without")
      .def_property_readonly("collisions", [](py::object self) { return view(self.cast<const sim::Series&>().collisions, self); },
                             "(M,) int64, cumulative since t = 0")
      .def_property_readonly("pressure", [](py::object self) { return view(self.cast<const sim::Series&>().pressure, self); },
                             "(M,) over the interval ending at the sample time")
      .def_property_readonly("wall_collisions", [](py::object self) { return table(self.cast<const sim::Series&>().wall_collisions, 4, self); },
                             "(M, 4) int64 per wall (bottom, top, left, right), cumulative; None without walls")
      .def_property_readonly("wall_work", [](py::object self) { return table(self.cast<const sim::Series&>().wall_work, 4, self); },
                             "(M, 4) change of the disks' kinetic energy at each wall; None without walls")
      .def_property_readonly(
          "potential_energy",
          [](py::object self) -> py::object {
            const auto& s = self.cast<const sim::Series&>();
            if (s.potential_energy.empty()) return py::none();
            return view(s.potential_energy, self);
          },
          "(M,) with gravity; None without")
      .def_readonly("species", &sim::Series::species)
      .def("__len__", [](const sim::Series& s) { return s.time.size(); })
      .def("__repr__", [](const sim::Series& s) {
        return "<granmovie.Series of " + std::to_string(s.time.size()) + " rows, " + std::to_string(s.species) +
               " species>";
      });
}

}  // namespace granmovie::python
