// EventLoop: the state of a run and its cold half, shared by the loops of
// every set of Rules (event_loop.hpp): the set-up, frames and samples, the
// scheduled events, the collapse watch and the clock re-origin.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "event_loop.hpp"
#include "granmovie/sim/error.hpp"

namespace granmovie::sim {

using Eigen::Vector2d;

namespace {

PeriodicBox periods_of(const Scene& s) {
  const double none = std::numeric_limits<double>::infinity();
  return {s.boundary_x == Boundary::Walls ? none : s.width, s.boundary_z == Boundary::Walls ? none : s.height};
}

}  // namespace

RadiusExtent radius_extent(const Scene& scene, const Particles& p) {
  if (!scene.has_size_spread()) return {scene.smallest_radius(), scene.largest_radius()};
  // The drawn radii of the species with a spread, the others' own radius.
  RadiusExtent e{std::numeric_limits<double>::infinity(), 0.0};
  for (const auto& s : scene.species)
    if (!s.has_spread()) e = {std::min(e.smallest, s.radius), std::max(e.largest, s.radius)};
  for (std::size_t i = 0; i < p.size(); ++i)
    if (scene.species[static_cast<std::size_t>(p.species[i])].has_spread())
      e = {std::min(e.smallest, p.kin[i].radius), std::max(e.largest, p.kin[i].radius)};
  return e;
}

EventLoop::EventLoop(const Scene& s, std::vector<Vector2d> position, std::vector<Vector2d> velocity,
                     std::vector<std::int32_t> species, std::vector<double> radius)
    : scene(s), box{s.width, s.height}, n(position.size()), queue(position.size() + scheduled_kinds),
      rng(s.seed ^ 0x9e3779b97f4a7c15ULL), clock_events(scene), images(periods_of(s)),
      flight{Vector2d(s.gravity[0], s.gravity[1])}, walls(s) {
  if (velocity.size() != n || species.size() != n || !(radius.empty() || radius.size() == n))
    throw SimulationError("Simulation: positions, velocities, species and radii differ in length");
  p.kin.resize(n);
  p.mass.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(species[i]);
    if (k >= scene.species.size()) throw SimulationError("Simulation: species index out of range");
    const double a = radius.empty() ? scene.species[k].radius : radius[i];
    if (!(a > 0 && std::isfinite(a))) throw SimulationError("Simulation: a radius that is not a positive number");
    p.kin[i] = {box.wrap(position[i]), velocity[i], 0.0, a, 0, 0, 0, 0};
    p.mass[i] = scene.disk_mass(k, a);
  }
  p.species = std::move(species);
  p.id.resize(n);
  for (std::size_t i = 0; i < n; ++i) p.id[i] = static_cast<std::int32_t>(i);
  p.index_of = p.id;
  p.last_collision.assign(n, -never);
  p.pred.assign(n, Prediction{});
  p.last_contact.assign(n, LastContact{});
  const RadiusExtent extent = radius_extent(scene, p);
  cells = CellGrid(box, 2.0 * extent.largest, n, extent.smallest);
  for (std::size_t i = 0; i < n; ++i) insert(i, cells.cell_of(p.kin[i].r));
  if (scene.has_rotation()) start_spins();
  std::vector<double> z(n);
  for (std::size_t i = 0; i < n; ++i) z[i] = p.kin[i].r.y();
  lines = ReservoirLines(scene, z);
  const auto species_count = static_cast<int>(scene.species.size());
  if (scene.profiles) profile = ProfileAccumulator(*scene.profiles, species_count, scene.duration, box.height);
  const bool tracking = scene.series_interval.has_value();
  series = SeriesRecorder(species_count, tracking, tracking ? p.total_kinetic_energy() : 0.0, scene.has_walls(),
                          scene.has_gravity());
  // Re-origin after a few events per particle: times then stay within some
  // mean free times of zero, and the O(N) shift costs nothing on average.
  reorigin_every = 8 * static_cast<std::int64_t>(n) + 4096;
  collapse = CollapseDetector(extent.smallest, initial_free_time(), scene.has_gravity() ? scene.tc : 0.0,
                              static_cast<double>(n));
}

