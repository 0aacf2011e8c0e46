#include "event_loop.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <chrono>
#include <cmath>
#include <span>

#include "granmovie/sim/error.hpp"
#include "granmovie/sim/collision.hpp"
#include "contact_times.hpp"

namespace granmovie::sim {

using Eigen::Vector2d;

EventLoop::EventLoop(const Scene& s, std::vector<Vector2d> position, std::vector<Vector2d> velocity,
                     std::vector<std::int32_t> species)
    : scene(s), box{s.width, s.height}, n(position.size()),
      queue(position.size() + scheduled_kinds), rng(s.seed ^ 0x9e3779b97f4a7c15ULL), clock_events(scene) {
  if (velocity.size() != n || species.size() != n)
    throw SimulationError("Simulation: positions, velocities and species differ in length");
  p.kin.resize(n);
  p.mass.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(species[i]);
    if (k >= scene.species.size()) throw SimulationError("Simulation: species index out of range");
    p.kin[i] = {box.wrap(position[i]), velocity[i], 0.0, scene.species[k].radius, 0, 0, 0, 0};
    p.mass[i] = scene.species_mass(k);
  }
  p.species = std::move(species);
  p.id.resize(n);
  for (std::size_t i = 0; i < n; ++i) p.id[i] = static_cast<std::int32_t>(i);
  p.index_of = p.id;
  p.last_collision.assign(n, -never);
  p.pred.assign(n, Prediction{});
  p.last_contact.assign(n, LastContact{});
  cells = CellGrid(box, 2.0 * scene.largest_radius(), n, scene.smallest_radius());
  for (std::size_t i = 0; i < n; ++i) insert(i, cells.cell_of(p.kin[i].r));
  std::vector<double> z(n);
  for (std::size_t i = 0; i < n; ++i) z[i] = p.kin[i].r.y();
  lines = ReservoirLines(scene, z);
  const auto species_count = static_cast<int>(scene.species.size());
  if (scene.profiles) profile = ProfileAccumulator(*scene.profiles, species_count, scene.duration, box.height);
  const bool tracking = scene.series_interval.has_value();
  series = SeriesRecorder(species_count, tracking, tracking ? p.total_kinetic_energy() : 0.0);
  // Re-origin after a few events per particle: times then stay within some
  // mean free times of zero, and the O(N) shift costs nothing on average.
  reorigin_every = 8 * static_cast<std::int64_t>(n) + 4096;
  collapse = CollapseDetector(scene.smallest_radius(), initial_free_time());
  for (std::size_t i = 0; i < n; ++i) predict(i);
  for (std::size_t k = 0; k < scheduled_kinds; ++k) reschedule(static_cast<Scheduled>(k));
  queue.rebuild();  // fit the calendar to the first predictions
}

double EventLoop::initial_free_time() const {
  double radius_sum = 0, inverse_mass = 0;
  for (std::size_t i = 0; i < n; ++i) {
    radius_sum += p.kin[i].radius;
    inverse_mass += 1 / p.mass[i];
  }
  return enskog_free_time(radius_sum, inverse_mass, p.total_kinetic_energy(), static_cast<double>(n), box.area(),
                          scene.area_fraction());
}

void EventLoop::insert(std::size_t i, CellGrid::Cell c) {
  p.kin[i].cx = c.x;
  p.kin[i].cz = c.z;
  p.kin[i].slot = cells.insert(static_cast<std::int32_t>(i), cells.index(c));
}

void EventLoop::remove(std::size_t i) {
  const std::int32_t moved = cells.remove(cells.index(p.kin[i].cx, p.kin[i].cz), p.kin[i].slot);
  if (moved >= 0) p.kin[static_cast<std::size_t>(moved)].slot = p.kin[i].slot;
}

