#include "granmovie/sim/simulation.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "granmovie/sim/collision.hpp"
#include "granmovie/sim/initial_state.hpp"
#include "granmovie/sim/thermostat.hpp"

namespace granmovie::sim {
namespace {

using Eigen::Vector2d;

// What a particle's next crossing is. Cell crossings are bookkeeping; line
// crossings may be reservoir lines (Eq. 2) or passive band lines.
enum class Crossing : std::uint8_t { None, XMinus, XPlus, ZMinus, ZPlus, LineDown, LineUp };

// Scheduled events occupy the queue slots after the particles, in this order,
// so that at equal times frames and samples come before the end.
enum class Scheduled : std::uint8_t { Frame, Profile, Series, End, Count };

// Hot state of one particle, in one cache line: what a pair prediction reads
// of a neighbour (the first 48 bytes) and what every event of the particle
// itself touches. At large N each event starts with a cache miss on a random
// particle; one line instead of several arrays makes that one miss.
struct alignas(64) Kinematics {
  Vector2d r;              // m, position at the particle's local time t
  Vector2d v;              // m/s
  double t;                // s, local clock (relative to the current origin)
  double radius;           // m
  std::int32_t cx, cz;     // its cell
  std::int32_t slot;       // its place in the cell's member list
  std::uint32_t counter;   // trajectory changes (collisions, reservoir kicks)
};

struct Prediction {
  double collision_time = never;  // s, local clock
  std::int32_t partner = -1;
  std::uint32_t partner_counter = 0;  // the partner's counter when predicted
  double crossing_time = never;
  Crossing crossing = Crossing::None;
};

// The last collision of a particle: with whom, and both counters right after
// it. While neither counter has moved, the pair is separating or (at r = 0)
// sliding apart in exact arithmetic; a "collide now" from rounding between
// them is an artefact, and acting on it would repeat forever, since a collision
// cannot change velocities by less than their rounding.
struct LastContact {
  std::int32_t partner = -1;
  std::uint32_t own_counter = 0, partner_counter = 0;
};

struct Line {
  double z;           // m
  int reservoir;      // index into the scene's reservoirs; -1 for a passive band line
};

struct ProfileAccumulator {
  int species = 0, bins = 0, blocks = 0;
  std::int64_t expected_samples = 0, samples = 0;
  std::vector<double> count, energy;       // [block][species][bin]
  std::vector<std::int64_t> block_samples;  // [block]
  std::size_t index(int block, int k, int bin) const {
    return (static_cast<std::size_t>(block) * static_cast<std::size_t>(species) + static_cast<std::size_t>(k)) *
               static_cast<std::size_t>(bins) +
           static_cast<std::size_t>(bin);
  }
};

double wrap(double x, double length) {
  x = std::fmod(x, length);
  if (x < 0) x += length;
  if (x >= length) x = 0;  // -tiny + length rounds to length
  return x;
}

double mean_and_error(const std::vector<double>& values, double& error) {
  const auto n = static_cast<double>(values.size());
  if (values.empty()) {
    error = std::numeric_limits<double>::quiet_NaN();
    return std::numeric_limits<double>::quiet_NaN();
  }
  double mean = 0;
  for (double v : values) mean += v;
  mean /= n;
  if (values.size() < 2) {
    error = std::numeric_limits<double>::quiet_NaN();
    return mean;
  }
  double var = 0;
  for (double v : values) var += (v - mean) * (v - mean);
  var /= (n - 1);
  error = std::sqrt(var / n);
  return mean;
}

}  // namespace

struct Simulation::Impl {
  Scene scene;
  std::size_t n = 0;
  double width = 0, height = 0;

  std::vector<Kinematics> kin;
  std::vector<double> mass;
  std::vector<std::int32_t> species;
  std::vector<double> last_collision;       // s, local clock (TC model)
  std::vector<Prediction> pred;
  std::vector<LastContact> last_contact;

  // Linked cells: cells no smaller than the largest contact distance, each a
  // fixed-size record [count, members...] (capacity from a packing bound), so
  // a scan reads one contiguous record per cell.
  int nx = 1, nz = 1;
  double cell_w = 0, cell_h = 0;
  int capacity = 0;
  std::size_t stride = 1;  // ints per cell record: count + capacity
  std::vector<std::int32_t> cells;
  std::array<int, 3> off_x{}, off_z{};
  int n_off_x = 0, n_off_z = 0;
  bool partial_scans = false;

  std::vector<Line> lines;        // sorted by z; empty without reservoirs
  std::vector<std::int32_t> band; // band b lies between lines b and b+1 (wrapping)
  std::vector<double> band_kick_width;  // per reservoir, m