EventLoop::EventLoop(const Scene& s, Restored)
    : scene(s), box{s.width, s.height}, n(static_cast<std::size_t>(s.particle_count())), queue(n + scheduled_kinds),
      rng(0), clock_events(scene), images(periods_of(s)), flight{Vector2d(s.gravity[0], s.gravity[1])}, walls(s) {
  if (scene.has_rotation()) set_tangential_law();
}

void EventLoop::set_tangential_law() {
  tangential_law = {scene.tangential_restitution, scene.friction.value_or(never)};
}

// The spins of rough disks at the start: w from the Maxwellian at the
// initial rotational temperature (I w^2 on average; by default the
// translational one: equipartition), orientations uniform in [0, 2 pi). They come from a generator
// of their own, so that a rough scene starts from the positions and
// velocities of the same scene with smooth disks.
void EventLoop::start_spins() {
  set_tangential_law();
  Rng spin_rng(scene.seed ^ 0x5851f42d4c957f2dULL);
  const double rotational_temperature = scene.initial_rotational_temperature.value_or(scene.initial_temperature);
  spins.spin.resize(n);
  spins.inertia.resize(n);
  // A state with spins (a run file of rough disks) goes on with them, unless
  // the scene names its own rotational temperature.
  const GivenState* given = scene.initial_state ? &*scene.initial_state : nullptr;
  const bool given_spins = given && !scene.initial_rotational_temperature && given->angular_velocity.size() == n &&
                           given->orientation.size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    spins.inertia[i] = scene.species[static_cast<std::size_t>(p.species[i])].inertia;
    spins.spin[i].omega = std::sqrt(rotational_temperature / body(i).moment()) * spin_rng.normal();
    spins.spin[i].phi = std::remainder(2.0 * std::numbers::pi * spin_rng.uniform(), 2.0 * std::numbers::pi);
    if (given_spins) {
      spins.spin[i].omega = given->angular_velocity[i];
      spins.spin[i].phi = std::remainder(given->orientation[i], 2.0 * std::numbers::pi);
    }
  }
}

