// Initial states: [initial] (seed, temperature, or a given state from a CSV
// file or a run file's frame) and [[species]] region.
//
// A given state is read when the scene is loaded from its file (the state's
// path is relative to the scene file's folder); the species' counts are taken
// from it (a given count must match) and written into the scene text that run
// files store, so that text reads back on its own, without the state. Each
// row is checked here: its format, its species, finite numbers, the disk
// inside the box and its walls, and no two disks overlapping.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>

#include "granmovie/sim/radius_distribution.hpp"
#include "scene_tables.hpp"

namespace granmovie::scene {
namespace {

using sim::Scene;
using sim::WallSide;

RunStateReader& run_state_reader() {
  static RunStateReader reader;
  return reader;
}

// Where a disk may be at t = 0 along one axis, for its centre at radius a:
// [lo, hi) on a periodic side, [lo + a, hi - a] between walls (at their
// offsets at t = 0).
struct Span {
  double lo, hi;
  bool periodic;
  bool holds(double x, double a) const { return periodic ? x >= lo && x < hi : x - a >= lo && x + a <= hi; }
  std::string text(double a) const {
    std::string out = "[";
    if (periodic) return out.append("0, ").append(format_number(hi)).append(") m");
    return out.append(format_number(lo + a)).append(", ").append(format_number(hi - a)).append("] m (inside the walls)");
  }
};

Span span_of(const Scene& scene, bool x_axis) {
  const double side = x_axis ? scene.width : scene.height;
  const auto low = x_axis ? WallSide::Left : WallSide::Bottom, high = x_axis ? WallSide::Right : WallSide::Top;
  if ((x_axis ? scene.boundary_x : scene.boundary_z) == sim::Boundary::Periodic) return {0, side, true};
  return {scene.walls[static_cast<std::size_t>(low)]->offset(0), side - scene.walls[static_cast<std::size_t>(high)]->offset(0),
          false};
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// A CSV state: the header x,z,vx,vz,species, then one row per disk.
StoredState read_csv_state(const std::filesystem::path& path, const std::function<void(std::size_t, const std::string&)>& refuse) {
  std::ifstream in(path, std::ios::binary);
  if (!in) refuse(0, "cannot open the state file");
  StoredState out;
  std::map<std::string, std::int32_t, std::less<>> index;
  std::string line;
  std::size_t line_number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string_view text = trimmed(line);
    if (text.empty()) continue;
    std::array<std::string_view, 5> field;
    std::size_t n = 0, start = 0;
    for (;;) {
      const auto comma = text.find(',', start);
      if (n < field.size()) field[n] = trimmed(text.substr(start, comma == std::string_view::npos ? comma : comma - start));
      ++n;
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (!header) {
      if (n != 5 || field[0] != "x" || field[1] != "z" || field[2] != "vx" || field[3] != "vz" || field[4] != "species")
        refuse(line_number, "expected the header x,z,vx,vz,species, got \"" + std::string(text.substr(0, 80)) + "\"");
      header = true;
      continue;
    }
    const std::size_t row = out.state.position.size() + 1;
    if (n != 5)
      refuse(line_number, "row " + std::to_string(row) + ": expected 5 fields (x,z,vx,vz,species), got " + std::to_string(n));
    std::array<double, 4> v{};
    static constexpr std::array<const char*, 4> names{"x", "z", "vx", "vz"};
    for (std::size_t k = 0; k < 4; ++k) {
      const auto f = field[k];
      const auto [end, error] = std::from_chars(f.data(), f.data() + f.size(), v[k]);
      if (error != std::errc{} || end != f.data() + f.size() || f.empty())
        refuse(line_number, "row " + std::to_string(row) + ": " + names[k] + ": expected a number, got \"" + std::string(f) + "\"");
    }
    if (field[4].empty()) refuse(line_number, "row " + std::to_string(row) + ": species: expected a species name, got nothing");
    auto it = index.find(field[4]);
    if (it == index.end()) {
      it = index.emplace(std::string(field[4]), static_cast<std::int32_t>(out.species_names.size())).first;
      out.species_names.emplace_back(field[4]);
    }
    out.state.position.push_back({v[0], v[1]});
    out.state.velocity.push_back({v[2], v[3]});
    out.state.species.push_back(it->second);
    out.line.push_back(line_number);
    if (out.state.position.size() >= (std::size_t{1} << 31)) refuse(line_number, "more than 2^31 rows");
  }
  if (in.bad()) refuse(0, "cannot read the state file");
  if (!header) refuse(0, "empty: expected the header x,z,vx,vz,species and one row per disk");
  return out;
}

// The first pair of disks (i, j) that overlap by more than rounding, over
// cells of the largest diameter sorted by cell (memory O(N), whatever the
// box's size), with the minimum image along periodic sides.
std::optional<std::pair<std::size_t, std::size_t>> first_overlap(const sim::GivenState& g, const Scene& scene) {
  const std::size_t n = g.position.size();
  const double cell = 2 * scene.largest_radius();
  const auto cells_along = [&](double side) { return std::max<std::int64_t>(1, static_cast<std::int64_t>(side / cell)); };
  const std::int64_t nx = cells_along(scene.width), nz = cells_along(scene.height);
  const bool wrap_x = scene.boundary_x == sim::Boundary::Periodic, wrap_z = scene.boundary_z == sim::Boundary::Periodic;
  const auto cell_of = [&](double v, double side, std::int64_t count) {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(v / side * static_cast<double>(count)), 0, count - 1);
  };
  std::vector<std::pair<std::int64_t, std::size_t>> keyed(n);  // (cell, disk), sorted by cell
  for (std::size_t i = 0; i < n; ++i)
    keyed[i] = {cell_of(g.position[i][1], scene.height, nz) * nx + cell_of(g.position[i][0], scene.width, nx), i};
  std::sort(keyed.begin(), keyed.end());
  const auto radius = [&](std::size_t i) { return scene.species[static_cast<std::size_t>(g.species[i])].radius; };
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t cx = cell_of(g.position[i][0], scene.width, nx), cz = cell_of(g.position[i][1], scene.height, nz);
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        std::int64_t x = cx + dx, z = cz + dz;
        if (x < 0 || x >= nx) {
          if (!wrap_x) continue;
          x = (x + nx) % nx;
        }
        if (z < 0 || z >= nz) {
          if (!wrap_z) continue;
          z = (z + nz) % nz;
        }
        const std::int64_t key = z * nx + x;
        for (auto it = std::lower_bound(keyed.begin(), keyed.end(), std::pair{key, std::size_t{0}});
             it != keyed.end() && it->first == key; ++it) {
          const std::size_t j = it->second;
          if (j <= i) continue;
          double ex = g.position[j][0] - g.position[i][0], ez = g.position[j][1] - g.position[i][1];
          if (wrap_x) ex -= scene.width * std::round(ex / scene.width);
          if (wrap_z) ez -= scene.height * std::round(ez / scene.height);
          const double contact = radius(i) + radius(j);
          // Touching is allowed, and so is an overlap of rounding (a frame of a run).
          if (std::hypot(ex, ez) < contact * (1 - 1e-9)) return std::pair{i, j};
        }
      }
  }
  return std::nullopt;
}