  EventQueue queue;
  Rng rng;
  double now = 0;     // s, local clock
  double origin = 0;  // s, absolute time of now = 0
  std::int64_t events_since_reorigin = 0;
  std::int64_t reorigin_every = 0;
  RunStats stats;
  std::int64_t collisions_at_origin = 0;  // stats.collisions at the last re-origin
  double initial_free_time = 0;           // s, Enskog's, at the start (for collapse reports)
  CollapseReport collapse;

  // Scheduled events: the k-th event of a kind is at warmup + k * interval.
  std::array<std::int64_t, static_cast<std::size_t>(Scheduled::Count)> scheduled_index{};
  double stop_at = 0;  // s, absolute; <= scene end

  // Series state.
  bool track_energy = false;
  double energy = 0;           // sum m v^2 / 2, tracked incrementally between samples
  double energy_integral = 0;  // int energy dt since the last series sample
  double energy_time = 0;      // local clock of the last integral update
  double virial = 0;           // sum sigma_ij J_ij since the last series sample
  double series_start = 0;     // local clock of the last series sample
  Series series;

  ProfileAccumulator profile;

  Impl(const Scene& s, std::vector<Vector2d> position, std::vector<Vector2d> velocity,
       std::vector<std::int32_t> species_of)
      : scene(s), n(position.size()), width(s.width), height(s.height),
        queue(position.size() + static_cast<std::size_t>(Scheduled::Count)), rng(s.seed ^ 0x9e3779b97f4a7c15ULL) {
    if (velocity.size() != n || species_of.size() != n)
      throw std::invalid_argument("Simulation: positions, velocities and species differ in length");
    species = std::move(species_of);
    kin.resize(n);
    mass.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(species[i]);
      if (k >= scene.species.size()) throw std::invalid_argument("Simulation: species index out of range");
      kin[i] = {Vector2d(wrap(position[i].x(), width), wrap(position[i].y(), height)), velocity[i], 0.0,
                scene.species[k].radius, 0, 0, 0, 0};
      mass[i] = scene.species_mass(k);
    }
    last_collision.assign(n, -never);
    pred.assign(n, Prediction{});
    last_contact.assign(n, LastContact{});
    setup_cells();
    setup_lines();
    setup_observables();
    // Re-origin after a few events per particle: times then stay within some
    // mean free times of zero, and the O(N) shift costs nothing on average.
    reorigin_every = 8 * static_cast<std::int64_t>(n) + 4096;
    initial_free_time = enskog_free_time();
    for (std::size_t i = 0; i < n; ++i) predict(i);
    for (std::size_t k = 0; k < static_cast<std::size_t>(Scheduled::Count); ++k) reschedule(static_cast<Scheduled>(k));
    stop_at = scene.end_time();
    queue.rebuild();  // fit the calendar to the first predictions
  }

  // --- setup -------------------------------------------------------------

  void setup_cells() {
    const double sigma_max = 2.0 * scene.largest_radius();
    nx = std::max(1, static_cast<int>(width / sigma_max));
    nz = std::max(1, static_cast<int>(height / sigma_max));
    // Keep the cell count reasonable for very dilute gases (cells then hold
    // more than one disk, which costs nothing in correctness).
    const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
    while (static_cast<double>(nx) * nz > max_cells && (nx > 3 || nz > 3)) {
      if (nx > 3) nx = std::max(3, nx / 2);
      if (nz > 3 && static_cast<double>(nx) * nz > max_cells) nz = std::max(3, nz / 2);
    }
    cell_w = width / nx;
    cell_h = height / nz;
    // At most (w + 2 a_min)(h + 2 a_min) / (pi a_min^2) disjoint disks have their centres in a cell.
    const double a_min = scene.smallest_radius();
    const double bound = (cell_w + 2 * a_min) * (cell_h + 2 * a_min) / (std::numbers::pi * a_min * a_min);
    capacity = static_cast<int>(std::min(bound, static_cast<double>(n))) + 2;
    stride = static_cast<std::size_t>(capacity) + 1;
    cells.assign(static_cast<std::size_t>(nx) * static_cast<std::size_t>(nz) * stride, 0);
    auto offsets = [](int count, std::array<int, 3>& off) {
      if (count >= 3) { off = {-1, 0, 1}; return 3; }
      if (count == 2) { off = {0, 1, 0}; return 2; }
      off = {0, 0, 0};
      return 1;
    };
    n_off_x = offsets(nx, off_x);
    n_off_z = offsets(nz, off_z);
    partial_scans = nx >= 3 && nz >= 3;
    for (std::size_t i = 0; i < n; ++i) {
      const int cx = std::min(nx - 1, static_cast<int>(kin[i].r.x() / cell_w));
      const int cz = std::min(nz - 1, static_cast<int>(kin[i].r.y() / cell_h));
      insert(i, cx, cz);
    }
  }

