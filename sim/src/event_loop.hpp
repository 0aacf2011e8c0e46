#pragma once
// EventLoop: the state of a simulation and its event loop — predictions and
// resolutions of every event kind, and the clock re-origin. Private to
// granmovie::sim; Simulation is its public face.
//
// Design, after Lubachevsky and after Smallenburg's EDMD:
//  - one pending event per particle: the earliest of its best collision and
//    its next crossing (cell edge, band line or wall), kept in the calendar
//    EventQueue with one slot per particle and one per scheduled kind;
//  - local clocks: a particle is advanced only when an event touches it;
//  - stale predictions are found by counters: a particle's counter grows
//    whenever its trajectory changes, and a predicted collision stores the
//    partner's counter; a mismatch when it comes due means "re-predict";
//  - a cell crossing keeps the particle's collision prediction and scans only
//    the cells that came into its neighbourhood;
//  - the clock is re-origined every few events per particle, so that times
//    stay small and keep their precision in arbitrarily long runs;
//  - from look_ahead_from disks on, a look-ahead (look_ahead.hpp) prefetches
//    the chains of loads of the next few events one link per event, so that
//    their waits for memory overlap; it only reads, and runs the same bits.
// The rules of the model live in their own files: pair collisions and the TC
// model (collision.hpp), the reservoir lines and Eqs. 2-4 (reservoir_lines),
// the linked cells (cell_grid), the periodic box (periodic_box.hpp), walls
// (walls, wall_contact_root), parabolic flight under gravity
// (parabolic_flight.hpp), the scheduled events (schedule.hpp), the
// accumulators (profile_accumulator, series_recorder) and the collapse watch
// (collapse_detector).
//
// Model only what a scene asks for: the hot half of the loop (predictions and
// resolutions, EventLoopOf) is compiled once per set of Rules — walls or not,
// gravity or not — and the set is chosen when the run is set up
// (make_event_loop). The paper's box (no walls, no gravity) runs the code it
// always ran, without a test for walls or gravity in any event; the state and
// the cold half (frames, samples, re-origin, checkpoints) are shared
// (EventLoop, event_loop_state.cpp).
//
// Cost per event: one queue update, and for a collision or a cell crossing a
// scan of the 3x3 (or, after a crossing, the 3 new) neighbouring cells; with
// walls, the contact time with each wall at every prediction of a crossing.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "cell_grid.hpp"
#include "collapse_detector.hpp"
#include "granmovie/sim/event_queue.hpp"
#include "granmovie/sim/random.hpp"
#include "granmovie/sim/simulation.hpp"
#include "look_ahead.hpp"
#include "particles.hpp"
#include "parabolic_flight.hpp"
#include "periodic_box.hpp"
#include "profile_accumulator.hpp"
#include "reservoir_lines.hpp"
#include "schedule.hpp"
#include "series_recorder.hpp"
#include "spins.hpp"
#include "walls.hpp"

namespace granmovie::sim {

// What a scene asks of the engine beyond the paper's box.
struct Rules {
  bool walls = false;     // a side closed by walls
  bool gravity = false;   // parabolic flight
  bool rotation = false;  // rough disks that spin (spins.hpp)
};

// The state of a run and the events that do not depend on the Rules.
struct EventLoop {
  virtual ~EventLoop() = default;
  EventLoop(const EventLoop&) = delete;
  EventLoop& operator=(const EventLoop&) = delete;

  // Runs until the absolute time `until` (or the scene's end).
  virtual RunStatus run(double until, const RunCallbacks& callbacks) = 0;

  // For checkpoints (checkpoint.cpp): the whole state as bytes, and the event
  // loop those bytes describe, which goes on exactly as the saved one would.
  std::vector<std::byte> save() const;
  // On a loop made with the Restored tag: the state of `save` (throws
  // SimulationError for bytes that do not describe a state of this scene).
  void restore(const std::vector<std::byte>& state);

  Scene scene;
  PeriodicBox box;
  std::size_t n = 0;
  Particles p;
  CellGrid cells;
  ReservoirLines lines;
  EventQueue queue;
  Rng rng;

  double now = 0;     // s, local clock
  double origin = 0;  // s, absolute time of now = 0
  std::int64_t events_since_reorigin = 0;
  std::int64_t reorigin_every = 0;
  static constexpr std::size_t renumber_from = 65536;  // disks
  static constexpr std::int64_t renumber_every = 2;     // re-origins
  std::vector<std::int32_t> cell_order;                 // cells along the Z-order curve
  RunStats stats;
  CollapseDetector collapse;

