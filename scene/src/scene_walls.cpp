// Walls and gravity: [box] boundary_x / boundary_z, [walls] (defaults for
// every wall) with [walls.bottom|top|left|right], and [gravity].
//
// A wall's keys come from its own table or, where it has none, from [walls];
// each refusal names the key that made it (the wall's own, or the default's).
// What cannot work is refused here, before the simulation is built: a wall
// table for a periodic side, a thermal wall that moves or has a restitution,
// an amplitude without a frequency (or the other way round), strokes 2A that
// leave less than half the box between two facing walls, reservoir lines
// outside the space the walls never reach.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "scene_tables.hpp"

namespace granmovie::scene {
namespace {

using sim::Scene;
using sim::WallSide;

constexpr std::array<const char*, sim::wall_sides> side_names{"bottom", "top", "left", "right"};

// One number given in a table, with where it came from (for messages).
struct Given {
  double value = 0;
  const toml::node* node = nullptr;
  std::string key;  // e.g. "walls.bottom.amplitude"
};

// The keys of one wall table ([walls] or [walls.SIDE]); absent keys unset.
struct WallKeys {
  std::optional<Given> restitution, amplitude, frequency, phase, temperature, tangential_restitution;
};

WallKeys read_wall_keys(TableReader& r) {
  const auto read = [&](const char* name, const std::string& expected,
                        const std::function<bool(double)>& ok) -> std::optional<Given> {
    const auto v = r.number(name, expected, ok);
    if (!v) return std::nullopt;
    return Given{*v, r.node(name), r.key(name)};
  };
  WallKeys k;
  k.restitution = read("restitution", "a number in [0, 1]", [](double v) { return v >= 0 && v <= 1; });
  k.amplitude = read("amplitude", "a non-negative distance (m)", non_negative);
  k.frequency = read("frequency", "a non-negative frequency (Hz)", non_negative);
  k.phase = read("phase", "a finite phase (rad)", {});
  k.temperature = read("temperature", "a positive temperature (mass units (m/s)^2)", positive);
  k.tangential_restitution = read("tangential_restitution", "a number in [-1, 1]", in_minus_one_one);
  return k;
}

const std::vector<std::string_view> wall_keys{"restitution", "amplitude", "frequency", "phase", "temperature",
                                              "tangential_restitution"};

[[noreturn]] void fail_given(const Given& g, const std::string& source, const std::string& message) {
  fail(g.node->source(), source, g.key, message);
}

// In one table, a temperature with any key of a moving or bouncing wall.
void check_one_kind(const WallKeys& k, const std::string& source) {
  if (!k.temperature) return;
  for (const auto* other : {&k.amplitude, &k.frequency, &k.phase, &k.restitution, &k.tangential_restitution})
    if (*other)
      fail_given(**other, source,
                 "a thermal wall (" + k.temperature->key + " = " + format_number(k.temperature->value) +
                     ") neither moves nor bounces (a disk leaves it with speeds drawn at its temperature): "
                     "expected temperature or amplitude, frequency, phase and restitution, not both");
}

// The wall of one side from its own keys over the defaults. A wall is thermal
// if its own table sets a temperature, or [walls] does and its own table sets
// no key of a moving or bouncing wall; the defaults of the other kind do not
// apply to it.
sim::WallSpec resolve_wall(const WallKeys& own, const WallKeys& defaults, const std::string& source) {
  const bool own_mechanical = own.amplitude || own.frequency || own.phase || own.restitution || own.tangential_restitution;
  sim::WallSpec w;
  if (own.temperature || (defaults.temperature && !own_mechanical)) {
    w.temperature = (own.temperature ? own.temperature : defaults.temperature)->value;
    return w;
  }
  const auto pick = [](const std::optional<Given>& mine, const std::optional<Given>& fallback) {
    return mine ? mine : fallback;
  };
  const auto amplitude = pick(own.amplitude, defaults.amplitude);
  const auto frequency = pick(own.frequency, defaults.frequency);
  const auto phase = pick(own.phase, defaults.phase);
  const auto value = [](const std::optional<Given>& g, double fallback) { return g ? g->value : fallback; };
  w.restitution = value(pick(own.restitution, defaults.restitution), 1.0);
  if (const auto beta = pick(own.tangential_restitution, defaults.tangential_restitution)) w.tangential_restitution = beta->value;
  w.amplitude = value(amplitude, 0.0);
  w.frequency = value(frequency, 0.0);
  w.phase = value(phase, 0.0);
  if (w.amplitude > 0 && !(w.frequency > 0))
    fail_given(*amplitude, source,
               "expected a frequency (Hz) with it: an amplitude without a frequency does not move the wall");
  if (w.frequency > 0 && !(w.amplitude > 0))
    fail_given(*frequency, source,
               "expected an amplitude (m) with it: a frequency without an amplitude does not move the wall");
  if (phase && !w.moving())
    fail_given(*phase, source, "expected no phase on a wall that does not move (no amplitude and frequency)");
  return w;
}

}  // namespace

sim::Boundary read_boundary(TableReader& box, const char* key) {
  const auto text = box.string(key, "\"periodic\" or \"walls\"");
  if (!text || *text == "periodic") return sim::Boundary::Periodic;
  if (*text == "walls") return sim::Boundary::Walls;
  box.fail_at(box.node(key), key, "expected \"periodic\" or \"walls\", got \"" + *text + "\"");
}

void read_walls(TableReader& top, Scene& scene, const std::string& source) {
  const toml::table* t = top.table("walls");
  const auto has_wall = [&](std::size_t side) {
    return (side < 2 ? scene.boundary_z : scene.boundary_x) == sim::Boundary::Walls;
  };
  std::array<WallKeys, sim::wall_sides> own;
  WallKeys defaults;
  if (t) {
    TableReader r(*t, "walls", source);
    if (!scene.has_walls())
      fail(t->source(), source, "walls",
           "no side of the box has walls: set box.boundary_z or box.boundary_x = \"walls\", or remove [walls]");
    defaults = read_wall_keys(r);
    check_one_kind(defaults, source);
    for (std::size_t s = 0; s < sim::wall_sides; ++s) {
      const toml::table* side = r.table(side_names[s]);
      if (!side) continue;
      if (!has_wall(s))
        fail(side->source(), source, r.key(side_names[s]),
             std::string("box.") + (s < 2 ? "boundary_z" : "boundary_x") + " is \"periodic\": this side has no wall (set it to \"walls\")");
      TableReader w(*side, r.key(side_names[s]), source);
      own[s] = read_wall_keys(w);
      w.finish(wall_keys);
      check_one_kind(own[s], source);
    }
    std::vector<std::string_view> known(wall_keys);
    known.insert(known.end(), side_names.begin(), side_names.end());
    r.finish(known);
  }
  for (std::size_t s = 0; s < sim::wall_sides; ++s)
    if (has_wall(s)) scene.walls[s] = resolve_wall(own[s], defaults, source);

  // Two facing walls at their closest must leave at least half the box.
  for (std::size_t first : {std::size_t{0}, std::size_t{2}}) {
    const double side = first == 0 ? scene.height : scene.width;
    const double a = scene.walls[first] ? scene.walls[first]->amplitude : 0;
    const double b = scene.walls[first + 1] ? scene.walls[first + 1]->amplitude : 0;
    if (2 * (a + b) <= 0.5 * side) continue;
    const std::size_t blamed = b > a ? first + 1 : first;
    const auto& g = own[blamed].amplitude ? *own[blamed].amplitude : *defaults.amplitude;
    fail_given(g, source,
               "expected strokes 2A that leave at least half the box between the " + std::string(side_names[first]) +
                   " and " + side_names[first + 1] + " walls: 2 x (" + format_number(a) + " + " + format_number(b) +
                   ") = " + format_number(2 * (a + b)) + " m is more than half of " +
                   std::string(first == 0 ? "box.height" : "box.width") + " = " + format_number(side) + " m");
  }
}

void check_lines_between_walls(TableReader& top, const Scene& scene, const std::string& source) {
  if (scene.boundary_z != sim::Boundary::Walls || scene.reservoirs.empty()) return;
  // The space no wall ever reaches: above the floor's highest point (2A)
  // and below the ceiling's lowest.
  const auto stroke = [&](WallSide s) { return 2 * scene.walls[static_cast<std::size_t>(s)]->amplitude; };
  const double lo = stroke(WallSide::Bottom), hi = scene.height - stroke(WallSide::Top);
  const toml::array* list = top.node("reservoir")->as_array();
  for (std::size_t j = 0; j < scene.reservoirs.size(); ++j) {
    const double z = scene.reservoirs[j].z;
    if (z > lo && z < hi) continue;
    TableReader r(*list->get(j)->as_table(), "reservoir[" + std::to_string(j) + "]", source);
    r.fail_at(r.node("z"), "z",
              "expected a height between the walls, beyond their stroke: in (" + format_number(lo) + ", " +
                  format_number(hi) + ") m, got " + format_number(z));
  }
}

void read_gravity(TableReader& top, Scene& scene, const std::string& source) {
  const toml::table* t = top.table("gravity");
  if (!t) return;
  TableReader r(*t, "gravity", source);
  const std::string expected = "[gx, gz], two finite numbers (m/s^2)";
  r.require("acceleration", expected);
  const auto g = read_numbers(r, "acceleration", 2, expected);
  scene.gravity = {(*g)[0], (*g)[1]};
  r.finish({"acceleration"});
}

}  // namespace granmovie::scene
