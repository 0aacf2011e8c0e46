// The state of an event loop as bytes, and back: what a checkpoint holds.
//
// Saved: everything that is not derived from the scene — the particle arrays
// (positions, velocities and local clocks, predictions, counters, last
// contacts, TC clocks, the particles' numbering, each particle's cell and its
// place in it: the order of a cell's members decides ties in a scan), each
// particle's band, the random generator, the clock and its origin, the
// counters, the collapse window, the schedule and both accumulators (with
// walls, each wall's contacts and work so far). Not
// saved, because they follow from the rest exactly: the event queue (its
// order is a function of the slot times alone: the earliest time, the lowest
// slot among equals), the slot times (the earlier of each particle's
// predictions; the schedule's times), the cell grid (from each particle's
// cell and place), masses (from species), the lines, the walls' phases at
// the local clock's zero (from the origin). Rough disks add their spins
// (angular velocity, orientation and its clock). A restored loop
// therefore makes the same events in the same order, to the bit, as the one
// that was saved. About 120 bytes per particle.

#include <algorithm>

#include "event_loop.hpp"
#include "granmovie/sim/error.hpp"
#include "granmovie/sim/radius_distribution.hpp"
#include "state_archive.hpp"

namespace granmovie::sim {
namespace {

constexpr std::uint32_t state_version = 4;

// Kinematics as plain values (Eigen's vectors are not trivially copyable).
struct KinematicsRecord {
  double rx, rz, vx, vz, t, radius;
  std::int32_t cx, cz, slot;
  std::uint32_t counter;
};

std::vector<KinematicsRecord> records_of(const std::vector<Kinematics>& kin) {
  std::vector<KinematicsRecord> out;
  out.reserve(kin.size());
  for (const auto& k : kin) out.push_back({k.r.x(), k.r.y(), k.v.x(), k.v.y(), k.t, k.radius, k.cx, k.cz, k.slot, k.counter});
  return out;
}

// Which sides are walls and whether there is gravity: a state belongs to
// one set of rules.
std::uint8_t rules_of(const Scene& scene) {
  return static_cast<std::uint8_t>((scene.boundary_x == Boundary::Walls ? 1 : 0) |
                                   (scene.boundary_z == Boundary::Walls ? 2 : 0) | (scene.has_gravity() ? 4 : 0) |
                                   (scene.has_rotation() ? 8 : 0));
}

[[noreturn]] void damaged(const std::string& what) {
  throw SimulationError("checkpoint: the simulation state does not fit the scene: " + what);
}

}  // namespace

std::vector<std::byte> EventLoop::save() const {
  StateWriter out;
  const auto profile_size = profile.state().count.size();
  out.reserve(n * (sizeof(KinematicsRecord) + sizeof(Prediction) + sizeof(double) + sizeof(std::int32_t) * 3 +
                   sizeof(LastContact)) +
              2 * profile_size * sizeof(double) +
              series.series().time.size() * (3 + scene.species.size()) * sizeof(double) + 4096);
  out.put(state_version);
  out.put(static_cast<std::uint64_t>(n));
  out.put(rules_of(scene));
  out.put(records_of(p.kin));
  out.put(p.pred);
  out.put(p.species);
  out.put(p.last_collision);
  out.put(p.last_contact);
  out.put(p.id);
  out.put(lines.bands());
  out.put(rng.state());
  out.put(now);
  out.put(origin);
  out.put(events_since_reorigin);
  out.put(stats);
  out.put(collapse.window_start());
  out.put(collapse.initial_free_time());
  out.put(clock_events.indices());
  const auto profile_state = profile.state();
  out.put(profile_state.samples);
  out.put(profile_state.count);
  out.put(profile_state.energy);
  out.put(profile_state.block_samples);
  const auto series_state = series.state();
  out.put(series_state.energy);
  out.put(series_state.energy_integral);
  out.put(series_state.energy_time);
  out.put(series_state.virial);
  out.put(series_state.start);
  out.put(series_state.wall_collisions);
  out.put(series_state.wall_work);
  out.put(series_state.series.time);
  out.put(series_state.series.temperature);
  out.put(series_state.series.collisions);
  out.put(series_state.series.pressure);
  out.put(series_state.series.wall_collisions);
  out.put(series_state.series.wall_work);
  out.put(series_state.series.potential_energy);
  if (!spins.empty()) {  // rough disks only: a smooth scene's state is as it was
    out.put(spins.spin);
    out.put(series_state.series.rotational_temperature);
    out.put(profile_state.rotational);
  }
  return out.take();
}

void EventLoop::restore(const std::vector<std::byte>& state) {
  EventLoop& e = *this;
  StateReader in(state);
  if (in.get<std::uint32_t>() != state_version) damaged("it was written by another version of the engine");
  if (in.get<std::uint64_t>() != e.n) damaged("another number of disks");
  if (in.get<std::uint8_t>() != rules_of(scene)) damaged("other walls or another gravity");
  Particles& parts = e.p;
  std::vector<KinematicsRecord> kin;
  in.get(kin);
  in.get(parts.pred);
  in.get(parts.species);
  in.get(parts.last_collision);
  in.get(parts.last_contact);
  in.get(parts.id);
  const std::size_t count = e.n;
  if (kin.size() != count || parts.pred.size() != count || parts.species.size() != count || parts.last_collision.size() != count || parts.last_contact.size() != count ||
      parts.id.size() != count)
    damaged("particle arrays of the wrong length");
  parts.index_of.assign(count, -1);
  for (std::size_t k = 0; k < count; ++k) {
    const std::int32_t i = parts.id[k];
    if (i < 0 || static_cast<std::size_t>(i) >= count || parts.index_of[static_cast<std::size_t>(i)] >= 0)
      damaged("the particle numbering");
    parts.index_of[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(k);
  }
  parts.kin.resize(count);
  parts.mass.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const KinematicsRecord& k = kin[i];
    parts.kin[i] = {Eigen::Vector2d(k.rx, k.rz), Eigen::Vector2d(k.vx, k.vz), k.t, k.radius, k.cx, k.cz, k.slot, k.counter};
    if (parts.species[i] < 0 || static_cast<std::size_t>(parts.species[i]) >= scene.species.size())
      damaged("a species index");
    const auto kind = static_cast<std::size_t>(parts.species[i]);
    if (scene.species[kind].has_spread()) {
      const RadiusLaw law = radius_law(scene.species[kind]);
      if (!(k.radius >= law.lo && k.radius <= law.hi)) damaged("a radius");
    } else if (k.radius != scene.species[kind].radius) {
      damaged("a radius");
    }
    parts.mass[i] = scene.disk_mass(kind, k.radius);
    if (k.cx < 0 || k.cz < 0) damaged("a cell");
    const Prediction& q = parts.pred[i];
    if (q.partner >= static_cast<std::int64_t>(count) || q.partner < -1) damaged("a collision partner");
  }

  const RadiusExtent extent = radius_extent(scene, parts);
  e.cells = CellGrid(e.box, 2.0 * extent.largest, count, extent.smallest);
  // The cells from each particle's cell and place in it (their members'
  // order is what the places say).
  std::vector<std::int32_t> counts(e.cells.cell_count(), 0);
  for (const Kinematics& k : parts.kin) {
    if (k.cx >= e.cells.nx() || k.cz >= e.cells.nz() || k.slot < 0 || static_cast<std::size_t>(k.slot) >= count)
      damaged("a cell");
    auto& c = counts[static_cast<std::size_t>(e.cells.index(k.cx, k.cz))];
    c = std::max(c, k.slot + 1);
  }
  int capacity = e.cells.capacity();
  std::size_t total = 0;
  for (const std::int32_t c : counts) {
    total += static_cast<std::size_t>(c);
    capacity = std::max(capacity, static_cast<int>(c));
  }
  if (total != count) damaged("the cells");
  const std::size_t stride = static_cast<std::size_t>(capacity) + 1;
  std::vector<std::int32_t> records(e.cells.cell_count() * stride, -1);
  for (std::size_t c = 0; c < counts.size(); ++c) records[c * stride] = counts[c];
  for (std::size_t i = 0; i < count; ++i) {
    const Kinematics& k = parts.kin[i];
    std::int32_t& place = records[static_cast<std::size_t>(e.cells.index(k.cx, k.cz)) * stride + 1 + static_cast<std::size_t>(k.slot)];
    if (place >= 0) damaged("two particles in one place of a cell");
    place = static_cast<std::int32_t>(i);
  }
  e.cells.restore(capacity, std::move(records));

  std::vector<double> z(count);
  for (std::size_t i = 0; i < count; ++i) z[i] = parts.kin[i].r.y();
  e.lines = ReservoirLines(scene, z);
  std::vector<std::int32_t> bands;
  in.get(bands);
  if (bands.size() != e.lines.bands().size()) damaged("the bands");
  e.lines.restore_bands(std::move(bands));
  for (const Prediction& q : parts.pred) {
    const bool line = q.crossing == Crossing::LineUp || q.crossing == Crossing::LineDown;
    const bool wall = q.crossing == Crossing::Wall || q.crossing == Crossing::WallCheck;
    if (q.crossing > Crossing::WallCheck || (line && e.lines.empty()) ||
        (wall && (q.wall >= wall_sides || !e.walls.present(static_cast<WallSide>(q.wall)))))
      damaged("a predicted crossing");
  }

  std::string generator;
  in.get(generator);
  if (!e.rng.restore(generator)) damaged("the random generator");
  in.get(e.now);
  in.get(e.origin);
  e.walls.set_origin(e.origin);
  in.get(e.events_since_reorigin);
  in.get(e.stats);
  const auto window_start = in.get<std::int64_t>();
  const auto initial_free_time = in.get<double>();
  e.collapse = CollapseDetector(extent.smallest, initial_free_time, scene.has_gravity() ? scene.tc : 0.0,
                                 static_cast<double>(count));
  e.collapse.restart(window_start);
  std::array<std::int64_t, scheduled_kinds> indices{};
  in.get(indices);
  e.clock_events.restore(indices);

  const auto species_count = static_cast<int>(scene.species.size());
  ProfileAccumulator::State profile_state;
  in.get(profile_state.samples);
  in.get(profile_state.count);
  in.get(profile_state.energy);
  in.get(profile_state.block_samples);
  if (scene.profiles) {
    e.profile = ProfileAccumulator(*scene.profiles, species_count, scene.duration, e.box.height);
    try {
      e.profile.restore(std::move(profile_state));
    } catch (const SimulationError&) {
      damaged("the profiles");
    }
  }
  SeriesRecorder::State series_state;
  in.get(series_state.energy);
  in.get(series_state.energy_integral);
  in.get(series_state.energy_time);
  in.get(series_state.virial);
  in.get(series_state.start);
  in.get(series_state.wall_collisions);
  in.get(series_state.wall_work);
  in.get(series_state.series.time);
  in.get(series_state.series.temperature);
  in.get(series_state.series.collisions);
  in.get(series_state.series.pressure);
  in.get(series_state.series.wall_collisions);
  in.get(series_state.series.wall_work);
  in.get(series_state.series.potential_energy);
  if (scene.has_rotation()) {
    in.get(e.spins.spin);
    in.get(series_state.series.rotational_temperature);
    std::vector<double> rotational;
    in.get(rotational);
    if (scene.profiles) {
      auto with_rotation = e.profile.state();
      with_rotation.rotational = std::move(rotational);
      try {
        e.profile.restore(std::move(with_rotation));
      } catch (const SimulationError&) {
        damaged("the profiles");
      }
    }
    if (e.spins.spin.size() != count) damaged("the spins");
    e.spins.inertia.resize(count);
    for (std::size_t i = 0; i < count; ++i)
      e.spins.inertia[i] = scene.species[static_cast<std::size_t>(parts.species[i])].inertia;
  }
  series_state.series.species = species_count;
  e.series = SeriesRecorder(species_count, scene.series_interval.has_value(), 0.0, scene.has_walls(),
                            scene.has_gravity());
  e.series.restore(std::move(series_state));
  if (!in.done()) damaged("bytes left over");

  e.reorigin_every = 8 * static_cast<std::int64_t>(count) + 4096;
  e.rebuild_queue();
}

void EventLoop::rebuild_queue() {
  for (std::size_t i = 0; i < n; ++i) schedule(i);
  for (std::size_t k = 0; k < scheduled_kinds; ++k) reschedule(static_cast<Scheduled>(k));
  queue.rebuild();
}

}  // namespace granmovie::sim
