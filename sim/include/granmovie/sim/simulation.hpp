#pragma once
// Simulation: the exact event-driven dynamics of the paper's model.
//
// Disks fly freely between events. Four kinds of event come from particles —
// a pair collision (Eq. 1), a linked-cell crossing (bookkeeping only), a
// reservoir-line crossing (Eq. 2) and a crossing of a passive band line — and
// four are scheduled: frame, profile sample, series sample, end. Results are a
// pure function of the scene (and its seed): the same scene gives the same
// bits. The engine's design is described in src/event_loop.hpp.

#include <Eigen/Core>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "granmovie/frame.hpp"
#include "granmovie/sim/observables.hpp"
#include "granmovie/sim/run_stats.hpp"
#include "granmovie/sim/scene.hpp"

namespace granmovie::sim {

struct Progress {
  double time = 0, end_time = 0;  // s, simulated
  RunStats stats;                 // so far; wall_seconds = elapsed
};

// What a run reports while it goes. Any callback may be empty.
struct RunCallbacks {
  std::function<void(const Frame&)> frame;
  std::function<void(const Progress&)> progress;  // about twice a second of wall time
  const std::atomic<bool>* stop = nullptr;        // set to stop the run early
  // Called between two events every checkpoint_interval seconds of wall time
  // (0: never), where save_state() may be called.
  std::function<void()> checkpoint;
  double checkpoint_interval = 0;  // s, wall time
};

// Collapsed: inelastic collapse (see CollapseReport); the run stops there.
enum class RunStatus { Completed, Stopped, Collapsed };

// Inelastic collapse: a group of disks colliding ever more often, so that
// collisions per unit simulated time diverge and the clock stalls. Detected
// once per re-origin window (8N + 4096 events) from the mean free path over
// the window, sum_i |v_i| dt / (2 collisions): a gas, however dense, keeps it
// at a fair fraction of the gaps between disks (about 0.03 diameters at area
// fraction 0.8); a collapse drives it to zero geometrically.
struct CollapseReport {
  double time = 0;                // s, when it was detected
  std::int64_t collisions = 0;    // in the window
  double window = 0;              // s, simulated time the window spanned
  double free_path = 0;           // over the window, in units of the smallest radius
  double initial_free_time = 0;   // s, Enskog's mean free time of the initial state (a scale for tc)
};

class Simulation {
 public:
  // Builds the initial state (random placement, Maxwellian velocities) from the scene.
  explicit Simulation(const Scene& scene);
  // Starts from given positions and velocities (tests, restarts). Species per
  // particle; radius (m) per particle, or empty: each its species' radius
  // (nothing is drawn for a species with a spread).
  Simulation(const Scene& scene, std::vector<Eigen::Vector2d> position, std::vector<Eigen::Vector2d> velocity,
             std::vector<std::int32_t> species, std::vector<double> radius = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Runs to the scene's end time (warm-up + duration).
  RunStatus run(const RunCallbacks& callbacks = {});
  // Runs until the given simulated time (s), or fewer if the scene ends first.
  RunStatus run_until(double time, const RunCallbacks& callbacks = {});

  std::size_t size() const;
  double time() const;  // s, simulated
  const RunStats& stats() const;
  // Filled when run() returned Collapsed.
  const CollapseReport& collapse() const;
  // All particles at the current time (positions wrapped into the box).
  Frame frame() const;
  double kinetic_energy() const;                    // sum m v^2 / 2, mass-unit (m/s)^2
  std::vector<double> species_temperature() const;  // <m v^2 / 2> per species
  // Rough disks: <I w^2> per species (one rotational degree of freedom);
  // empty for smooth disks.
  std::vector<double> species_rotational_temperature() const;
  Eigen::Vector2d momentum() const;
  double mass(std::size_t particle) const;
  double radius(std::size_t particle) const;
  // Smallest (distance / (a_i + a_j)) over all pairs, by brute force (tests).
  double min_contact_ratio() const;

  Profiles profiles() const;  // empty (bins = 0) without [profiles]
  const Series& series() const;

  // The event loop's prefetch pipeline (for benchmarks; it changes no
  // result): how many upcoming events it works on ahead of time, 0 for none
  // (the default is chosen from N when a run starts), and the particle events
  // so far by how many links of their chain of loads it had asked for when
  // they came due (index 0: not foreseen).
  void set_look_ahead(std::size_t depth);
  std::vector<std::int64_t> look_ahead_events() const;

  // Checkpoints: the whole state as bytes (between two events: call it from a
  // callback of run(), or after run() returned), and a simulation of the same
  // scene from them, which goes on exactly, to the bit, as this one would.
  // Throws SimulationError for bytes that are not a state of this scene.
  std::vector<std::byte> save_state() const;
  static std::unique_ptr<Simulation> restore(const Scene& scene, const std::vector<std::byte>& state);

 private:
  struct Impl;
  explicit Simulation(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace granmovie::sim