  void setup_lines() {
    if (scene.reservoirs.empty()) return;
    for (std::size_t j = 0; j < scene.reservoirs.size(); ++j) {
      lines.push_back({scene.reservoirs[j].z, static_cast<int>(j)});
      band_kick_width.push_back(scene.collision_band(j));
    }
    std::sort(lines.begin(), lines.end(), [](const Line& a, const Line& b) { return a.z < b.z; });
    // Split every gap longer than half the box by a passive line.
    std::vector<Line> all;
    for (std::size_t b = 0; b < lines.size(); ++b) {
      all.push_back(lines[b]);
      const double lo = lines[b].z;
      const double hi = b + 1 < lines.size() ? lines[b + 1].z : lines.front().z + height;
      if (hi - lo > 0.5 * height) all.push_back({wrap(0.5 * (lo + hi), height), -1});
    }
    std::sort(all.begin(), all.end(), [](const Line& a, const Line& b) { return a.z < b.z; });
    lines = std::move(all);
    band.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) band[i] = band_of(kin[i].r.y());
  }

  std::int32_t band_of(double z) const {
    // The band whose lower line is the last line at or below z (a particle on a line is above it).
    auto it = std::upper_bound(lines.begin(), lines.end(), z, [](double value, const Line& l) { return value < l.z; });
    if (it == lines.begin()) return static_cast<std::int32_t>(lines.size() - 1);
    return static_cast<std::int32_t>(it - lines.begin() - 1);
  }

  void setup_observables() {
    const auto species_count = static_cast<int>(scene.species.size());
    if (scene.profiles) {
      profile.species = species_count;
      profile.bins = scene.profiles->bins;
      profile.expected_samples = static_cast<std::int64_t>(std::floor(scene.duration / scene.profiles->interval + 1e-9)) + 1;
      profile.blocks = static_cast<int>(std::min<std::int64_t>(scene.profiles->blocks, profile.expected_samples));
      const std::size_t size = static_cast<std::size_t>(profile.blocks) * species_count * profile.bins;
      profile.count.assign(size, 0.0);
      profile.energy.assign(size, 0.0);
      profile.block_samples.assign(static_cast<std::size_t>(profile.blocks), 0);
    }
    series.species = species_count;
    track_energy = scene.series_interval.has_value();
    if (track_energy) energy = total_energy();
  }

  // --- cells ---------------------------------------------------------------

  std::int32_t* cell_record(int cx, int cz) {
    return &cells[(static_cast<std::size_t>(cz) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(cx)) * stride];
  }

  void insert(std::size_t i, int cx, int cz) {
    std::int32_t* record = cell_record(cx, cz);
    const int k = record[0]++;
    if (k >= capacity) throw std::logic_error("Simulation: cell capacity exceeded (overlapping disks?)");
    record[1 + k] = static_cast<std::int32_t>(i);
    kin[i].cx = cx;
    kin[i].cz = cz;
    kin[i].slot = k;
  }

  void remove(std::size_t i) {
    std::int32_t* record = cell_record(kin[i].cx, kin[i].cz);
    const int last = --record[0];
    const std::int32_t moved = record[1 + last];
    record[1 + kin[i].slot] = moved;
    kin[static_cast<std::size_t>(moved)].slot = kin[i].slot;
  }

  // --- free flight -----------------------------------------------------------

  void advance(std::size_t i) {
    auto& k = kin[i];
    k.r += k.v * (now - k.t);
    k.t = now;
  }

  Vector2d position_now(std::size_t i) const { return kin[i].r + kin[i].v * (now - kin[i].t); }

  Vector2d minimum_image(Vector2d d) const {
    if (d.x() > 0.5 * width) d.x() -= width;
    else if (d.x() < -0.5 * width) d.x() += width;
    if (d.y() > 0.5 * height) d.y() -= height;
    else if (d.y() < -0.5 * height) d.y() += height;
    return d;
  }

  // --- predictions -----------------------------------------------------------

  // Best contact of particle i (at now) with the members of cell c.
  void scan_cell(std::size_t i, int c, double& best, std::int32_t& partner) const {
    const Kinematics& a = kin[i];
    const std::int32_t* record = &cells[static_cast<std::size_t>(c) * stride];
    const int count = record[0];
    for (int m = 1; m <= count; ++m) {
      const std::int32_t j = record[m];
      if (static_cast<std::size_t>(j) == i) continue;
      const Kinematics& b = kin[static_cast<std::size_t>(j)];
      const Vector2d dr = minimum_image(a.r - (b.r + b.v * (now - b.t)));
      const double t = contact_time(dr, a.v - b.v, a.radius + b.radius);
      if (t == 0.0 && is_last_contact(i, j)) continue;  // rounding right after their own collision
      if (t < best) {
        best = t;
        partner = j;
      }
    }
  }

  bool is_last_contact(std::size_t i, std::int32_t j) const {
    const LastContact& c = last_contact[i];
    return c.partner == j && c.own_counter == kin[i].counter &&
           c.partner_counter == kin[static_cast<std::size_t>(j)].counter;
  }

  void scan_neighbourhood(std::size_t i, double& best, std::int32_t& partner) const {
    const int cx = kin[i].cx, cz = kin[i].cz;
    for (int a = 0; a < n_off_z; ++a) {
      int z = cz + off_z[static_cast<std::size_t>(a)];
      z = z < 0 ? z + nz : (z >= nz ? z - nz : z);
      for (int b = 0; b < n_off_x; ++b) {
        int x = cx + off_x[static_cast<std::size_t>(b)];
        x = x < 0 ? x + nx : (x >= nx ? x - nx : x);
        scan_cell(i, z * nx + x, best, partner);
      }
    }
  }

  void set_collision(std::size_t i, double dt, std::int32_t partner) {
    auto& p = pred[i];
    if (partner < 0) {
      p.collision_time = never;
      p.partner = -1;
      return;
    }
    p.collision_time = now + dt;
    p.partner = partner;
    p.partner_counter = kin[static_cast<std::size_t>(partner)].counter;
  }

  void predict_crossing(std::size_t i) {
    const Kinematics& k = kin[i];
    auto& p = pred[i];
    double best = never;
    Crossing what = Crossing::None;
    const int cx = k.cx, cz = k.cz;
    if (k.v.x() > 0) {
      const double edge = cx + 1 == nx ? width : (cx + 1) * cell_w;
      best = (edge - k.r.x()) / k.v.x();
      what = Crossing::XPlus;
    } else if (k.v.x() < 0) {
      best = (k.r.x() - cx * cell_w) / -k.v.x();
      what = Crossing::XMinus;
    }
    if (k.v.y() != 0) {
      double t;
      if (k.v.y() > 0) t = ((cz + 1 == nz ? height : (cz + 1) * cell_h) - k.r.y()) / k.v.y();
      else t = (k.r.y() - cz * cell_h) / -k.v.y();
      if (t < best) {
        best = t;
        what = k.v.y() > 0 ? Crossing::ZPlus : Crossing::ZMinus;
      }
    }
    if (!lines.empty() && k.v.y() != 0) {
      // Position relative to the centre of the band, unambiguous under wrapping
      // because no band is longer than half the box.
      const auto b = static_cast<std::size_t>(band[i]);
      const double lo = lines[b].z;
      const double hi = b + 1 < lines.size() ? lines[b + 1].z : lines.front().z + height;
      const double half = 0.5 * (hi - lo);
      double rel = k.r.y() - (lo + half);
      rel -= height * std::nearbyint(rel / height);
      const double t = k.v.y() > 0 ? (half - rel) / k.v.y() : (rel + half) / -k.v.y();
      if (t < best) {
        best = t;
        what = k.v.y() > 0 ? Crossing::LineUp : Crossing::LineDown;
      }
    }
    p.crossing_time = what == Crossing::None ? never : now + std::max(best, 0.0);
    p.crossing = what;
  }

  void schedule(std::size_t i) { queue.update(i, std::min(pred[i].collision_time, pred[i].crossing_time)); }

  // Everything about particle i anew; i must be at now.
  void predict(std::size_t i) {
    double best = never;
    std::int32_t partner = -1;
    scan_neighbourhood(i, best, partner);
    set_collision(i, best, partner);
    predict_crossing(i);
    schedule(i);
  }

  // --- resolutions -------------------------------------------------------------

  // Every change of a velocity is a trajectory change: the counter moves, so
  // predictions made with the old velocity, and the particle's last contact,
  // are no longer trusted.
  void change_velocity(std::size_t i, const Vector2d& v) {
    if (track_energy) {
      integrate_energy();
      energy += 0.5 * mass[i] * (v.squaredNorm() - kin[i].v.squaredNorm());
    }
    kin[i].v = v;
    ++kin[i].counter;
  }

  void integrate_energy() {
    energy_integral += energy * (now - energy_time);
    energy_time = now;
  }

  // Eq. (2) after a collision, for a particle closer than its band to a reservoir line.
  void band_kick(std::size_t i) {
    if (band_kick_width.empty()) return;
    int nearest = -1;
    double nearest_distance = never;
    for (std::size_t j = 0; j < scene.reservoirs.size(); ++j) {
      double d = kin[i].r.y() - scene.reservoirs[j].z;
      d = std::abs(d - height * std::nearbyint(d / height));
      if (d < band_kick_width[j] && d < nearest_distance) {
        nearest = static_cast<int>(j);
        nearest_distance = d;
      }
    }
    if (nearest < 0) return;
    const auto& res = scene.reservoirs[static_cast<std::size_t>(nearest)];
    change_velocity(i, thermal_kick(kin[i].v, res.temperature, mass[i], res.sign, rng));
    ++stats.band_kicks;
  }

  void resolve_collision(std::size_t i, std::size_t j) {
    advance(i);
    advance(j);
    const Vector2d dr = minimum_image(kin[i].r - kin[j].r);
    const double sigma = kin[i].radius + kin[j].radius;
    const double distance = dr.norm();
    // Contact within rounding is contact; deeper means the stable rule fired.
    if (distance < sigma * (1.0 - 1e-10)) ++stats.overlaps;
    const Vector2d normal = distance > 0 ? Vector2d(dr / distance) : Vector2d(1.0, 0.0);
    double restitution = scene.restitution;
    if (scene.tc > 0 && restitution < 1.0 && (now - last_collision[i] < scene.tc || now - last_collision[j] < scene.tc)) {
      restitution = 1.0;
      ++stats.tc_elastic;
    }
    Vector2d vi = kin[i].v, vj = kin[j].v;
    const CollisionOutcome outcome = collide(vi, vj, mass[i], mass[j], normal, restitution);
    if (track_energy) {
      integrate_energy();
      energy -= outcome.energy_loss;
    }
    kin[i].v = vi;
    kin[j].v = vj;
    virial += sigma * outcome.impulse;
    last_collision[i] = last_collision[j] = now;
    ++kin[i].counter;
    ++kin[j].counter;
    last_contact[i] = {static_cast<std::int32_t>(j), kin[i].counter, kin[j].counter};
    last_contact[j] = {static_cast<std::int32_t>(i), kin[j].counter, kin[i].counter};
    ++stats.collisions;
    band_kick(i);
    band_kick(j);
    predict(i);
    predict(j);
  }

  void resolve_cell_crossing(std::size_t i, Crossing what) {
    advance(i);
    int cx = kin[i].cx, cz = kin[i].cz;
    remove(i);
    Kinematics& k = kin[i];
    switch (what) {
      case Crossing::XPlus:
        if (++cx == nx) { cx = 0; k.r.x() -= width; }
        break;
      case Crossing::XMinus:
        if (--cx < 0) { cx = nx - 1; k.r.x() += width; }
        break;
      case Crossing::ZPlus:
        if (++cz == nz) { cz = 0; k.r.y() -= height; }
        break;
      case Crossing::ZMinus:
        if (--cz < 0) { cz = nz - 1; k.r.y() += height; }
        break;
      default: assert(false);
    }
    insert(i, cx, cz);
    ++stats.cell_crossings;
    // The trajectory is unchanged, so the collision prediction stands (if its
    // partner has changed since, it will be found stale when it comes due);
    // only the row or column of cells that came into reach is new.
    const double kept = pred[i].collision_time - now;
    double best = kept;
    std::int32_t partner = pred[i].partner;
    if (partial_scans) {
      if (what == Crossing::XPlus || what == Crossing::XMinus) {
        int x = cx + (what == Crossing::XPlus ? 1 : -1);
        x = x < 0 ? x + nx : (x >= nx ? x - nx : x);
        for (int dz = -1; dz <= 1; ++dz) scan_cell(i, ((cz + dz + nz) % nz) * nx + x, best, partner);
      } else {
        int z = cz + (what == Crossing::ZPlus ? 1 : -1);
        z = z < 0 ? z + nz : (z >= nz ? z - nz : z);
        for (int dx = -1; dx <= 1; ++dx) scan_cell(i, z * nx + (cx + dx + nx) % nx, best, partner);
      }
    } else {
      best = never;
      partner = -1;
      scan_neighbourhood(i, best, partner);
    }
    if (best < kept || !partial_scans) set_collision(i, best, partner);
    predict_crossing(i);
    schedule(i);
  }

  void resolve_line_crossing(std::size_t i, Crossing what) {
    advance(i);
    const bool up = what == Crossing::LineUp;
    const auto b = static_cast<std::size_t>(band[i]);
    const std::size_t count = lines.size();
    const std::size_t line = up ? (b + 1) % count : b;
    const std::size_t band_beyond = up ? (b + 1) % count : (b + count - 1) % count;
    if (lines[line].reservoir < 0) {  // passive line: bookkeeping only
      band[i] = static_cast<std::int32_t>(band_beyond);
      predict_crossing(i);
      schedule(i);
      return;
    }
    const auto& res = scene.reservoirs[static_cast<std::size_t>(lines[line].reservoir)];
    const Vector2d v = thermal_kick(kin[i].v, res.temperature, mass[i], res.sign, rng);
    const bool passes = up ? v.y() > 0 : v.y() < 0;
    if (passes) band[i] = static_cast<std::int32_t>(band_beyond);
    change_velocity(i, v);
    ++stats.reservoir_crossings;
    predict(i);
  }

  // --- scheduled events --------------------------------------------------------

  std::optional<double> interval_of(Scheduled kind) const {
    switch (kind) {
      case Scheduled::Frame: return scene.frame_interval;
      case Scheduled::Profile:
        return scene.profiles ? std::optional<double>(scene.profiles->interval) : std::nullopt;
      case Scheduled::Series: return scene.series_interval;
      default: return std::nullopt;
    }
  }

  // Absolute time of the next event of a kind, or never.
  double scheduled_time(Scheduled kind) const {
    const double end = scene.end_time();
    if (kind == Scheduled::End) return stop_at;
    const auto interval = interval_of(kind);
    if (!interval) return never;
    const auto k = scheduled_index[static_cast<std::size_t>(kind)];
    const double t = scene.warmup + static_cast<double>(k) * *interval;
    // A last event within rounding of the end still counts.
    return t <= end * (1 + 1e-12) ? std::min(t, end) : never;
  }

  void reschedule(Scheduled kind) {
    const double t = scheduled_time(kind);
    queue.update(n + static_cast<std::size_t>(kind), t == never ? never : t - origin);
  }

  Frame make_frame() const {
    Frame f;
    f.time = origin + now;
    f.box = {width, height};
    f.position.resize(n);
    f.velocity.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Vector2d r = position_now(i);
      f.position[i] = {wrap(r.x(), width), wrap(r.y(), height)};
      f.velocity[i] = {kin[i].v.x(), kin[i].v.y()};
    }
    f.species = species;
    for (const auto& s : scene.species) {
      f.species_radius.push_back(s.radius);
      f.species_color.push_back(s.color);
    }
    for (const auto& r : scene.reservoirs) f.reservoir_z.push_back(r.z);
    f.title = scene.title;
    return f;
  }

  void sample_profiles() {
    const int block = static_cast<int>(
        std::min<std::int64_t>(profile.blocks - 1, profile.samples * profile.blocks / profile.expected_samples));
    const double bins_per_metre = profile.bins / height;
    for (std::size_t i = 0; i < n; ++i) {
      const double z = wrap(kin[i].r.y() + kin[i].v.y() * (now - kin[i].t), height);
      const int bin = std::min(profile.bins - 1, static_cast<int>(z * bins_per_metre));
      const std::size_t at = profile.index(block, species[i], bin);
      profile.count[at] += 1.0;
      profile.energy[at] += 0.5 * mass[i] * kin[i].v.squaredNorm();
    }
    ++profile.block_samples[static_cast<std::size_t>(block)];
    ++profile.samples;
    ++stats.profile_samples;
  }

  void sample_series(bool record) {
    integrate_energy();
    if (record) {
      const double dt = now - series_start;
      const double area = width * height;
      series.time.push_back(origin + now);
      for (double t : species_temperature()) series.temperature.push_back(t);
      series.collisions.push_back(stats.collisions);
      // p = (1 / 2A) [<sum m v^2> + (1/dt) sum sigma J], the kinetic part averaged over the interval.
      series.pressure.push_back((energy_integral + 0.5 * virial) / (area * dt));
      ++stats.series_samples;
    }
    energy = total_energy();  // drop the rounding of the incremental updates
    energy_integral = 0;
    virial = 0;
    series_start = now;
  }

  double total_energy() const {
    double e = 0;
    for (std::size_t i = 0; i < n; ++i) e += 0.5 * mass[i] * kin[i].v.squaredNorm();
    return e;
  }

  std::vector<double> species_temperature() const {
    std::vector<double> sum(scene.species.size(), 0.0), count(scene.species.size(), 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(species[i]);
      sum[k] += 0.5 * mass[i] * kin[i].v.squaredNorm();
      count[k] += 1;
    }
    for (std::size_t k = 0; k < sum.size(); ++k)
      sum[k] = count[k] > 0 ? sum[k] / count[k] : std::numeric_limits<double>::quiet_NaN();
    return sum;
  }

  // Returns true at the end (or at a requested stop).
  bool resolve_scheduled(Scheduled kind, const RunCallbacks& callbacks) {
    auto& index = scheduled_index[static_cast<std::size_t>(kind)];
    switch (kind) {
      case Scheduled::Frame:
        ++stats.frames;
        if (callbacks.frame) callbacks.frame(make_frame());
        break;
      case Scheduled::Profile: sample_profiles(); break;
      case Scheduled::Series: sample_series(index > 0); break;
      case Scheduled::End: return true;
      case Scheduled::Count: break;
    }
    ++index;
    reschedule(kind);
    return false;
  }

  // Inelastic collapse over the window since the last re-origin (see
  // CollapseReport). A mean free path a million times below the smallest
  // radius is four orders of magnitude beyond any dense but healthy gas.
  bool collapsing() {
    const std::int64_t c = stats.collisions - collisions_at_origin;
    if (c == 0) return false;
    double path = 0;
    for (std::size_t i = 0; i < n; ++i) path += kin[i].v.norm();
    path *= now;
    const double free_path = path / (2.0 * static_cast<double>(c)) / scene.smallest_radius();
    if (free_path >= 1e-6) return false;
    collapse = {origin + now, c, now, free_path, initial_free_time};
    return true;
  }

  // Enskog's mean free time 1 / (2 n sigma <|v_rel|> g) for the state at hand,
  // with the mean contact distance, <|v_rel|> = sqrt(pi T <1/m>) and
  // Henderson's contact value g at the total area fraction.
  double enskog_free_time() const {
    double sigma = 0, inverse_mass = 0, kinetic = 0;
    for (std::size_t i = 0; i < n; ++i) {
      sigma += 2 * kin[i].radius;
      inverse_mass += 1 / mass[i];
      kinetic += 0.5 * mass[i] * kin[i].v.squaredNorm();
    }
    const double count = static_cast<double>(n), nu = scene.area_fraction();
    const double g = (1 - 7 * nu / 16) / ((1 - nu) * (1 - nu));
    const double speed = std::sqrt(std::numbers::pi * (kinetic / count) * (inverse_mass / count));
    return 1 / (2 * (count / (width * height)) * (sigma / count) * speed * g);
  }

  void reorigin() {
    collisions_at_origin = stats.collisions;
    const double dt = now;
    for (std::size_t i = 0; i < n; ++i) {
      kin[i].t -= dt;
      last_collision[i] -= dt;
      pred[i].collision_time -= dt;
      pred[i].crossing_time -= dt;
    }
    queue.shift(dt);
    energy_time -= dt;
    series_start -= dt;
    origin += dt;
    now = 0;
    // Scheduled times anew from their absolute values, not shifted: events due
    // at the same absolute time then stay exactly equal and keep their order.
    for (std::size_t k = 0; k < static_cast<std::size_t>(Scheduled::Count); ++k) reschedule(static_cast<Scheduled>(k));
    events_since_reorigin = 0;
    ++stats.reorigins;
  }

  RunStatus run(double until, const RunCallbacks& callbacks) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    const double wall_before = stats.wall_seconds;
    auto last_report = start;
    stop_at = std::min(until, scene.end_time());
    reschedule(Scheduled::End);
    RunStatus status = RunStatus::Completed;
    while (true) {
      const std::size_t s = queue.top();
      const double t = queue.top_time();
      if (!(t < never)) break;  // nothing left at all (cannot happen: End is always due)
      now = t;
      ++stats.events;
      if (s >= n) {
        if (resolve_scheduled(static_cast<Scheduled>(s - n), callbacks)) break;
        continue;
      }
      Prediction& p = pred[s];
      if (p.collision_time <= p.crossing_time) {
        const auto j = static_cast<std::size_t>(p.partner);
        if (kin[j].counter != p.partner_counter) {
          ++stats.stale_events;
          advance(s);
          predict(s);
        } else {
          resolve_collision(s, j);
        }
      } else if (p.crossing == Crossing::LineUp || p.crossing == Crossing::LineDown) {
        resolve_line_crossing(s, p.crossing);
      } else {
        resolve_cell_crossing(s, p.crossing);
      }
      if (++events_since_reorigin >= reorigin_every) {
        if (collapsing()) {
          status = RunStatus::Collapsed;
          break;
        }
        reorigin();
      }
      if ((stats.events & 4095) == 0) {
        if (callbacks.stop && callbacks.stop->load(std::memory_order_relaxed)) {
          status = RunStatus::Stopped;
          break;
        }
        if (callbacks.progress && (stats.events & 65535) == 0) {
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

  Profiles profiles() const {
    Profiles out;
    if (!scene.profiles) return out;
    const int S = profile.species, B = profile.bins;
    out.species = S;
    out.bins = B;
    out.samples = profile.samples;
    out.blocks = profile.blocks;
    for (int b = 0; b < B; ++b) out.z.push_back((b + 0.5) * height / B);
    out.density_blocks.assign(static_cast<std::size_t>(profile.blocks) * S * B, std::numeric_limits<double>::quiet_NaN());
    for (int k = 0; k < S; ++k) {
      const double nk = static_cast<double>(scene.species[static_cast<std::size_t>(k)].count);
      for (int b = 0; b < B; ++b) {
        std::vector<double> density, temperature;
        double count = 0, energy_sum = 0;
        std::int64_t samples = 0;
        for (int blk = 0; blk < profile.blocks; ++blk) {
          const auto m = profile.block_samples[static_cast<std::size_t>(blk)];
          if (m == 0) continue;
          const std::size_t at = profile.index(blk, k, b);
          density.push_back(profile.count[at] / (static_cast<double>(m) * nk) * B);
          out.density_blocks[at] = density.back();
          if (profile.count[at] > 0) temperature.push_back(profile.energy[at] / profile.count[at]);
          count += profile.count[at];
          energy_sum += profile.energy[at];
          samples += m;
        }
        double err = 0;
        mean_and_error(density, err);
        out.density.push_back(samples > 0 && nk > 0 ? count / (static_cast<double>(samples) * nk) * B
                                                    : std::numeric_limits<double>::quiet_NaN());
        out.density_error.push_back(err);
        mean_and_error(temperature, err);
        out.temperature.push_back(count > 0 ? energy_sum / count : std::numeric_limits<double>::quiet_NaN());
        out.temperature_error.push_back(err);
      }
    }
    return out;
  }
};

Simulation::Simulation(const Scene& scene) {
  InitialState state = make_initial_state(scene);
  impl_ = std::make_unique<Impl>(scene, std::move(state.position), std::move(state.velocity), std::move(state.species));
}

Simulation::Simulation(const Scene& scene, std::vector<Eigen::Vector2d> position, std::vector<Eigen::Vector2d> velocity,
                       std::vector<std::int32_t> species)
    : impl_(std::make_unique<Impl>(scene, std::move(position), std::move(velocity), std::move(species))) {}

Simulation::~Simulation() = default;

RunStatus Simulation::run(const RunCallbacks& callbacks) { return impl_->run(impl_->scene.end_time(), callbacks); }
RunStatus Simulation::run_until(double time, const RunCallbacks& callbacks) { return impl_->run(time, callbacks); }
std::size_t Simulation::size() const { return impl_->n; }
double Simulation::time() const { return impl_->origin + impl_->now; }
const RunStats& Simulation::stats() const { return impl_->stats; }
const CollapseReport& Simulation::collapse() const { return impl_->collapse; }
Frame Simulation::frame() const { return impl_->make_frame(); }
double Simulation::kinetic_energy() const { return impl_->total_energy(); }
std::vector<double> Simulation::species_temperature() const { return impl_->species_temperature(); }
double Simulation::mass(std::size_t i) const { return impl_->mass.at(i); }
double Simulation::radius(std::size_t i) const { return impl_->kin.at(i).radius; }
Profiles Simulation::profiles() const { return impl_->profiles(); }
const Series& Simulation::series() const { return impl_->series; }

Eigen::Vector2d Simulation::momentum() const {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < impl_->n; ++i) p += impl_->mass[i] * impl_->kin[i].v;
  return p;
}

double Simulation::min_contact_ratio() const {
  const auto& s = *impl_;
  double best = never;
  for (std::size_t i = 0; i < s.n; ++i)
    for (std::size_t j = i + 1; j < s.n; ++j) {
      const Eigen::Vector2d d = s.minimum_image(s.position_now(i) - s.position_now(j));
      best = std::min(best, d.norm() / (s.kin[i].radius + s.kin[j].radius));
    }
  return best;
}

}  // namespace granmovie::sim