std::vector<double> EventLoop::species_rotational_temperature() const {
  std::vector<double> sum(scene.species.size(), 0.0), count(scene.species.size(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(p.species[i]);
    sum[k] += body(i).moment() * spins.spin[i].omega * spins.spin[i].omega;
    count[k] += 1;
  }
  for (std::size_t k = 0; k < sum.size(); ++k)
    sum[k] = count[k] > 0 ? sum[k] / count[k] : std::numeric_limits<double>::quiet_NaN();
  return sum;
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

void EventLoop::reschedule(Scheduled kind) {
  const double t = clock_events.next(kind);
  queue.update(n + static_cast<std::size_t>(kind), t == never ? never : t - origin);
}

Vector2d EventLoop::position_now(std::size_t i) const {
  return scene.has_gravity() ? flight.position_at(p.kin[i], now) : p.position_at(i, now);
}

Vector2d EventLoop::velocity_now(std::size_t i) const {
  return scene.has_gravity() ? flight.velocity_at(p.kin[i], now) : p.kin[i].v;
}

double EventLoop::total_kinetic_energy_now() const {
  if (!scene.has_gravity()) return p.total_kinetic_energy();
  double e = 0;
  for (std::size_t i = 0; i < n; ++i) e += 0.5 * p.mass[i] * velocity_now(i).squaredNorm();
  return e;
}

std::vector<double> EventLoop::species_temperature_now() const {
  if (!scene.has_gravity()) return p.species_temperature(scene.species.size());
  Particles now_particles = p;  // a copy at now (cold: samples only)
  for (std::size_t i = 0; i < n; ++i) now_particles.kin[i].v = velocity_now(i);
  return now_particles.species_temperature(scene.species.size());
}

Vector2d EventLoop::momentum_now() const {
  if (!scene.has_gravity()) return p.momentum();
  Vector2d total = Vector2d::Zero();
  for (std::size_t i = 0; i < n; ++i) total += p.mass[i] * velocity_now(i);
  return total;
}

double EventLoop::potential_energy_now() const {
  double e = 0;
  for (std::size_t i = 0; i < n; ++i) e -= p.mass[i] * flight.g.dot(box.wrap(position_now(i)));
  return e;
}

Frame EventLoop::make_frame() const {
  Frame f;
  f.time = origin + now;
  f.box = {box.width, box.height};
  f.position.resize(n);
  f.velocity.resize(n);
  f.species.resize(n);
  for (std::size_t i = 0; i < n; ++i) {  // in the particles' own numbering (id)
    const Vector2d r = box.wrap(position_now(i));
    const Vector2d v = velocity_now(i);
    const auto at = static_cast<std::size_t>(p.id[i]);
    f.position[at] = {r.x(), r.y()};
    f.velocity[at] = {v.x(), v.y()};
    f.species[at] = p.species[i];
  }
  if (!spins.empty()) {
    f.angular_velocity.resize(n);
    f.orientation.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto at = static_cast<std::size_t>(p.id[i]);
      f.angular_velocity[at] = spins.spin[i].omega;
      f.orientation[at] = spins.orientation_at(i, now);
    }
    for (const auto& s : scene.species) f.species_inertia.push_back(s.inertia);
  }
  for (const auto& s : scene.species) f.species_radius.push_back(s.radius);
  for (std::size_t k = 0; k < scene.species.size(); ++k) f.species_mass.push_back(scene.species_mass(k));
  if (scene.has_size_spread()) {  // each disk its own radius and mass
    f.disk_radius.resize(n);
    f.disk_mass.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto at = static_cast<std::size_t>(p.id[i]);
      f.disk_radius[at] = p.kin[i].radius;
      f.disk_mass[at] = p.mass[i];
    }
  }
  for (const auto& r : scene.reservoirs) f.reservoir_z.push_back(r.z);
  f.walls = scene.frame_walls(origin + now);
  return f;
}

void EventLoop::sample_profiles() {
  const bool gravity = scene.has_gravity();
  for (std::size_t i = 0; i < n; ++i) {
    const double energy = gravity ? 0.5 * p.mass[i] * velocity_now(i).squaredNorm() : p.kinetic_energy(i);
    const double z = PeriodicBox::wrap(position_now(i).y(), box.height);
    profile.add(p.species[i], z, energy);
    if (!spins.empty()) profile.add_rotation(p.species[i], z, body(i).moment() * spins.spin[i].omega * spins.spin[i].omega);
  }
  profile.finish_sample();
  ++stats.profile_samples;
}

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
      series.sample(record, now, origin, record ? species_temperature_now() : std::vector<double>{}, stats.collisions,
                    box.area(), total_kinetic_energy_now(),
                    record && scene.has_gravity() ? potential_energy_now() : 0.0);
      if (record) ++stats.series_samples;
      if (record && !spins.empty()) series.sample_rotation(species_rotational_temperature());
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
  if (scene.has_gravity()) {
    for (std::size_t i = 0; i < n; ++i) speed_sum += velocity_now(i).norm();
  } else {
    for (std::size_t i = 0; i < n; ++i) speed_sum += p.kin[i].v.norm();
  }
  return collapse.check(contacts(), speed_sum, now, origin + now);
}

void EventLoop::reorigin() {
  collapse.restart(contacts());
  const double dt = now;
  for (std::size_t i = 0; i < n; ++i) {
    p.kin[i].t -= dt;
    p.last_collision[i] -= dt;
    p.pred[i].collision_time -= dt;
    p.pred[i].crossing_time -= dt;
  }
  series.shift(dt);
  if (!spins.empty()) spins.shift(dt);
  origin += dt;
  now = 0;
  if (!walls.empty()) walls.set_origin(origin);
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

std::vector<std::int64_t> EventLoop::species_counts() const {
  std::vector<std::int64_t> counts;
  for (const auto& s : scene.species) counts.push_back(s.count);
  return counts;
}

}  // namespace granmovie::sim