// Best contact of particle i (at now) with the given candidates: their
// contact times all at once (contact_times.hpp), then the earliest, the first
// in their order among equal times.
void EventLoop::scan(std::size_t i, std::span<const std::int32_t> members, double& best, std::int32_t& partner) {
  if (times.size() < members.size()) times.resize(members.size());
  contact_times(p.kin[i], p.kin.data(), members, now, box, times.data());
  for (std::size_t k = 0; k < members.size(); ++k) {
    const double t = times[k];
    if (!(t < best)) continue;
    const std::int32_t j = members[k];
    if (static_cast<std::size_t>(j) == i) continue;
    if (t == 0.0 && p.is_last_contact(i, j)) continue;  // rounding right after their own collision
    best = t;
    partner = j;
  }
}

// Best contact of particle i with the members of the cells (x, z), x in xs
// and z in zs, row by row: gathered first, then scanned in one pass.
void EventLoop::scan_cells(std::size_t i, std::span<const std::int32_t> xs, std::span<const std::int32_t> zs,
                           double& best, std::int32_t& partner) {
  const std::size_t room = cells.gather_room(xs.size() * zs.size());
  if (candidates.size() < room) candidates.resize(room);
  scan(i, {candidates.data(), cells.gather(xs, zs, candidates.data())}, best, partner);
}

void EventLoop::scan_neighbourhood(std::size_t i, CellGrid::Cell c, double& best, std::int32_t& partner) {
  std::array<std::int32_t, 3> xs, zs;
  const std::size_t columns = cells.columns_around(c.x, xs), rows = cells.rows_around(c.z, zs);
  scan_cells(i, {xs.data(), columns}, {zs.data(), rows}, best, partner);
}

void EventLoop::set_collision(std::size_t i, double dt, std::int32_t partner) {
  Prediction& q = p.pred[i];
  q.partner = partner;
  if (partner < 0) {
    q.collision_time = never;
    return;
  }
  q.collision_time = now + dt;
  q.partner_counter = p.kin[static_cast<std::size_t>(partner)].counter;
}

// The next cell edge or band line the particle reaches.
void EventLoop::predict_crossing(std::size_t i) {
  const Kinematics& k = p.kin[i];
  double best = never;
  Crossing what = Crossing::None;
  const double cw = cells.cell_width(), ch = cells.cell_height();
  if (k.v.x() > 0) {
    best = ((k.cx + 1 == cells.nx() ? box.width : (k.cx + 1) * cw) - k.r.x()) / k.v.x();
    what = Crossing::XPlus;
  } else if (k.v.x() < 0) {
    best = (k.r.x() - k.cx * cw) / -k.v.x();
    what = Crossing::XMinus;
  }
  if (k.v.y() != 0) {
    const double t = k.v.y() > 0 ? ((k.cz + 1 == cells.nz() ? box.height : (k.cz + 1) * ch) - k.r.y()) / k.v.y()
                                 : (k.r.y() - k.cz * ch) / -k.v.y();
    if (t < best) {
      best = t;
      what = k.v.y() > 0 ? Crossing::ZPlus : Crossing::ZMinus;
    }
    if (!lines.empty()) {
      const double line = lines.time_to_exit(i, k.r.y(), k.v.y());
      if (line < best) {
        best = line;
        what = k.v.y() > 0 ? Crossing::LineUp : Crossing::LineDown;
      }
    }
  }
  p.pred[i].crossing_time = what == Crossing::None ? never : now + std::max(best, 0.0);
  p.pred[i].crossing = what;
}

// Everything about particle i anew; i must be at now.
void EventLoop::predict(std::size_t i) {
  double best = never;
  std::int32_t partner = -1;
  scan_neighbourhood(i, {p.kin[i].cx, p.kin[i].cz}, best, partner);
  set_collision(i, best, partner);
  predict_crossing(i);
  schedule(i);
}