  Schedule clock_events;  // frames, samples and the end (queue slots n, n + 1, ...)

  ProfileAccumulator profile;
  SeriesRecorder series;

  // Beyond the paper's box (after the paper's state, whose layout the
  // paper's scenes keep). The periods of the minimum image: the box's sides,
  // infinite along a side closed by walls (no image there).
  PeriodicBox images;
  ParabolicFlight flight;  // g = 0 without gravity
  Walls walls;
  // Rough disks only (Scene::has_rotation; empty otherwise): each disk's
  // spin, and the pairs' tangential law.
  Spins spins;
  TangentialLaw tangential_law;
  DiskBody body(std::size_t i) const { return {p.mass[i], p.kin[i].radius, spins.inertia[i]}; }
  // <I w^2> per species (NaN for an empty species): one rotational degree of
  // freedom, so equipartition reads it equal to the translational temperature.
  std::vector<double> species_rotational_temperature() const;
  void start_spins();
  void set_tangential_law();

  // The prefetch pipeline over the next events (look_ahead.hpp): its depth
  // as asked for (-1: chosen from N when a run starts), and its state. It is
  // not part of a checkpoint: it changes no result. Below look_ahead_from
  // disks the engine's arrays sit in this machine's cache and the pipeline's
  // own work would cost more than the waits it hides (measured: 0.87-0.91x
  // at N = 12,960, 1.28-1.34x at 20,736, docs/performance.md); 3 events in
  // flight beat 2 (by 1.2x) and 4 (by 1.04x) at N = 129,600.
  static constexpr std::size_t look_ahead_from = 20000;  // disks
  static constexpr std::size_t look_ahead_default = 3;   // events
  int look_ahead_asked = -1;
  LookAhead ahead;

  Frame make_frame() const;

  std::vector<std::int64_t> species_counts() const;

  // A particle where it is at now, and its velocity then (with gravity the
  // stored velocity is that of the particle's own clock); read only.
  Eigen::Vector2d position_now(std::size_t i) const;
  Eigen::Vector2d velocity_now(std::size_t i) const;
  double total_kinetic_energy_now() const;
  std::vector<double> species_temperature_now() const;
  Eigen::Vector2d momentum_now() const;
  // -sum m g.r (mass-unit m^2/s^2), the zero at the box's origin.
  double potential_energy_now() const;

  double initial_free_time() const;

  // (Inline, with the others the hot half calls: it lives in another file.)
  void insert(std::size_t i, CellGrid::Cell c) {
    p.kin[i].cx = c.x;
    p.kin[i].cz = c.z;
    p.kin[i].slot = cells.insert(static_cast<std::int32_t>(i), cells.index(c));
  }
  void remove(std::size_t i) {
    const std::int32_t moved = cells.remove(cells.index(p.kin[i].cx, p.kin[i].cz), p.kin[i].slot);
    if (moved >= 0) p.kin[static_cast<std::size_t>(moved)].slot = p.kin[i].slot;
  }

  void set_collision(std::size_t i, double dt, std::int32_t partner) {
    Prediction& q = p.pred[i];
    q.partner = partner;
    if (partner < 0) {
      q.collision_time = never;
      return;
    }
    q.collision_time = now + dt;
    q.partner_counter = p.kin[static_cast<std::size_t>(partner)].counter;
  }

  // Every change of a velocity is a trajectory change: the counter moves, so
  // predictions made with the old velocity, and the particle's last contact,
  // are no longer trusted.
  void change_velocity(std::size_t i, const Eigen::Vector2d& v) {
    if (series.tracking()) series.change_energy(now, 0.5 * p.mass[i] * (v.squaredNorm() - p.kin[i].v.squaredNorm()));
    p.kin[i].v = v;
    ++p.kin[i].counter;
  }

  void reschedule(Scheduled kind);
  void sample_profiles();
  // Returns true at the end (or at a requested stop).
  bool resolve_scheduled(Scheduled kind, const RunCallbacks& callbacks);
  bool collapsing();
  // Collisions with disks and walls, what the collapse watch counts.
  std::int64_t contacts() const { return stats.collisions + stats.wall_collisions; }
  void reorigin();

  // The queue anew from the predictions and the schedule (after a restore).
  void rebuild_queue();
  void renumber();
  void schedule(std::size_t i) { queue.update(i, std::min(p.pred[i].collision_time, p.pred[i].crossing_time)); }

  struct Restored {};

