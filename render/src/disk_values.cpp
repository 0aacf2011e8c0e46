#include "disk_values.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <tuple>
#include <type_traits>

#include "granmovie/analysis/box_geometry.hpp"
#include "granmovie/analysis/contact_rule.hpp"
#include "granmovie/render/error.hpp"

namespace granmovie::render::detail {
namespace {

// The disks sorted by cell of a periodic grid whose cells are no smaller than
// `reach` (m), as arrays (coordinates, a per-disk weight, the disk's index):
// a disk's neighbours within reach lie in its cell and the 8 around it, each
// visited as a contiguous run. A counting sort: two passes. Arrays, so that
// the scans read 4 disks at once; each is padded with `pad` zeros, so that a
// scan may read a whole vector past a run's end (and mask what it read).
struct CellGrid {
  static constexpr std::size_t pad = 4;
  int gx = 1, gy = 1;
  double width = 0, height = 0;
  // Whether runs wrap across the box's edges along x and z: always for the
  // local area fraction; for clusters not across sides closed by walls
  // (find_clusters sets them after build).
  bool wrap_x = true, wrap_z = true;
  std::vector<std::uint32_t> start;  // per cell (row-major) and one past the last
  std::vector<double> x, z, weight;  // per placed disk, in cell order, then `pad` zeros
  std::vector<std::uint32_t> index;  // per placed disk: its index in the frame
  std::size_t placed() const { return index.size(); }
  std::vector<std::uint32_t> cell;  // per disk (scratch)
  std::vector<double> sum, other_sum;  // per placed disk (scratch of local_area_fractions)
  std::vector<std::uint64_t> contacts[2];                          // scratch of find_clusters
  std::vector<std::pair<std::uint32_t, std::uint32_t>> cross[2];  // scratch of find_clusters
  std::vector<std::int32_t> group_at;                             // per placed disk (scratch of find_clusters)

  std::vector<std::uint32_t> next[2];  // per cell: counts, then the next place, of each half of the disks

  // With two_threads, the disks' two halves are counted and placed on two
  // threads, the first half's disks before the second's in each cell: the
  // same order as on one thread (the disks' own, in each cell).
  template <class Weight>
  void build(const Frame& f, double reach, Weight weight_of, bool two_threads) {
    width = f.box[0];
    height = f.box[1];
    wrap_x = wrap_z = true;
    const std::size_t n = f.size();
    // Cells of about 3 disks at the least: smaller ones cost a run per disk
    // and more cells to sort into, for few disks fewer to compare.
    const double side = std::max(reach, std::sqrt(3 * width * height / static_cast<double>(std::max<std::size_t>(n, 1))));
    gx = std::max(1, static_cast<int>(std::floor(width / side)));
    gy = std::max(1, static_cast<int>(std::floor(height / side)));
    const std::size_t cells = static_cast<std::size_t>(gx) * static_cast<std::size_t>(gy);
    const double per_x = gx / width, per_z = gy / height;
    cell.resize(n);
    const auto count = [this, &f, cells, per_x, per_z](std::size_t first, std::size_t last, std::vector<std::uint32_t>& counts) {
      counts.assign(cells, 0);
      for (std::size_t i = first; i < last; ++i) {
        const double px = f.position[i][0], pz = f.position[i][1];
        if (!std::isfinite(px) || !std::isfinite(pz)) {
          cell[i] = static_cast<std::uint32_t>(cells);  // not placed: a damaged file
          continue;
        }
        // Clamped before the cast: a damaged file's position far outside the
        // box would overflow an int.
        const int cx = static_cast<int>(std::clamp(px * per_x, 0.0, gx - 1.0));
        const int cy = static_cast<int>(std::clamp(pz * per_z, 0.0, gy - 1.0));
        cell[i] = static_cast<std::uint32_t>(cy * gx + cx);
        ++counts[cell[i]];
      }
    };
    const auto place = [this, cells](std::size_t first, std::size_t last, std::vector<std::uint32_t>& at) {
      for (std::size_t i = first; i < last; ++i) {
        if (cell[i] == cells) continue;
        index[at[cell[i]]++] = static_cast<std::uint32_t>(i);
      }
    };
    const auto range = [n, two_threads](int part) { return part_of(part, n, two_threads); };
    if (!two_threads) next[1].assign(cells, 0);
    in_two_parts(two_threads, [&](int part) {
      count(range(part).first, range(part).second, next[static_cast<std::size_t>(part)]);
    });
    start.resize(cells + 1);
    std::uint32_t placed = 0;
    for (std::size_t c = 0; c < cells; ++c) {
      start[c] = placed;
      const std::uint32_t first = next[0][c], second = next[1][c];
      next[0][c] = placed;
      next[1][c] = placed + first;
      placed += first + second;
    }
    start[cells] = placed;
    for (auto* a : {&x, &z, &weight}) {
      a->resize(placed + pad);
      std::fill(a->end() - pad, a->end(), 0.0);
    }
    index.resize(placed);
    in_two_parts(two_threads, [&](int part) {
      place(range(part).first, range(part).second, next[static_cast<std::size_t>(part)]);
    });
    in_two_parts(two_threads, [&](int part) {
      const auto [from, to] = part_of(part, placed, two_threads);
      for (std::size_t k = from; k < to; ++k) {
        const std::size_t i = index[k];
        x[k] = f.position[i][0];
        z[k] = f.position[i][1];
        weight[k] = weight_of(i);
      }
    });
  }