bool is_hdf5(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, sizeof magic);
  return in.gcount() == 8 && std::string_view(magic, 8) == std::string_view("\x89HDF\r\n\x1a\n", 8);
}

}  // namespace

void set_run_state_reader(RunStateReader reader) { run_state_reader() = std::move(reader); }

bool state_named(const toml::table& root) {
  const toml::table* initial = root.get("initial") ? root.get("initial")->as_table() : nullptr;
  return initial && initial->get("state");
}

void read_region(TableReader& r, const Scene& scene, sim::SpeciesSpec& s, bool state_given) {
  const std::string expected = "[x0, z0, x1, z1] (m), inside the box with x0 < x1 and z0 < z1";
  const auto v = read_numbers(r, "region", 4, expected);
  if (!v) return;
  if (state_given)
    r.fail_at(r.node("region"), "region", "[initial] state gives every disk's position: expected no region");
  const double x0 = (*v)[0], z0 = (*v)[1], x1 = (*v)[2], z1 = (*v)[3];
  std::string got = "[";
  for (std::size_t k = 0; k < 4; ++k) got += (k ? ", " : "") + format_number((*v)[k]);
  got += "]";
  if (!(x0 < x1 && z0 < z1)) r.fail_at(r.node("region"), "region", "expected " + expected + ", got " + got + " (empty or inverted)");
  // Inside the box, and clear of the walls wherever they are at t = 0.
  const Span sx = span_of(scene, true), sz = span_of(scene, false);
  const double bx0 = sx.periodic ? 0 : sx.lo, bx1 = sx.periodic ? scene.width : sx.hi;
  const double bz0 = sz.periodic ? 0 : sz.lo, bz1 = sz.periodic ? scene.height : sz.hi;
  if (x0 < bx0 || x1 > bx1 || z0 < bz0 || z1 > bz1)
    r.fail_at(r.node("region"), "region",
              "expected " + expected + ", got " + got + ": outside the box and its walls at t = 0, [" + format_number(bx0) +
                  ", " + format_number(bz0) + ", " + format_number(bx1) + ", " + format_number(bz1) + "]");
  // Room for the disks: one disk across (the largest a spread can draw), and
  // below close packing (the disks' mean area).
  const sim::RadiusLaw law = sim::radius_law(s);
  const double a = law.hi;
  if (x1 - x0 < 2 * a || z1 - z0 < 2 * a)
    r.fail_at(r.node("region"), "region", got + " is narrower than one disk of this species (diameter " + format_number(2 * a) + " m)");
  const double covered = s.has_spread() ? static_cast<double>(s.count) * std::numbers::pi * law.mean_square()
                                        : static_cast<double>(s.count) * std::numbers::pi * a * a;
  const double fraction = covered / ((x1 - x0) * (z1 - z0));
  if (fraction >= 0.9069)
    r.fail_at(r.node("region"), "region",
              std::to_string(s.count) + " disks of radius " + format_number(a) + " m would cover " + format_number(fraction) + " of " +
                  got + ", above the close-packing limit 0.9069");
  s.region = std::array<double, 4>{x0, z0, x1, z1};
}

