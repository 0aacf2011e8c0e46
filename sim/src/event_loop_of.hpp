#pragma once
// EventLoopOf: the hot half of the event loop (event_loop.hpp), its
// definitions for every set of Rules; `if constexpr` keeps what a scene does
// not ask for out of its code entirely. Included by the two files that
// compile it: event_loop.cpp (smooth disks, the four sets of walls and
// gravity) and event_loop_rough.cpp (the same with rotation). Two files, so
// that the smooth loops are compiled in a unit of the size they always had:
// in one unit of eight loops GCC's inlining budget ran out, and the smooth
// loops' predict and resolve_collision came out with less inlined.

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <chrono>
#include <cmath>
#include <span>

#include "contact_times.hpp"
#include "event_loop.hpp"
#include "granmovie/sim/collision.hpp"
#include "granmovie/sim/error.hpp"
#include "granmovie/sim/rough_collision.hpp"

namespace granmovie::sim {

using Eigen::Vector2d;

template <Rules R>
EventLoopOf<R>::EventLoopOf(const Scene& s, std::vector<Vector2d> position, std::vector<Vector2d> velocity,
                            std::vector<std::int32_t> species, std::vector<double> radius)
    : EventLoop(s, std::move(position), std::move(velocity), std::move(species), std::move(radius)) {
  for (std::size_t i = 0; i < n; ++i) predict(i);
  for (std::size_t k = 0; k < scheduled_kinds; ++k) reschedule(static_cast<Scheduled>(k));
  queue.rebuild();  // fit the calendar to the first predictions
}

// Best contact of particle i (at now) with the given candidates: their
// contact times all at once (contact_times.hpp), then the earliest, the first
// in their order among equal times.
template <Rules R>
void EventLoopOf<R>::scan(std::size_t i, std::span<const std::int32_t> members, double& best, std::int32_t& partner) {
  if (times.size() < members.size()) times.resize(members.size());
  if constexpr (R.gravity) {
    contact_times_under_gravity(p.kin[i], p.kin.data(), members, now, periods(), flight.g, times.data());
  } else {
    contact_times(p.kin[i], p.kin.data(), members, now, periods(), times.data());
  }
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
template <Rules R>
void EventLoopOf<R>::scan_cells(std::size_t i, std::span<const std::int32_t> xs, std::span<const std::int32_t> zs,
                                double& best, std::int32_t& partner) {
  const std::size_t room = cells.gather_room(xs.size() * zs.size());
  if (candidates.size() < room) candidates.resize(room);
  scan(i, {candidates.data(), cells.gather(xs, zs, candidates.data())}, best, partner);
}

template <Rules R>
std::size_t EventLoopOf<R>::columns_around(std::int32_t x, std::array<std::int32_t, 3>& out) const {
  if constexpr (R.walls) {
    if (walls.closed_x()) return cells.columns_within(x, out);
  }
  return cells.columns_around(x, out);
}

template <Rules R>
std::size_t EventLoopOf<R>::rows_around(std::int32_t z, std::array<std::int32_t, 3>& out) const {
  if constexpr (R.walls) {
    if (walls.closed_z()) return cells.rows_within(z, out);
  }
  return cells.rows_around(z, out);
}

template <Rules R>
void EventLoopOf<R>::scan_neighbourhood(std::size_t i, CellGrid::Cell c, double& best, std::int32_t& partner) {
  std::array<std::int32_t, 3> xs, zs;
  const std::size_t columns = columns_around(c.x, xs), rows = rows_around(c.z, zs);
  scan_cells(i, {xs.data(), columns}, {zs.data(), rows}, best, partner);
}

// The next cell edge, band line or wall the particle reaches.
template <Rules R>
void EventLoopOf<R>::predict_crossing(std::size_t i) {
  const Kinematics& k = p.kin[i];
  double best = never;
  Crossing what = Crossing::None;
  const double cw = cells.cell_width(), ch = cells.cell_height();
  if constexpr (!R.gravity) {
    // Straight flight: one edge ahead along each axis.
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
  } else {
    // Parabolic flight: either edge may come first along an axis (a particle
    // thrown up falls back through the edge below), the first exit each way.
    const Vector2d& g = flight.g;
    const Exit x = first_exit(k.r.x(), k.v.x(), g.x(), k.cx * cw, k.cx + 1 == cells.nx() ? box.width : (k.cx + 1) * cw);
    if (x.time < never) {
      best = x.time;
      what = x.up ? Crossing::XPlus : Crossing::XMinus;
    }
    const Exit z = first_exit(k.r.y(), k.v.y(), g.y(), k.cz * ch, k.cz + 1 == cells.nz() ? box.height : (k.cz + 1) * ch);
    if (z.time < best) {
      best = z.time;
      what = z.up ? Crossing::ZPlus : Crossing::ZMinus;
    }
    if (!lines.empty()) {
      const ReservoirLines::Place place = lines.place(i, k.r.y());
      const Exit line = first_exit(place.height, k.v.y(), g.y(), -place.half, place.half);
      if (line.time < best) {
        best = line.time;
        what = line.up ? Crossing::LineUp : Crossing::LineDown;
      }
    }
  }
  if constexpr (R.walls) {
    // A vibrating wall's contact is looked for only up to the particle's
    // next other event, which predicts it again.
    const double horizon = std::min(best, p.pred[i].collision_time - now);
    const Walls::Contact wall = walls.next_contact(k.r, k.v, k.radius, flight.g, now, horizon);
    if (wall.time < best) {
      best = wall.time;
      what = wall.contact ? Crossing::Wall : Crossing::WallCheck;
      p.pred[i].wall = static_cast<std::uint8_t>(wall.side);
    }
  }
  p.pred[i].crossing_time = what == Crossing::None ? never : now + std::max(best, 0.0);
  p.pred[i].crossing = what;
}

// Everything about particle i anew; i must be at now.
template <Rules R>
void EventLoopOf<R>::predict(std::size_t i) {
  double best = never;
  std::int32_t partner = -1;
  scan_neighbourhood(i, {p.kin[i].cx, p.kin[i].cz}, best, partner);
  set_collision(i, best, partner);
  predict_crossing(i);
  schedule(i);
}

template <Rules R>
void EventLoopOf<R>::resolve_collision(std::size_t i, std::size_t j) {
  advance(i);
  advance(j);
  Kinematics &a = p.kin[i], &b = p.kin[j];
  const Vector2d dr = periods().minimum_image(a.r - b.r);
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
  CollisionOutcome outcome;
  if constexpr (R.rotation) {
    // Rough disks (rough_collision.hpp): the TC model makes the normal part
    // elastic and keeps beta. The series tracks the translational energy.
    spins.advance(i, now);
    spins.advance(j, now);
    const RoughOutcome rough = collide_rough(a.v, spins.spin[i].omega, b.v, spins.spin[j].omega, body(i), body(j),
                                             normal, restitution, tangential_law);
    outcome = {rough.impulse.normal, -rough.translational_change};
  } else {
    outcome = collide(a.v, b.v, p.mass[i], p.mass[j], normal, restitution);
  }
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
template <Rules R>
void EventLoopOf<R>::kick_near_line(std::size_t i) {
  if (lines.empty()) return;
  if (const auto v = lines.kick_near_line(p.kin[i].r.y(), p.kin[i].v, p.mass[i], rng)) {
    change_velocity(i, *v);
    ++stats.band_kicks;
  }
}

template <Rules R>
void EventLoopOf<R>::resolve_cell_crossing(std::size_t i, Crossing what) {
  advance(i);
  Kinematics& k = p.kin[i];
  CellGrid::Cell c{k.cx, k.cz};
  remove(i);
  // Past the grid's edge only along a periodic side: along a side closed by
  // walls the wall is met first.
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
    if constexpr (!R.walls) {
      if (what == Crossing::XPlus || what == Crossing::XMinus) {
        const std::int32_t x = cells.wrap_x(c.x + (what == Crossing::XPlus ? 1 : -1));
        const std::array<std::int32_t, 3> zs{cells.wrap_z(c.z - 1), c.z, cells.wrap_z(c.z + 1)};
        scan_cells(i, {&x, 1}, zs, best, partner);
      } else {
        const std::int32_t z = cells.wrap_z(c.z + (what == Crossing::ZPlus ? 1 : -1));
        const std::array<std::int32_t, 3> xs{cells.wrap_x(c.x - 1), c.x, cells.wrap_x(c.x + 1)};
        scan_cells(i, xs, {&z, 1}, best, partner);
      }
    } else {
      // Nothing comes into reach from beyond a wall.
      if (what == Crossing::XPlus || what == Crossing::XMinus) {
        const std::int32_t x = c.x + (what == Crossing::XPlus ? 1 : -1);
        if (!walls.closed_x() || (x >= 0 && x < cells.nx())) {
          const std::int32_t column = cells.wrap_x(x);
          std::array<std::int32_t, 3> zs;
          const std::size_t rows = rows_around(c.z, zs);
          scan_cells(i, {&column, 1}, {zs.data(), rows}, best, partner);
        }
      } else {
        const std::int32_t z = c.z + (what == Crossing::ZPlus ? 1 : -1);
        if (!walls.closed_z() || (z >= 0 && z < cells.nz())) {
          const std::int32_t row = cells.wrap_z(z);
          std::array<std::int32_t, 3> xs;
          const std::size_t columns = columns_around(c.x, xs);
          scan_cells(i, {xs.data(), columns}, {&row, 1}, best, partner);
        }
      }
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

template <Rules R>
void EventLoopOf<R>::resolve_line_crossing(std::size_t i, Crossing what) {
  advance(i);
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

// A disk meets a wall (walls.hpp): the TC model applies as to pairs (elastic
// when the disk's previous collision, with a disk or a wall, was less than
// tc ago); the kinetic energy it gains or loses is the wall's work.
template <Rules R>
void EventLoopOf<R>::resolve_wall(std::size_t i, WallSide side) {
  advance(i);
  Kinematics& k = p.kin[i];
  const bool elastic =
      !walls.thermal(side) && tc_makes_elastic(walls.restitution(side), scene.tc, now - p.last_collision[i], never);
  if (elastic) ++stats.tc_elastic;
  Vector2d v = k.v;
  walls.rebound(side, k.r, v, k.radius, p.mass[i], now, elastic, rng);
  if constexpr (R.rotation) {
    spins.advance(i, now);
    walls.spin(side, k.v, v, spins.spin[i].omega, body(i), tangential_law.friction, rng);
  }
  series.wall_contact(side, 0.5 * p.mass[i] * (v.squaredNorm() - k.v.squaredNorm()));
  change_velocity(i, v);
  p.last_collision[i] = now;
  ++stats.wall_collisions;
  predict(i);
}

// The particle event of slot s, due now.
template <Rules R>
void EventLoopOf<R>::resolve_particle(std::size_t s) {
  const Prediction& q = p.pred[s];
  if (q.collision_time <= q.crossing_time) {
    const auto j = static_cast<std::size_t>(q.partner);
    if (p.kin[j].counter != q.partner_counter) {  // the partner moved on since
      ++stats.stale_events;
      advance(s);
      predict(s);
    } else {
      resolve_collision(s, j);
    }
  } else if (q.crossing == Crossing::LineUp || q.crossing == Crossing::LineDown) {
    resolve_line_crossing(s, q.crossing);
  } else {
    if constexpr (R.walls) {
      if (q.crossing == Crossing::Wall) {
        resolve_wall(s, static_cast<WallSide>(q.wall));
        return;
      }
      if (q.crossing == Crossing::WallCheck) {  // the wall not met so far: look on from here
        ++stats.wall_checks;
        advance(s);
        predict_crossing(s);
        schedule(s);
        return;
      }
    }
    resolve_cell_crossing(s, q.crossing);
  }
}

// --- the look-ahead (look_ahead.hpp) -------------------------------------------------

template <Rules R>
LookAhead::Stencil EventLoopOf<R>::cells_around(CellGrid::Cell c) const {
  LookAhead::Stencil around;
  around.columns = static_cast<std::uint8_t>(columns_around(c.x, around.xs));
  around.rows = static_cast<std::uint8_t>(rows_around(c.z, around.zs));
  return around;
}

template <Rules R>
LookAhead::Stencil EventLoopOf<R>::cells_scanned(std::size_t s) const {
  const Kinematics& k = p.kin[s];
  const Prediction& q = p.pred[s];
  const CellGrid::Cell c{k.cx, k.cz};
  if (q.collision_time <= q.crossing_time) return cells_around(c);  // a collision, or a stale one
  switch (q.crossing) {
    case Crossing::XPlus:
    case Crossing::XMinus:
    case Crossing::ZPlus:
    case Crossing::ZMinus: {
      if (!cells.full_stencil()) return cells_around(c);
      // The row or column that comes into reach, two cells on (wrapped; a
      // cell beyond a wall is merely fetched for nothing), and the cell the
      // particle joins.
      LookAhead::Stencil in_reach;
      in_reach.crossing = true;
      if (q.crossing == Crossing::XPlus || q.crossing == Crossing::XMinus) {
        const std::int32_t d = q.crossing == Crossing::XPlus ? 1 : -1;
        in_reach.joins_x = cells.wrap_x(c.x + d);
        in_reach.joins_z = c.z;
        in_reach.xs[0] = cells.wrap_x(in_reach.joins_x + d);
        in_reach.columns = 1;
        in_reach.rows = static_cast<std::uint8_t>(rows_around(c.z, in_reach.zs));
      } else {
        const std::int32_t d = q.crossing == Crossing::ZPlus ? 1 : -1;
        in_reach.joins_x = c.x;
        in_reach.joins_z = cells.wrap_z(c.z + d);
        in_reach.zs[0] = cells.wrap_z(in_reach.joins_z + d);
        in_reach.rows = 1;
        in_reach.columns = static_cast<std::uint8_t>(columns_around(c.x, in_reach.xs));
      }
      return in_reach;
    }
    case Crossing::LineUp:
    case Crossing::LineDown:
    case Crossing::Wall: return cells_around(c);
    default: return {};
  }
}

template <Rules R>
std::int32_t EventLoopOf<R>::coming_partner(std::size_t s) const {
  const Prediction& q = p.pred[s];
  return q.collision_time <= q.crossing_time ? q.partner : -1;
}

template <Rules R>
void EventLoopOf<R>::prefetch_records(const LookAhead::Stencil& c) const {
  cells.prefetch({c.xs.data(), c.columns}, {c.zs.data(), c.rows});
}

template <Rules R>
void EventLoopOf<R>::prefetch_members(const LookAhead::Stencil& c) const {
  cells.for_each_member({c.xs.data(), c.columns}, {c.zs.data(), c.rows},
                        [&](std::int32_t j) { prefetch_line(&p.kin[static_cast<std::size_t>(j)]); });
}

// The next link of an upcoming event's chain. Link k reads only what link
// k - 1 asked for a round before (and so, by now, is in cache).
template <Rules R>
void EventLoopOf<R>::prefetch_link(LookAhead::Event& e) {
  const std::size_t s = e.slot;
  switch (e.done++) {
    case 0:
      prefetch_line(&p.kin[s]);
      prefetch_object(p.pred[s]);
      queue.prefetch(s);
      break;
    case 1:
      e.own = cells_scanned(s);
      prefetch_records(e.own);
      if (e.own.crossing) {  // the records it leaves and joins
        cells.prefetch({&p.kin[s].cx, 1}, {&p.kin[s].cz, 1});
        cells.prefetch({&e.own.joins_x, 1}, {&e.own.joins_z, 1});
      }
      queue.prefetch_neighbours(s);
      lines.prefetch(s);
      if constexpr (R.rotation) prefetch_object(spins.spin[s]);
      e.partner = coming_partner(s);
      if (e.partner >= 0) {
        const auto j = static_cast<std::size_t>(e.partner);
        prefetch_line(&p.kin[j]);
        queue.prefetch(j);
        prefetch_line(&p.mass[s]);
        prefetch_line(&p.last_collision[s]);
        prefetch_object(p.last_contact[s]);
      }
      break;
    case 2:
      prefetch_members(e.own);
      if (e.partner >= 0) {
        const auto j = static_cast<std::size_t>(e.partner);
        e.partners = cells_around({p.kin[j].cx, p.kin[j].cz});
        prefetch_records(e.partners);
        prefetch_object(p.pred[j]);
        prefetch_line(&p.mass[j]);
        prefetch_line(&p.last_collision[j]);
        prefetch_object(p.last_contact[j]);
        queue.prefetch_neighbours(j);
        lines.prefetch(j);
        if constexpr (R.rotation) prefetch_object(spins.spin[j]);
      }
      break;
    case 3:
      if (e.partner >= 0) prefetch_members(e.partners);
      break;
    default: break;
  }
}

template <Rules R>
void EventLoopOf<R>::look_ahead(std::size_t s) {
  const std::size_t at = ahead.find(static_cast<std::uint32_t>(s));
  ++ahead.events_by_links[at < ahead.count ? ahead.pool[ahead.places[at]].done : 0];
  std::array<std::uint32_t, LookAhead::remembered> slots;
  const std::size_t seen = queue.peek(slots.data(), ahead.depth + LookAhead::spare);
  // Pool places in use: by the events of the last round (until this round
  // is built) and by this round's.
  std::uint32_t old_used = 0, used = 0;
  for (std::size_t k = 0; k < ahead.count; ++k) old_used |= 1u << ahead.places[k];
  std::array<std::uint8_t, LookAhead::remembered> places;
  std::size_t count = 0, from = 0;
  for (std::size_t k = 0; k < seen; ++k) {
    const std::uint32_t u = slots[k];
    if (u >= n) continue;  // a scheduled event: nothing to fetch
    std::uint8_t place;
    if (const std::size_t known = ahead.find(u, from); known < ahead.count) {
      place = ahead.places[known];
      from = known + 1;
    } else {
      // At most `remembered` places in use by each round: a free one exists.
      place = static_cast<std::uint8_t>(std::countr_zero(~(old_used | used)));
      assert(place < ahead.pool.size());
      ahead.pool[place].slot = u;
      ahead.pool[place].done = 0;
    }
    used |= 1u << place;
    if (count < ahead.depth && ahead.pool[place].done < LookAhead::links) prefetch_link(ahead.pool[place]);
    slots[count] = u;
    places[count] = place;
    ++count;
  }
  ahead.slots = slots;
  ahead.places = places;
  ahead.count = count;
}

template <Rules R>
RunStatus EventLoopOf<R>::run(double until, const RunCallbacks& callbacks) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const double wall_before = stats.wall_seconds;
  auto last_report = start, last_checkpoint = start;
  clock_events.stop_at(until);
  reschedule(Scheduled::End);
  RunStatus status = RunStatus::Completed;
  ahead.depth = look_ahead_asked >= 0 ? std::min(static_cast<std::size_t>(look_ahead_asked), LookAhead::max_depth)
                                      : (n >= look_ahead_from ? look_ahead_default : 0);
  ahead.count = 0;
  queue.defer_inserts(ahead.depth > 0);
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
      if (ahead.depth > 0) look_ahead(s);
      resolve_particle(s);
      if (++events_since_reorigin >= reorigin_every) {
        if (collapsing()) {
          status = RunStatus::Collapsed;
          break;
        }
        reorigin();
        ahead.count = 0;  // the particles may have been renumbered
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

}  // namespace granmovie::sim