// Every change of a velocity is a trajectory change: the counter moves, so
// predictions made with the old velocity, and the particle's last contact,
// are no longer trusted.
void EventLoop::change_velocity(std::size_t i, const Vector2d& v) {
  if (series.tracking()) series.change_energy(now, 0.5 * p.mass[i] * (v.squaredNorm() - p.kin[i].v.squaredNorm()));
  p.kin[i].v = v;
  ++p.kin[i].counter;
}

void EventLoop::resolve_collision(std::size_t i, std::size_t j) {
  p.advance(i, now);
  p.advance(j, now);
  Kinematics &a = p.kin[i], &b = p.kin[j];
  const Vector2d dr = box.minimum_image(a.r - b.r);
  const double sigma = a.radius + b.radius;
  const double distance = dr.norm();
  // Contact within rounding is contact; deeper means the stable rule fired.
  if (distance < sigma * (1.0 - 1e-10)) ++stats.overlaps;
  const Vector2d normal = distance > 0 ? Vector2d(dr / distance) : Vector2d(1.0, 0.0);
  double restitution = scene.restitution;
  if (tc_makes_elastic(restitution, scene.tc, now - p.last_collision[i], now - p.last_collision[j])) {
    restitution = 1.0;
    ++stats.tc_elastic;
  }
  const CollisionOutcome outcome = collide(a.v, b.v, p.mass[i], p.mass[j], normal, restitution);
  series.collision(now, outcome.energy_loss, sigma * outcome.impulse);
  p.last_collision[i] = p.last_collision[j] = now;
  ++a.counter;
  ++b.counter;
  p.last_contact[i] = {static_cast<std::int32_t>(j), a.counter, b.counter};
  p.last_contact[j] = {static_cast<std::int32_t>(i), b.counter, a.counter};
  ++stats.collisions;
  kick_near_line(i);
  kick_near_line(j);
  predict(i);
  predict(j);
}

// Eq. (2) right after a collision, near a reservoir line.
void EventLoop::kick_near_line(std::size_t i) {
  if (lines.empty()) return;
  if (const auto v = lines.kick_near_line(p.kin[i].r.y(), p.kin[i].v, p.mass[i], rng)) {
    change_velocity(i, *v);
    ++stats.band_kicks;
  }
}

void EventLoop::resolve_cell_crossing(std::size_t i, Crossing what) {
  p.advance(i, now);
  Kinematics& k = p.kin[i];
  CellGrid::Cell c{k.cx, k.cz};
  remove(i);
  switch (what) {
    case Crossing::XPlus:
      if (++c.x == cells.nx()) { c.x = 0; k.r.x() -= box.width; }
      break;
    case Crossing::XMinus:
      if (--c.x < 0) { c.x = cells.nx() - 1; k.r.x() += box.width; }
      break;
    case Crossing::ZPlus:
      if (++c.z == cells.nz()) { c.z = 0; k.r.y() -= box.height; }
      break;
    case Crossing::ZMinus:
      if (--c.z < 0) { c.z = cells.nz() - 1; k.r.y() += box.height; }
      break;
    default: assert(false);
  }
  insert(i, c);
  ++stats.cell_crossings;
  // The trajectory is unchanged, so the collision prediction stands (if its
  // partner has changed since, it will be found stale when it comes due);
  // only the row or column of cells that came into reach is new.
  if (cells.full_stencil()) {
    const double kept = p.pred[i].collision_time - now;
    double best = kept;
    std::int32_t partner = p.pred[i].partner;
    if (what == Crossing::XPlus || what == Crossing::XMinus) {
      const std::int32_t x = cells.wrap_x(c.x + (what == Crossing::XPlus ? 1 : -1));
      const std::array<std::int32_t, 3> zs{cells.wrap_z(c.z - 1), c.z, cells.wrap_z(c.z + 1)};
      scan_cells(i, {&x, 1}, zs, best, partner);
    } else {
      const std::int32_t z = cells.wrap_z(c.z + (what == Crossing::ZPlus ? 1 : -1));
      const std::array<std::int32_t, 3> xs{cells.wrap_x(c.x - 1), c.x, cells.wrap_x(c.x + 1)};
      scan_cells(i, xs, {&z, 1}, best, partner);
    }
    if (best < kept) set_collision(i, best, partner);
  } else {
    double best = never;
    std::int32_t partner = -1;
    scan_neighbourhood(i, c, best, partner);
    set_collision(i, best, partner);
  }
  predict_crossing(i);
  schedule(i);
}