 protected:
  // Everything but the particles' predictions, which the Rules' loop makes.
  // radius: m, per particle; empty = each its species' radius.
  EventLoop(const Scene& s, std::vector<Eigen::Vector2d> position, std::vector<Eigen::Vector2d> velocity,
            std::vector<std::int32_t> species, std::vector<double> radius);
  EventLoop(const Scene& s, Restored);  // the scene's parts only; restore() fills in the rest
};

// The predictions and resolutions of every event kind, for one set of Rules.
template <Rules R>
struct EventLoopOf final : EventLoop {
  EventLoopOf(const Scene& s, std::vector<Eigen::Vector2d> position, std::vector<Eigen::Vector2d> velocity,
              std::vector<std::int32_t> species, std::vector<double> radius);
  EventLoopOf(const Scene& s, Restored tag) : EventLoop(s, tag) {}

  RunStatus run(double until, const RunCallbacks& callbacks) override;

  // Free flight of particle i to now: straight, or parabolic.
  void advance(std::size_t i) {
    if constexpr (R.gravity) flight.advance(p.kin[i], now);
    else p.advance(i, now);
  }
  const PeriodicBox& periods() const {
    if constexpr (R.walls) return images;
    else return box;
  }

  // Best contact of particle i (at now) with the candidates, with the members
  // of the cells (x, z) for x in xs and z in zs, or with those of the cells
  // around c; best and partner are kept unless a candidate comes strictly
  // earlier.
  void scan(std::size_t i, std::span<const std::int32_t> candidates, double& best, std::int32_t& partner);
  void scan_cells(std::size_t i, std::span<const std::int32_t> xs, std::span<const std::int32_t> zs, double& best,
                  std::int32_t& partner);
  void scan_neighbourhood(std::size_t i, CellGrid::Cell c, double& best, std::int32_t& partner);
  // The columns (rows) of cells within one of x (z): wrapped, or cut at walls.
  std::size_t columns_around(std::int32_t x, std::array<std::int32_t, 3>& out) const;
  std::size_t rows_around(std::int32_t z, std::array<std::int32_t, 3>& out) const;
  std::vector<std::int32_t> candidates;  // scratch for scan_cells
  std::vector<double> times;             // scratch for scan

  // The next cell edge, band line or wall the particle reaches.
  void predict_crossing(std::size_t i);
  // Everything about particle i anew; i must be at now.
  void predict(std::size_t i);

  void resolve_collision(std::size_t i, std::size_t j);
  // Eq. (2) right after a collision, near a reservoir line.
  void kick_near_line(std::size_t i);
  void resolve_cell_crossing(std::size_t i, Crossing what);
  void resolve_line_crossing(std::size_t i, Crossing what);
  void resolve_wall(std::size_t i, WallSide side);
  // The particle event of slot s, due now.
  void resolve_particle(std::size_t s);

  // The prefetch pipeline (look_ahead.hpp): before the event of slot s, each
  // upcoming event advances one link of its chain.
  void look_ahead(std::size_t s);
  void prefetch_link(LookAhead::Event& e);
  // The cells the coming event of slot s will scan, as resolve_particle will
  // choose them from its prediction as it stands (none for an event that
  // scans nothing; on a grid narrower than 3 cells, a crossing's cells
  // around the cell it leaves, a superset's worth of fetching), and its
  // partner if it is a collision (-1 if not).
  LookAhead::Stencil cells_scanned(std::size_t s) const;
  LookAhead::Stencil cells_around(CellGrid::Cell c) const;
  std::int32_t coming_partner(std::size_t s) const;
  void prefetch_records(const LookAhead::Stencil& c) const;
  void prefetch_members(const LookAhead::Stencil& c) const;
};

// The radii (m) that size the cell grid: the smallest and the largest disk
// drawn, or without a spread the species' own (empty species too, as before
// spreads existed, so that such a run keeps its cells to the bit).
struct RadiusExtent {
  double smallest, largest;
};
RadiusExtent radius_extent(const Scene& scene, const Particles& p);

// The event loop of a scene, compiled for its Rules.
// radius: m, per particle; empty = each its species' radius.
std::unique_ptr<EventLoop> make_event_loop(const Scene& s, std::vector<Eigen::Vector2d> position,
                                           std::vector<Eigen::Vector2d> velocity, std::vector<std::int32_t> species,
                                           std::vector<double> radius = {});
std::unique_ptr<EventLoop> make_restored_event_loop(const Scene& s);

}  // namespace granmovie::sim
