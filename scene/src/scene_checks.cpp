// What the whole scene must satisfy once every table is read: the disks fit
// the box, its numbers are representable, and what it records is within limits.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "scene_tables.hpp"

namespace granmovie::scene {

using sim::Scene;

// Disks must fit: with the minimum-image convention a pair interacts through
// one image only, which needs every box side >= 2 (a_i + a_j) = 4 a_max.
void check_fit(TableReader& top, const Scene& scene) {
  const double need = 4.0 * scene.largest_radius();
  for (auto [name, side] : {std::pair{"width", scene.width}, std::pair{"height", scene.height}})
    if (side < need) {
      top.fail_at(top.table("box")->get(name), std::string("box.") + name,
                  "expected at least 4 x the largest radius = " + format_number(need) + " m (disks larger than the box), got " +
                      format_number(side));
    }
  if (scene.area_fraction() >= 0.9069)
    top.fail_at(top.node("species"), "species",
                "the disks cover " + format_number(scene.area_fraction()) +
                    " of the box, above the close-packing limit 0.9069");
}

// Numbers the engine must be able to represent: positions resolve a disk
// (a radius at least 1e-10 of the box, a million rounding steps of a
// position), masses and thermal speeds sqrt(2 T / m) well inside double
// range, so that energies and squared speeds never overflow.
void check_representable(TableReader& top, const Scene& scene) {
  const toml::array* species = top.node("species")->as_array();
  const double side = std::max(scene.width, scene.height);
  // The hottest temperature a disk can get, and the key that sets it.
  double hottest = scene.initial_temperature;
  std::string hottest_table = "initial";
  const toml::node* hottest_node = nullptr;
  if (const toml::table* initial = top.table("initial")) hottest_node = initial->get("temperature");
  const toml::array* reservoirs = top.node("reservoir") ? top.node("reservoir")->as_array() : nullptr;
  for (std::size_t j = 0; j < scene.reservoirs.size(); ++j)
    if (scene.reservoirs[j].temperature > hottest) {
      hottest = scene.reservoirs[j].temperature;
      hottest_table = "reservoir[" + std::to_string(j) + "]";
      hottest_node = reservoirs->get(j)->as_table()->get("temperature");
    }
  // Thermal walls, their temperature from their own table or from [walls].
  const toml::table* walls = top.node("walls") ? top.node("walls")->as_table() : nullptr;
  static constexpr const char* side_names[] = {"bottom", "top", "left", "right"};
  for (std::size_t k = 0; k < sim::wall_sides; ++k)
    if (scene.walls[k] && scene.walls[k]->thermal() && *scene.walls[k]->temperature > hottest) {
      hottest = *scene.walls[k]->temperature;
      const toml::table* own = walls->get(side_names[k]) ? walls->get(side_names[k])->as_table() : nullptr;
      const bool from_own = own && own->get("temperature");
      hottest_table = from_own ? std::string("walls.") + side_names[k] : "walls";
      hottest_node = from_own ? own->get("temperature") : walls->get("temperature");
    }
  // Gravity and moving walls: the speeds they give stay representable (a
  // fall through the box, sqrt(2 |g| side); a wall's A 2 pi f), and a wall's
  // phase 2 pi f t keeps its precision to the end of the run (f t at most
  // 1e12 cycles: 1e-4 rad at double precision).
  const double g = std::hypot(scene.gravity[0], scene.gravity[1]);
  if (!(2 * g * side <= 1e200))
    fail(top.table("gravity")->get("acceleration")->source(), top.source(), "gravity.acceleration",
         "|g| = " + format_number(g) + " m/s^2 makes a disk falling through the box move at sqrt(2 |g| side) = " +
             format_number(std::sqrt(2 * g * side)) + " m/s, beyond what double precision can track (1e100 m/s)");
  for (std::size_t k = 0; k < sim::wall_sides; ++k) {
    if (!scene.walls[k] || !scene.walls[k]->moving()) continue;
    const auto& w = *scene.walls[k];
    const toml::table* own = walls->get(side_names[k]) ? walls->get(side_names[k])->as_table() : nullptr;
    const bool from_own = own && own->get("frequency");
    const toml::node* node = from_own ? own->get("frequency") : walls->get("frequency");
    const std::string key = (from_own ? std::string("walls.") + side_names[k] : std::string("walls")) + ".frequency";
    const double cycles = w.frequency * scene.end_time();
    if (!(cycles <= 1e12) || !(w.amplitude * 2 * std::numbers::pi * w.frequency <= 1e100))
      fail(node->source(), top.source(), key,
           format_number(w.frequency) + " Hz makes " + format_number(cycles) + " cycles by the end of the run (" +
               format_number(scene.end_time()) + " s) and a wall speed of " +
               format_number(w.amplitude * 2 * std::numbers::pi * w.frequency) +
               " m/s: expected at most 1e12 cycles (the phase 2 pi f t keeps 1e-4 rad) and 1e100 m/s");
  }
  for (std::size_t k = 0; k < scene.species.size(); ++k) {
    const auto& sp = scene.species[k];
    TableReader r(*species->get(k)->as_table(), "species[" + std::to_string(k) + "]", top.source());
    if (sp.radius < 1e-10 * side)
      r.fail_at(r.node("radius"), "radius",
                "expected at least 1e-10 of the box side (" + format_number(1e-10 * side) + " m), got " +
                    format_number(sp.radius) + ": positions in the box cannot resolve a smaller disk");
    const double m = scene.species_mass(k);
    if (!(m >= 1e-100 && m <= 1e100))
      r.fail_at(r.node(sp.mass ? "mass" : "radius"), sp.mass ? "mass" : "radius",
                "the mass of this species is " + format_number(m) +
                    (sp.mass ? "" : " ((radius / smallest radius)^mass_exponent)") +
                    ", outside [1e-100, 1e100] mass units: choose units in which masses are closer to 1");
    const double v2 = 2 * hottest / m;
    if (!(v2 <= 1e200))
      fail(hottest_node ? hottest_node->source() : top.table("initial") ? top.table("initial")->source() : species->source(),
           top.source(), hottest_table + ".temperature",
           format_number(hottest) + " makes species " + sp.name + " (mass " + format_number(m) +
               ") move at sqrt(2 T / m) = " + format_number(std::sqrt(v2)) +
               " m/s, beyond what double precision can track (1e100 m/s): choose units in which temperatures / "
               "masses are closer to 1");
  }
}

// What a run may ask for: frames, samples and their bytes against the run's
// length, under limits that [limits] (or --set limits.KEY=N) can raise.
void check_limits(TableReader& top, const Scene& scene, const std::string& source) {
  double max_frames = 1e5, max_frame_bytes = 1e11, max_profile_samples = 1e7, max_series_samples = 1e6;
  const toml::table* t = top.table("limits");
  std::optional<TableReader> r;
  if (t) {
    r.emplace(*t, "limits", source);
    const auto positive_count = [](double v) { return v >= 1; };
    max_frames = r->number_or("frames", max_frames, "a count of at least 1", positive_count);
    max_frame_bytes = r->number_or("frame_bytes", max_frame_bytes, "a number of bytes of at least 1", positive_count);
    max_profile_samples = r->number_or("profile_samples", max_profile_samples, "a count of at least 1", positive_count);
    max_series_samples = r->number_or("series_samples", max_series_samples, "a count of at least 1", positive_count);
    r->finish({"frames", "frame_bytes", "profile_samples", "series_samples"});
  }
  const auto count_of = [&](double interval) { return std::floor(scene.duration / interval + 1e-9) + 1; };
  const auto refuse = [&](const char* table, const std::string& what, const char* limit, double value) {
    const toml::table* owner = top.table(table);
    TableReader reader(*owner, table, source);
    reader.fail_at(reader.node("interval"), "interval",
                   what + ", above limits." + limit + " = " + format_number(value) + "; if this is meant, raise it with --set limits." +
                       limit + "=N");
  };
  const double n = static_cast<double>(scene.particle_count());
  if (scene.frame_interval) {
    const double frames = count_of(*scene.frame_interval);
    const double bytes = frames * n * 32;  // a position and a velocity per disk
    const std::string what = format_number(*scene.frame_interval) + " s over a recording of " +
                             format_number(scene.duration) + " s makes " + format_number(frames) + " frames of " +
                             format_number(n) + " disks (" + format_number(bytes / 1e9) + " GB in the run file)";
    if (frames > max_frames) refuse("frames", what, "frames", max_frames);
    if (bytes > max_frame_bytes) refuse("frames", what, "frame_bytes", max_frame_bytes);
  }
  if (scene.profiles) {
    const double samples = count_of(scene.profiles->interval);
    if (samples > max_profile_samples)
      refuse("profiles",
             format_number(scene.profiles->interval) + " s over " + format_number(scene.duration) + " s makes " +
                 format_number(samples) + " samples, each visiting all " + format_number(n) + " disks",
             "profile_samples", max_profile_samples);
  }
  if (scene.series_interval) {
    const double samples = count_of(*scene.series_interval);
    if (samples > max_series_samples)
      refuse("series",
             format_number(*scene.series_interval) + " s over " + format_number(scene.duration) + " s makes " +
                 format_number(samples) + " samples, kept in memory until the end",
             "series_samples", max_series_samples);
  }
}

}  // namespace granmovie::scene