  // A run of sorted disks, [first, last), and the periodic shift (m) that
  // brings them next to the cell they are scanned from.
  struct Run {
    std::uint32_t first, last;
    double shift_x, shift_z;
  };
  // The disks that follow disk k (of cell (cx, cy)) in the forward half of
  // its neighbourhood, as runs into `runs`; returns how many (2 or 5). The
  // forward half: the disks after k in its cell and the 4 cells (1, 0),
  // (-1, 1), (0, 1), (1, 1) from it. Over all disks every pair within reach
  // is met once. With gx or gy = 2 a pair may be met twice, and with 1 a cell
  // meets itself (k included), through different shifts; the reach being
  // below half the box, at most one shift brings the two within it, and never
  // a disk within reach of itself. Away from the grid's edges they
  // are two runs, its cell with the next and the three cells of the row
  // above: two loops long enough to pay for themselves, where one per cell
  // held about 3 disks and its end was mispredicted once a cell.
  int forward(int cx, int cy, std::uint32_t k, Run runs[5]) const {
    const std::size_t c = static_cast<std::size_t>(cy) * static_cast<std::size_t>(gx) + static_cast<std::size_t>(cx);
    if (cx >= 1 && cx + 1 < gx && cy + 1 < gy) {
      const std::size_t above = c + static_cast<std::size_t>(gx);
      runs[0] = {k + 1, start[c + 2], 0, 0};
      runs[1] = {start[above - 1], start[above + 2], 0, 0};
      return 2;
    }
    runs[0] = {k + 1, start[c + 1], 0, 0};
    static constexpr int offsets[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    for (int r = 0; r < 4; ++r) {
      int nx = cx + offsets[r][0], ny = cy + offsets[r][1];
      double sx = 0, sz = 0;
      if (((nx < 0 || nx >= gx) && !wrap_x) || (ny >= gy && !wrap_z)) {
        runs[r + 1] = {0, 0, 0, 0};  // across a walled side: nothing
        continue;
      }
      if (nx < 0) nx += gx, sx = -width;
      else if (nx >= gx) nx -= gx, sx = width;
      if (ny >= gy) ny -= gy, sz = height;
      const std::size_t d = static_cast<std::size_t>(ny) * static_cast<std::size_t>(gx) + static_cast<std::size_t>(nx);
      runs[r + 1] = {start[d], start[d + 1], sx, sz};
    }
    return 5;
  }
};

// Calls rows(first row, end row, part) over the grid's rows of cells: at once
// (part 0), or, with two, in two halves on two threads (parts 0 and 1) when
// the grid has the rows for it (rows_in_two). A forward-half scan of a row
// also reaches the next row, so each part writes to outputs of its own; the
// caller merges them in part order, which makes the result the same whatever
// the threads' timing.
bool rows_in_two(const CellGrid& grid, bool two) { return two && grid.gy >= 4; }

template <class Rows>
void over_rows(const CellGrid& grid, bool two, Rows rows) {
  const int half = rows_in_two(grid, two) ? grid.gy / 2 : grid.gy;
  in_two_parts(rows_in_two(grid, two), [&](int part) { part == 0 ? rows(0, half, 0) : rows(half, grid.gy, 1); });
}

void check_reach(const Frame& f, double reach, const char* what) {
  if (!(reach > 0 && std::isfinite(reach)))
    throw RenderError(std::string("renderer: the ") + what + " must be a positive distance");
  if (!(reach < 0.5 * std::min(f.box[0], f.box[1])))
    throw RenderError(std::string("renderer: the ") + what + " (" + std::to_string(reach) +
                      " m) must be below half the box's smaller side (" + std::to_string(0.5 * std::min(f.box[0], f.box[1])) +
                      " m)");
}

void check_velocities(const Frame& f, const char* mode) {
  if (f.velocity.size() != f.size())
    throw RenderError(std::string("renderer: colour by ") + mode + " needs the disks' velocities; this frame has " +
                      (f.velocity.empty() ? "none" : std::to_string(f.velocity.size()) + " for " + std::to_string(f.size()) + " disks"));
}

// Disjoint sets of the placed disks, by their places in the grid's order: a
// set's root is its least member (unite links the greater root to the
// lesser; finds only shorten paths), so a member's parent never comes after
// it. The grid's neighbours are near in that order, and so the links a
// union follows are near in memory.
std::uint32_t find_root(std::uint32_t* parent, std::uint32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];  // path halving
  return i;
}
void unite(std::uint32_t* parent, std::uint32_t a, std::uint32_t b) {
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (a != b) parent[std::max(a, b)] = std::min(a, b);
}

// Vectors of 4 doubles and their lane masks (GCC's vector extensions, which
// clang shares: two SSE2 registers each, or one AVX2 register in the clones
// built for it). No function takes or returns one: under the default target
// that would pass them in memory (GCC warns of it, clang refuses), so the
// arrays are read and written through references of a vector type aligned
// as its doubles are (a vector type may alias its element type).
using f64x4 = double __attribute__((vector_size(32)));
using i64x4 = std::int64_t __attribute__((vector_size(32)));
using f64x4_in_array = double __attribute__((vector_size(32), aligned(alignof(double))));
const f64x4_in_array& four(const double* p) { return *reinterpret_cast<const f64x4_in_array*>(p); }
f64x4_in_array& four(double* p) { return *reinterpret_cast<f64x4_in_array*>(p); }
constexpr i64x4 lane_of = {0, 1, 2, 3};  // a vector's lanes, as offsets from its first disk

// The local area fractions' pairs of the cells in rows [row0, row1): for each
// disk k and each disk j after it (forward half) within sqrt(r2), the weight
// of j is added to into[k] and that of k to into[j]. Branch-free, 4 disks j
// at a time (whether a disk is near is a coin toss). Cloned for AVX2, which
// the processor's dispatch picks where it has it.
__attribute__((target_clones("avx2", "default"))) void add_near_weights(const CellGrid& g, int row0, int row1, double r2,
                                                                        double* into) {
  for (int cy = row0; cy < row1; ++cy)
    for (int cx = 0; cx < g.gx; ++cx) {
      const std::size_t c = static_cast<std::size_t>(cy) * static_cast<std::size_t>(g.gx) + static_cast<std::size_t>(cx);
      for (std::uint32_t k = g.start[c]; k < g.start[c + 1]; ++k) {
        const f64x4 wk = f64x4{} + g.weight[k];
        f64x4 own = {};
        CellGrid::Run runs[5];
        for (int r = 0, count = g.forward(cx, cy, k, runs); r < count; ++r) {
          const auto [first, last, sx, sz] = runs[r];
          const double ox = sx - g.x[k], oz = sz - g.z[k];
          for (std::uint32_t j = first; j < last; j += 4) {
            const f64x4 dx = four(&g.x[j]) + ox, dz = four(&g.z[j]) + oz;
            const i64x4 near = (dx * dx + dz * dz < r2) & (std::int64_t{j} + lane_of < std::int64_t{last});
            own += reinterpret_cast<f64x4>(reinterpret_cast<i64x4>(four(&g.weight[j])) & near);
            four(into + j) += reinterpret_cast<f64x4>(reinterpret_cast<i64x4>(wk) & near);
          }
        }
        into[k] += (own[0] + own[1]) + (own[2] + own[3]);
      }
    }
}

// The contacts of the cells in rows [row0, row1) into `contacts`: disks k
// and j (j after k, forward half) whose centres are nearer than
// a_k + a_j + gap (the weights are the radii; the rule is
// granmovie/analysis/contact_rule.hpp's), as k | j << 32. 4 disks j at a
// time, as above, and without a branch: each lane's pair is stored and the
// count moves on by whether it touches. Whether a pair touches is a coin
// toss the predictor loses: branching on it, and uniting inside the scan,
// cost 1.4 more mispredictions a disk than the local area fraction's scan
// (cachegrind), most of the difference between the two. Returns how many;
// `contacts` only grows (its size is its room).
__attribute__((target_clones("avx2", "default"))) std::size_t find_contacts(const CellGrid& g, int row0, int row1,
                                                                            double gap, std::vector<std::uint64_t>& contacts) {
  // The arrays through pointers of their own: `contacts` could alias the
  // grid's for all the compiler knows, and it would reload them per disk.
  const double *x = g.x.data(), *z = g.z.data(), *radius = g.weight.data();
  std::size_t found = 0;
  for (int cy = row0; cy < row1; ++cy)
    for (int cx = 0; cx < g.gx; ++cx) {
      const std::size_t c = static_cast<std::size_t>(cy) * static_cast<std::size_t>(g.gx) + static_cast<std::size_t>(cx);
      for (std::uint32_t k = g.start[c], end = g.start[c + 1]; k < end; ++k) {
        const double radius_k = radius[k], xk = x[k], zk = z[k];
        CellGrid::Run runs[5];
        const int count = g.forward(cx, cy, k, runs);
        // Room for every lane this disk's runs can store.
        std::size_t most = found;
        for (int r = 0; r < count; ++r) most += runs[r].last - runs[r].first + 4;
        if (most > contacts.size()) contacts.resize(2 * most);
        std::uint64_t* into = contacts.data();
        for (int r = 0; r < count; ++r) {
          const auto [first, last, sx, sz] = runs[r];
          const double ox = sx - xk, oz = sz - zk;
          for (std::uint32_t j = first; j < last; j += 4) {
            const f64x4 dx = four(x + j) + ox, dz = four(z + j) + oz, radius_j = four(radius + j);
            f64x4 reach;
            analysis::contact_reach(radius_k, radius_j, gap, reach);
            i64x4 touch;
            analysis::in_contact(dx, dz, reach, touch);
            touch &= std::int64_t{j} + lane_of < std::int64_t{last};
            // A lane's mask is 0 or -1.
            const std::uint64_t pair = k | std::uint64_t{j} << 32, next = std::uint64_t{1} << 32;
            into[found] = pair;
            found -= static_cast<std::size_t>(touch[0]);
            into[found] = pair + next;
            found -= static_cast<std::size_t>(touch[1]);
            into[found] = pair + 2 * next;
            found -= static_cast<std::size_t>(touch[2]);
            into[found] = pair + 3 * next;
            found -= static_cast<std::size_t>(touch[3]);
          }
        }
      }
    }
  return found;
}

}  // namespace

void speeds(const Frame& f, std::vector<double>& out) {
  check_velocities(f, "speed");
  out.resize(f.size());
  // sqrt(vx^2 + vz^2) rather than std::hypot, which guards against overflow
  // no speed comes near and costs several times more.
  for (std::size_t i = 0; i < f.size(); ++i)
    out[i] = std::sqrt(f.velocity[i][0] * f.velocity[i][0] + f.velocity[i][1] * f.velocity[i][1]);
}

void kinetic_energies(const Frame& f, std::vector<double>& out) {
  check_velocities(f, "kinetic energy");
  if (f.species_mass.size() != f.species_radius.size())
    throw RenderError("renderer: colour by kinetic energy needs the species' masses; this frame has " +
                      std::to_string(f.species_mass.size()) + " for " + std::to_string(f.species_radius.size()) + " species");
  out.resize(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double m = f.mass(i);
    const auto& v = f.velocity[i];
    out[i] = 0.5 * m * (v[0] * v[0] + v[1] * v[1]);
  }
}

namespace {

void check_spins(const Frame& f, const char* what) {
  if (f.angular_velocity.size() != f.size())
    throw RenderError(std::string("renderer: colour by ") + what +
                      " needs the disks' spins; this frame's disks are smooth (collisions.tangential_restitution = -1)");
}

}  // namespace

void angular_velocities(const Frame& f, std::vector<double>& out) {
  check_spins(f, "angular velocity");
  out = f.angular_velocity;
}

void rotational_energies(const Frame& f, std::vector<double>& out) {
  check_spins(f, "rotational energy");
  if (f.species_mass.size() != f.species_radius.size() || f.species_inertia.size() != f.species_radius.size())
    throw RenderError("renderer: colour by rotational energy needs the species' masses and moments of inertia");
  out.resize(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    const auto k = static_cast<std::size_t>(f.species[i]);
    const double a = f.species_radius[k], w = f.angular_velocity[i];
    out[i] = 0.5 * f.species_inertia[k] * f.species_mass[k] * a * a * w * w;  // I w^2 / 2, I = q m a^2
  }
}

void local_area_fractions(const Frame& f, double radius, std::vector<double>& out, std::size_t two_threads_from_disks) {
  check_reach(f, radius, "neighbourhood");
  // Kept from frame to frame (per thread: one renderer per thread): a movie's
  // frames of 10^6 disks would otherwise page-fault tens of MB back in each.
  thread_local CellGrid grid;
  const bool two = f.size() >= two_threads_from_disks;
  grid.build(
      f, radius,
      [&f](std::size_t i) {
        const double a = f.radius(i);
        return a * a;  // pi cancels against the circle's pi R^2
      },
      two);
  const double r2 = radius * radius;
  // Each pair once (the forward half of the neighbourhood), adding to both
  // disks' sums, in the grid's order; each disk counts itself.
  CellGrid& g = grid;
  const std::size_t placed = g.placed();
  const bool halves = rows_in_two(g, two);
  g.sum.resize(placed + CellGrid::pad);
  if (halves) g.other_sum.resize(placed + CellGrid::pad);
  over_rows(g, two, [&g, r2](int row0, int row1, int part) {
    // Each part starts its own sums (on its own thread): the disks' own
    // weights, or zeros.
    std::vector<double>& into = part == 0 ? g.sum : g.other_sum;
    if (part == 0) std::copy(g.weight.begin(), g.weight.end(), into.begin());
    else std::fill(into.begin(), into.end(), 0.0);
    add_near_weights(g, row0, row1, r2, into.data());
  });
  // Every placed disk's value is written below: NaN first only where some
  // disks are not placed (at 10^6 disks the fill is 8 MB more to write).
  if (placed == f.size()) out.resize(placed);
  else out.assign(f.size(), std::numeric_limits<double>::quiet_NaN());
  in_two_parts(halves, [&g, &out, r2, placed, halves](int part) {
    const auto [from, to] = part_of(part, placed, halves);
    for (std::size_t k = from; k < to; ++k) out[g.index[k]] = (halves ? g.sum[k] + g.other_sum[k] : g.sum[k]) / r2;
  });
}

void find_clusters(const Frame& f, double gap, Clusters& out, std::size_t two_threads_from_disks, bool list_members) {
  const double largest = f.largest_radius();
  check_reach(f, 2 * largest + gap, "cluster gap plus two largest radii");
  if (!(gap > 0)) throw RenderError("renderer: the cluster gap must be a positive distance");
  thread_local CellGrid grid;  // kept, as in local_area_fractions
  const bool two = f.size() >= two_threads_from_disks;
  grid.build(f, 2 * largest + gap, [&f](std::size_t i) { return f.radius(i); }, two);
  // Contacts through a side closed by walls are none, as in analysis::find_clusters.
  const analysis::BoxGeometry::Periodic periodic = analysis::BoxGeometry::periodic(f);
  grid.wrap_x = periodic.x;
  grid.wrap_z = periodic.z;
  const std::size_t n = f.size();
  CellGrid& g = grid;
  const std::size_t placed = g.placed();
  // The contacts, each pair once (in the disk's own cell the disks after it,
  // and the forward half of the cells around), found and then united in the
  // grid's order: on two threads each part unites within its own rows'
  // places, and the few contacts between the parts are united after. The
  // groups do not depend on the order of the unions.
  thread_local std::vector<std::uint32_t> sets;
  sets.resize(placed);
  std::uint32_t* parent = sets.data();
  for (std::size_t k = 0; k < placed; ++k) parent[k] = static_cast<std::uint32_t>(k);
  const bool halves = rows_in_two(g, two);
  const auto split = halves ? g.start[static_cast<std::size_t>(g.gy / 2) * static_cast<std::size_t>(g.gx)]
                            : static_cast<std::uint32_t>(placed);
  over_rows(g, two, [&g, gap, parent, split, placed](int row0, int row1, int part) {
    const std::uint32_t first = part == 0 ? 0 : split, last = part == 0 ? split : static_cast<std::uint32_t>(placed);
    std::vector<std::uint64_t>& contacts = g.contacts[part];
    auto& cross = g.cross[part];
    const std::size_t found = find_contacts(g, row0, row1, gap, contacts);
    cross.clear();
    for (std::size_t c = 0; c < found; ++c) {
      const std::uint64_t pair = contacts[c];
      const auto k = static_cast<std::uint32_t>(pair), m = static_cast<std::uint32_t>(pair >> 32);
      if (m >= first && m < last) unite(parent, k, m);
      else cross.emplace_back(k, m);  // a contact reaching past these rows: after the join
    }
  });
  for (int part = 0; part < (halves ? 2 : 1); ++part)
    for (const auto& [k, j] : g.cross[part]) unite(parent, k, j);
  // Groups numbered in the grid's order, by first disk. A disk is a new
  // group when it is its own parent, else in its parent's group, known
  // already (the parent comes before it): one pass without a find, and
  // without a branch (whether a disk starts a group is a coin toss).
  std::vector<std::int32_t>& group_at = g.group_at;
  group_at.resize(placed);
  std::int32_t groups = 0;
  for (std::size_t k = 0; k < placed; ++k) {
    const std::uint32_t p = parent[k];
    const std::int32_t inherited = group_at[p];  // when k is a root: its own entry, unused
    const bool root = p == k;
    group_at[k] = root ? groups : inherited;
    groups += root;
  }
  out.size.assign(static_cast<std::size_t>(groups), 0);
  for (std::size_t k = 0; k < placed; ++k) ++out.size[static_cast<std::size_t>(group_at[k])];
  out.group.resize(n);
  in_two_parts(two, [&g, &out, &group_at, placed, two](int part) {
    const auto [from, to] = part_of(part, placed, two);
    for (std::size_t k = from; k < to; ++k) out.group[g.index[k]] = group_at[k];
  });
  // The members of each group of two or more, in the grid's order (where a
  // group's disks lie near one another, and so do the groups' numbers).
  out.members.clear();
  out.first.clear();
  out.clustered.clear();
  if (list_members) {
    out.first.resize(static_cast<std::size_t>(groups) + 1);
    std::uint32_t clustered = 0;
    for (std::size_t c = 0; c < static_cast<std::size_t>(groups); ++c) {
      out.first[c] = clustered;
      if (out.size[c] >= 2) {
        clustered += static_cast<std::uint32_t>(out.size[c]);
        out.clustered.push_back(static_cast<std::uint32_t>(c));
      }
    }
    out.first[static_cast<std::size_t>(groups)] = clustered;
    out.members.resize(clustered);
    std::vector<std::uint32_t>& at = g.next[0];  // scratch: each group's next place
    at.assign(out.first.begin(), out.first.end());
    for (std::size_t k = 0; k < placed; ++k) {
      const auto c = static_cast<std::size_t>(group_at[k]);
      if (out.size[c] >= 2) out.members[at[c]++] = g.index[k];
    }
  }
  // Disks not placed (a damaged frame's positions that are not finite) are
  // groups of one each, numbered after the others.
  if (placed < n) {
    std::vector<char> is_placed(n, 0);
    for (std::size_t k = 0; k < placed; ++k) is_placed[g.index[k]] = 1;
    for (std::size_t i = 0; i < n; ++i)
      if (!is_placed[i]) {
        out.group[i] = groups++;
        out.size.push_back(1);
        if (list_members) out.first.push_back(out.first.back());  // alone: no members
      }
  }
}

void match_labels(const Clusters& clusters, std::vector<std::int64_t>& labels, std::int64_t& next_label,
                  std::vector<std::int64_t>& group_label) {
  const std::size_t n = clusters.group.size(), groups = clusters.size.size();
  const bool had = labels.size() == n;
  assert(clusters.first.size() == groups + 1);  // find_clusters listed the members
  // Kept from frame to frame, as the grids are: at 10^6 disks these are tens
  // of MB, which fresh vectors would page-fault in again each frame.
  thread_local struct {
    std::vector<std::int64_t> previous;  // the members' previous labels, member by member
    std::vector<std::int64_t> held;      // one group's previous labels
    std::vector<char> taken;
    struct Candidate {
      std::int64_t overlap, label;
      std::int32_t group;
    };
    std::vector<Candidate> candidates, contested;
  } scratch;
  auto& [previous, held, taken, candidates, contested] = scratch;
  // (overlap, label, group): each cluster's previous labels and how many of
  // its disks had each, groups in order and each group's labels in order.
  // The clusters' members are read group by group: a sort of all (group,
  // label) pairs of the disks took most of the time at 10^6 disks.
  // The members' previous labels are gathered first, in a loop of
  // independent reads that the processor overlaps: each is a cache miss at
  // 10^6 disks, and read inside the loop below they were taken one by one.
  candidates.clear();
  if (had) {
    previous.resize(clusters.members.size());
    for (std::size_t k = 0; k < previous.size(); ++k) previous[k] = labels[clusters.members[k]];
    for (const std::uint32_t g : clusters.clustered) {
      held.clear();
      for (std::uint32_t k = clusters.first[g]; k < clusters.first[g + 1]; ++k)
        if (const std::int64_t label = previous[k]; label >= 0) held.push_back(label);
      if (held.empty()) continue;
      // Most clusters' disks had one label: no sort for them.
      // (The first label by value: clang before 16 cannot capture a structured binding.)
      if (const std::int64_t first = held.front();
          std::all_of(held.begin() + 1, held.end(), [first](std::int64_t label) { return label == first; })) {
        candidates.push_back({static_cast<std::int64_t>(held.size()), held.front(), static_cast<std::int32_t>(g)});
        continue;
      }
      std::sort(held.begin(), held.end());
      for (auto k = held.begin(); k != held.end();) {
        const auto run_end = std::find_if(k, held.end(), [&](std::int64_t label) { return label != *k; });
        candidates.push_back({run_end - k, *k, static_cast<std::int32_t>(g)});
        k = run_end;
      }
    }
  }
  // A group whose disks had one label, which no other group's disks had,
  // takes it: served in any order, it would find both free. Only the others
  // are served in order (most of a frame's groups are the first kind, and
  // sorting them all was a third of the time at 10^6 disks).
  group_label.assign(groups, -1);
  const auto labels_below_next = static_cast<std::size_t>(std::max<std::int64_t>(next_label, 0));
  taken.assign(labels_below_next, 0);  // how many groups want a label (up to 2), then whether it is taken
  for (const auto& c : candidates)
    if (c.label < next_label) {
      char& wanted = taken[static_cast<std::size_t>(c.label)];
      wanted = static_cast<char>(std::min(wanted + 1, 2));
    }
  contested.clear();
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const auto& c = candidates[k];
    const bool alone = (k == 0 || candidates[k - 1].group != c.group) &&
                       (k + 1 == candidates.size() || candidates[k + 1].group != c.group);
    if (alone && c.label < next_label && taken[static_cast<std::size_t>(c.label)] == 1)
      group_label[static_cast<std::size_t>(c.group)] = c.label;
    else
      contested.push_back(c);
  }
  using Candidate = std::remove_reference_t<decltype(candidates)>::value_type;
  std::sort(contested.begin(), contested.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(b.overlap, a.label, a.group) < std::tie(a.overlap, b.label, b.group);
  });
  // No label served above is any other candidate's, so the greedy marks only
  // its own, above the counts.
  constexpr char taken_mark = 3;
  for (const Candidate& c : contested) {
    if (group_label[static_cast<std::size_t>(c.group)] >= 0) continue;
    if (c.label >= next_label || taken[static_cast<std::size_t>(c.label)] == taken_mark) continue;
    group_label[static_cast<std::size_t>(c.group)] = c.label;
    taken[static_cast<std::size_t>(c.label)] = taken_mark;
  }
  for (const std::uint32_t g : clusters.clustered)
    if (group_label[g] < 0) group_label[g] = next_label++;
  // Disks alone, -1, then the members of each group its label: most disks of
  // a frame are alone, and reading each disk's group's label was a random
  // read per disk.
  labels.assign(n, -1);
  for (const std::uint32_t g : clusters.clustered)
    for (std::uint32_t k = clusters.first[g]; k < clusters.first[g + 1]; ++k) labels[clusters.members[k]] = group_label[g];
}

}  // namespace granmovie::render::detail
