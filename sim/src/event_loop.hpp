#pragma once
// EventLoop: the state of a simulation and its event loop — predictions and
// resolutions of every event kind, and the clock re-origin. Private to
// granmovie::sim; Simulation is its public face.
//
// Design, after Lubachevsky and after Smallenburg's EDMD:
//  - one pending event per particle: the earliest of its best collision and
//    its next crossing (cell edge or band line), kept in the calendar
//    EventQueue with one slot per particle and one per scheduled kind;
//  - local clocks: a particle is advanced only when an event touches it;
//  - stale predictions are found by counters: a particle's counter grows
//    whenever its trajectory changes, and a predicted collision stores the
//    partner's counter; a mismatch when it comes due means "re-predict";
//  - a cell crossing keeps the particle's collision prediction and scans only
//    the cells that came into its neighbourhood;
//  - the clock is re-origined every few events per particle, so that times
//    stay small and keep their precision in arbitrarily long runs.
// The rules of the model live in their own files: pair collisions and the TC
// model (collision.hpp), the reservoir lines and Eqs. 2-4 (reservoir_lines),
// the linked cells (cell_grid), the periodic box (periodic_box.hpp), the
// scheduled events (schedule.hpp), the accumulators (profile_accumulator,
// series_recorder) and the collapse watch (collapse_detector).
//
// Cost per event: one queue update, and for a collision or a cell crossing a
// scan of the 3x3 (or, after a crossing, the 3 new) neighbouring cells.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "cell_grid.hpp"
#include "collapse_detector.hpp"
#include "granmovie/sim/event_queue.hpp"
#include "granmovie/sim/random.hpp"
#include "granmovie/sim/simulation.hpp"
#include "particles.hpp"
#include "periodic_box.hpp"
#include "profile_accumulator.hpp"
#include "reservoir_lines.hpp"
#include "schedule.hpp"
#include "series_recorder.hpp"

namespace granmovie::sim {

struct EventLoop {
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

  EventLoop(const Scene& s, std::vector<Eigen::Vector2d> position, std::vector<Eigen::Vector2d> velocity,
            std::vector<std::int32_t> species);

  Frame make_frame() const;

  RunStatus run(double until, const RunCallbacks& callbacks);

  std::vector<std::int64_t> species_counts() const;

  // --- predictions, resolutions, the clock ----------------------------------------

  double initial_free_time() const;

  void insert(std::size_t i, CellGrid::Cell c);

  void remove(std::size_t i);

  // Best contact of particle i (at now) with the candidates, with the members
  // of the cells (x, z) for x in xs and z in zs, or with those of the cells
  // around c; best and partner are kept unless a candidate comes strictly
  // earlier.
  void scan(std::size_t i, std::span<const std::int32_t> candidates, double& best, std::int32_t& partner);
  void scan_cells(std::size_t i, std::span<const std::int32_t> xs, std::span<const std::int32_t> zs, double& best,
                  std::int32_t& partner);
  void scan_neighbourhood(std::size_t i, CellGrid::Cell c, double& best, std::int32_t& partner);
  std::vector<std::int32_t> candidates;  // scratch for scan_cells
  std::vector<double> times;             // scratch for scan

  void set_collision(std::size_t i, double dt, std::int32_t partner);

  // The next cell edge or band line the particle reaches.
  void predict_crossing(std::size_t i);

  // Everything about particle i anew; i must be at now.
  void predict(std::size_t i);

  // Every change of a velocity is a trajectory change: the counter moves, so
  // predictions made with the old velocity, and the particle's last contact,
  // are no longer trusted.
  void change_velocity(std::size_t i, const Eigen::Vector2d& v);

  void resolve_collision(std::size_t i, std::size_t j);

  // Eq. (2) right after a collision, near a reservoir line.
  void kick_near_line(std::size_t i);

  void resolve_cell_crossing(std::size_t i, Crossing what);

  void resolve_line_crossing(std::size_t i, Crossing what);

  void reschedule(Scheduled kind);

  void sample_profiles();

  // Returns true at the end (or at a requested stop).
  bool resolve_scheduled(Scheduled kind, const RunCallbacks& callbacks);

  bool collapsing();

  void reorigin();

  // The particle event of slot s, due now.
  void resolve_particle(std::size_t s);

  struct Restored {};
  EventLoop(const Scene& s, Restored);  // the scene's parts only; restore() fills in the rest
  // The queue anew from the predictions and the schedule (after a restore).
  void rebuild_queue();

  void renumber();

  void schedule(std::size_t i) { queue.update(i, std::min(p.pred[i].collision_time, p.pred[i].crossing_time)); }
};

}  // namespace granmovie::sim