void read_initial(TableReader& top, toml::table& root, Scene& scene, const std::string& source,
                  const std::optional<std::filesystem::path>& folder) {
  const toml::table* t = top.table("initial");
  if (!t) return;
  TableReader r(*t, "initial", source);
  scene.seed = static_cast<std::uint64_t>(r.integer("seed", "a non-negative integer", [](std::int64_t v) { return v >= 0; }).value_or(1));
  const auto state = r.string("state", "a file name (CSV x,z,vx,vz,species, or a run file), relative to the scene file");
  const auto frame = r.integer("state_frame", "a frame index from 0", [](std::int64_t v) { return v >= 0; });
  if (frame && !state) r.fail_at(r.node("state_frame"), "state_frame", "expected a state (a run file) to take the frame from");
  if (state && r.node("temperature"))
    r.fail_at(r.node("temperature"), "temperature", "the state gives every disk's velocity: expected no temperature");
  scene.initial_temperature = r.number_or("temperature", 1.0, "a positive temperature", positive);
  read_initial_spin(r, scene);
  r.finish({"seed", "temperature", "state", "state_frame", "rotational_temperature"});
  if (!state || !folder) return;  // a text alone has no folder: its counts are given, its state not read

  const std::filesystem::path path = *folder / *state;
  const toml::node* state_node = r.node("state");
  const auto refuse = [&](const std::string& at, const std::string& message) {
    fail(state_node->source(), source, "initial.state", at + ": " + message);
  };
  StoredState stored;
  std::error_code error;
  if (state->empty() || !std::filesystem::exists(path, error)) refuse(path.string(), "no such file");
  // A device or a pipe (/dev/zero) would be read without end.
  if (!std::filesystem::is_regular_file(path, error))
    refuse(path.string(), "not a regular file (a folder, a device or a pipe): expected a CSV file or a run file");
  if (is_hdf5(path)) {
    if (!run_state_reader()) refuse(path.string(), "a run file, which this program cannot read states from");
    try {
      stored = run_state_reader()(path, frame);
    } catch (const std::exception& e) {
      fail(state_node->source(), source, "initial.state", e.what());  // the reader's message names the file
    }
  } else {
    if (frame) r.fail_at(r.node("state_frame"), "state_frame", "expected a run file as the state, got a CSV file");
    stored = read_csv_state(path, [&](std::size_t line, const std::string& message) {
      refuse(path.string() + (line ? ":" + std::to_string(line) : ""), message);
    });
  }
  if (stored.state.velocity.size() != stored.state.position.size() ||
      stored.state.species.size() != stored.state.position.size())
    refuse(path.string(), "positions, velocities and species of different lengths");
  const auto where_row = [&](std::size_t i) {
    return i < stored.line.size() ? path.string() + ":" + std::to_string(stored.line[i]) + ": row " + std::to_string(i + 1)
                                  : path.string() + ": disk " + std::to_string(i);
  };
  // Species by name, into this scene's list.
  std::vector<std::int32_t> to_scene(stored.species_names.size(), -1);
  for (std::size_t k = 0; k < stored.species_names.size(); ++k)
    for (std::size_t j = 0; j < scene.species.size(); ++j)
      if (scene.species[j].name == stored.species_names[k]) to_scene[k] = static_cast<std::int32_t>(j);
  std::vector<std::int64_t> counts(scene.species.size(), 0);
  sim::GivenState& given = stored.state;
  const Span sx = span_of(scene, true), sz = span_of(scene, false);
  for (std::size_t i = 0; i < given.position.size(); ++i) {
    const auto k = static_cast<std::size_t>(given.species[i]);
    if (k >= to_scene.size() || to_scene[k] < 0) {
      std::string known;
      for (const auto& sp : scene.species) known += (known.empty() ? "" : ", ") + sp.name;
      refuse(where_row(i), "species \"" + (k < stored.species_names.size() ? stored.species_names[k] : "?") +
                               "\" is not one of the scene's (" + known + ")");
    }
    given.species[i] = to_scene[k];
    const double a = scene.species[static_cast<std::size_t>(to_scene[k])].radius;
    const auto& p = given.position[i];
    const auto& v = given.velocity[i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(v[0]) || !std::isfinite(v[1]))
      refuse(where_row(i), "expected finite numbers, got x = " + format_number(p[0]) + ", z = " + format_number(p[1]) +
                               ", vx = " + format_number(v[0]) + ", vz = " + format_number(v[1]));
    if (i < given.angular_velocity.size() &&
        (!std::isfinite(given.angular_velocity[i]) || i >= given.orientation.size() || !std::isfinite(given.orientation[i])))
      refuse(where_row(i), "a spin (angular velocity, orientation) that is not finite");
    if (std::hypot(v[0], v[1]) > 1e100)
      refuse(where_row(i), "a speed of " + format_number(std::hypot(v[0], v[1])) +
                               " m/s, beyond what double precision can track (1e100 m/s)");
    if (!sx.holds(p[0], a)) refuse(where_row(i), "x = " + format_number(p[0]) + " is outside " + sx.text(a));
    if (!sz.holds(p[1], a)) refuse(where_row(i), "z = " + format_number(p[1]) + " is outside " + sz.text(a));
    ++counts[static_cast<std::size_t>(to_scene[k])];
  }
  if (given.position.empty()) refuse(path.string(), "no disks: expected one row per disk");
  if (const auto pair = first_overlap(given, scene)) {
    const auto [i, j] = *pair;
    refuse(where_row(std::max(i, j)), "the disk overlaps " + (stored.line.empty() ? "disk " + std::to_string(std::min(i, j))
                                                                                     : "row " + std::to_string(std::min(i, j) + 1)) +
                                          " (their centres closer than the sum of their radii)");
  }
  // The counts from the state; a given count must match it. Written into
  // the tree, so the stored text carries them.
  toml::array& species = *root.get("species")->as_array();
  for (std::size_t j = 0; j < scene.species.size(); ++j) {
    toml::table& table = *species.get(j)->as_table();
    if (const toml::node* n = table.get("count"); n && scene.species[j].count != counts[j])
      fail(n->source(), source, "species[" + std::to_string(j) + "].count",
           "expected " + std::to_string(counts[j]) + ", the number of " + scene.species[j].name + " disks in " + path.string() +
               " (or no count: it is taken from the state), got " + std::to_string(scene.species[j].count));
    scene.species[j].count = counts[j];
    table.insert_or_assign("count", counts[j]);
  }
  scene.initial_state = std::move(given);
}

}  // namespace granmovie::scene