void EventLoop::resolve_line_crossing(std::size_t i, Crossing what) {
  p.advance(i, now);
  const auto v = lines.cross(i, what == Crossing::LineUp, p.kin[i].v, p.mass[i], rng);
  if (!v) {  // a passive line
    predict_crossing(i);
    schedule(i);
    return;
  }
  change_velocity(i, *v);
  ++stats.reservoir_crossings;
  predict(i);
}

void EventLoop::reschedule(Scheduled kind) {
  const double t = clock_events.next(kind);
  queue.update(n + static_cast<std::size_t>(kind), t == never ? never : t - origin);
}

Frame EventLoop::make_frame() const {
  Frame f;
  f.time = origin + now;
  f.box = {box.width, box.height};
  f.position.resize(n);
  f.velocity.resize(n);
  f.species.resize(n);
  for (std::size_t i = 0; i < n; ++i) {  // in the particles' own numbering (id)
    const Vector2d r = box.wrap(p.position_at(i, now));
    const auto at = static_cast<std::size_t>(p.id[i]);
    f.position[at] = {r.x(), r.y()};
    f.velocity[at] = {p.kin[i].v.x(), p.kin[i].v.y()};
    f.species[at] = p.species[i];
  }
  for (const auto& s : scene.species) f.species_radius.push_back(s.radius);
  for (std::size_t k = 0; k < scene.species.size(); ++k) f.species_mass.push_back(scene.species_mass(k));
  for (const auto& r : scene.reservoirs) f.reservoir_z.push_back(r.z);
  return f;
}

void EventLoop::sample_profiles() {
  for (std::size_t i = 0; i < n; ++i)
    profile.add(p.species[i], PeriodicBox::wrap(p.position_at(i, now).y(), box.height), p.kinetic_energy(i));
  profile.finish_sample();
  ++stats.profile_samples;
}

// Returns true at the end (or at a requested stop).
bool EventLoop::resolve_scheduled(Scheduled kind, const RunCallbacks& callbacks) {
  switch (kind) {
    case Scheduled::Frame: {
      // The event is over before its callback runs, so that a callback sees
      // (and may save) the state between two events.
      ++stats.frames;
      const Frame frame = callbacks.frame ? make_frame() : Frame{};
      clock_events.done(kind);
      reschedule(kind);
      if (callbacks.frame) callbacks.frame(frame);
      return false;
    }
    case Scheduled::Profile: sample_profiles(); break;
    case Scheduled::Series: {
      const bool record = clock_events.index(kind) > 0;
      series.sample(record, now, origin, record ? p.species_temperature(scene.species.size()) : std::vector<double>{},
                    stats.collisions, box.area(), p.total_kinetic_energy());
      if (record) ++stats.series_samples;
      break;
    }
    case Scheduled::End:
      // A pause of run_until() before the scene's end is not an event of the
      // run: a run paused and resumed counts what one never paused does.
      if (clock_events.next(Scheduled::End) < scene.end_time()) --stats.events;
      return true;
    case Scheduled::Count: break;
  }
  clock_events.done(kind);
  reschedule(kind);
  return false;
}

bool EventLoop::collapsing() {
  double speed_sum = 0;
  for (std::size_t i = 0; i < n; ++i) speed_sum += p.kin[i].v.norm();
  return collapse.check(stats.collisions, speed_sum, now, origin + now);
}

void EventLoop::reorigin() {
  collapse.restart(stats.collisions);
  const double dt = now;
  for (std::size_t i = 0; i < n; ++i) {
    p.kin[i].t -= dt;
    p.last_collision[i] -= dt;
    p.pred[i].collision_time -= dt;
    p.pred[i].crossing_time -= dt;
  }
  series.shift(dt);
  origin += dt;
  now = 0;
  events_since_reorigin = 0;
  ++stats.reorigins;
  if (n >= renumber_from && stats.reorigins % renumber_every == 0) {
    renumber();
    return;
  }
  queue.shift(dt);
  // Scheduled times anew from their absolute values, not shifted: events due
  // at the same absolute time then stay exactly equal and keep their order.
  for (std::size_t k = 0; k < scheduled_kinds; ++k) reschedule(static_cast<Scheduled>(k));
}

// The particle event of slot s, due now.
void EventLoop::resolve_particle(std::size_t s) {
  const Prediction& q = p.pred[s];
  if (q.collision_time <= q.crossing_time) {
    const auto j = static_cast<std::size_t>(q.partner);
    if (p.kin[j].counter != q.partner_counter) {  // the partner moved on since
      ++stats.stale_events;
      p.advance(s, now);
      predict(s);
    } else {
      resolve_collision(s, j);
    }
  } else if (q.crossing == Crossing::LineUp || q.crossing == Crossing::LineDown) {
    resolve_line_crossing(s, q.crossing);
  } else {
    resolve_cell_crossing(s, q.crossing);
  }
}

RunStatus EventLoop::run(double until, const RunCallbacks& callbacks) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const double wall_before = stats.wall_seconds;
  auto last_report = start, last_checkpoint = start;
  clock_events.stop_at(until);
  reschedule(Scheduled::End);
  RunStatus status = RunStatus::Completed;
  while (true) {
    // With nothing pending every slot's time is infinite, slot 0's too.
    const std::size_t s = queue.top();
    const double t = queue.time(s);
    if (!(t < never)) break;  // nothing left at all (cannot happen: End is always due)
    now = t;
    ++stats.events;
    const bool scheduled = s >= n;
    if (scheduled) {
      if (resolve_scheduled(static_cast<Scheduled>(s - n), callbacks)) break;
    } else {
      resolve_particle(s);
      if (++events_since_reorigin >= reorigin_every) {
        if (collapsing()) {
          status = RunStatus::Collapsed;
          break;
        }
        reorigin();
      }
    }
    // The stop flag and the clock are read every 4096 events, and after every
    // scheduled event: those may come many times between two particle events
    // (sampling far faster than collisions) and may each take long (a frame
    // of many disks), so a stop is honoured within a fraction of a second.
    if (scheduled || (stats.events & 4095) == 0) {
      if (callbacks.stop && callbacks.stop->load(std::memory_order_relaxed)) {
        status = RunStatus::Stopped;
        break;
      }
      if (callbacks.checkpoint && callbacks.checkpoint_interval > 0) {
        const auto wall = clock::now();
        if (std::chrono::duration<double>(wall - last_checkpoint).count() >= callbacks.checkpoint_interval) {
          stats.wall_seconds = wall_before + std::chrono::duration<double>(wall - start).count();
          callbacks.checkpoint();
          last_checkpoint = clock::now();
        }
      }
      if (callbacks.progress && (scheduled || (stats.events & 65535) == 0)) {
        const auto wall = clock::now();
        if (wall - last_report > std::chrono::milliseconds(500)) {
          last_report = wall;
          Progress progress{origin + now, scene.end_time(), stats};
          progress.stats.wall_seconds = wall_before + std::chrono::duration<double>(wall - start).count();
          callbacks.progress(progress);
        }
      }
    }
  }
  stats.wall_seconds = wall_before + std::chrono::duration<double>(clock::now() - start).count();
  return status;
}

std::vector<std::int64_t> EventLoop::species_counts() const {
  std::vector<std::int64_t> counts;
  for (const auto& s : scene.species) counts.push_back(s.count);
  return counts;
}

}  // namespace granmovie::sim
