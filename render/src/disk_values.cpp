#include "disk_values.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <thread>
#include <utility>
#include <tuple>

#include "granmovie/render/error.hpp"

namespace granmovie::render::detail {
namespace {

// Calls part(0) and part(1), the first on a thread of its own, or, without
// two, part(0) alone. (Everything a part uses comes in through `part`: a
// thread_local named in it would be the other thread's own.)
template <class Part>
void in_two_parts(bool two, Part part) {
  if (!two) {
    part(0);
    return;
  }
  std::thread first([&] { part(0); });
  part(1);
  first.join();
}

// The disks sorted by cell of a periodic grid whose cells are no smaller than
// `reach` (m), each as one record (coordinates, a per-disk weight, the disk's
// index): a disk's neighbours within reach lie in its cell and the 8 around
// it, each visited as a contiguous run. A counting sort: two passes. One
// record rather than four arrays, because the sort's second pass writes to a
// random place per disk: at 10^6 disks its cache misses were most of the
// cost of finding clusters.
struct CellGrid {
  int gx = 1, gy = 1;
  double width = 0, height = 0;
  std::vector<std::uint32_t> start;  // per cell (row-major) and one past the last
  struct Disk {
    double x, z, weight;
    std::uint32_t index;
  };
  std::vector<Disk> disk;
  std::vector<std::uint32_t> cell;  // per disk (scratch)
  std::vector<double> sum, other_sum;  // per placed disk (scratch of local_area_fractions)
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges[2];  // scratch of find_clusters

  std::vector<std::uint32_t> next[2];  // per cell: counts, then the next place, of each half of the disks

  // With two_threads, the disks' two halves are counted and placed on two
  // threads, the first half's disks before the second's in each cell: the
  // same order as on one thread (the disks' own, in each cell).
  template <class Weight>
  void build(const Frame& f, double reach, Weight weight_of, bool two_threads) {
    width = f.box[0];
    height = f.box[1];
    gx = std::max(1, static_cast<int>(std::floor(width / reach)));
    gy = std::max(1, static_cast<int>(std::floor(height / reach)));
    const std::size_t n = f.size(), cells = static_cast<std::size_t>(gx) * static_cast<std::size_t>(gy);
    cell.resize(n);
    const std::size_t half = two_threads ? n / 2 : n;
    const auto count = [this, &f, cells](std::size_t first, std::size_t last, std::vector<std::uint32_t>& counts) {
      counts.assign(cells, 0);
      for (std::size_t i = first; i < last; ++i) {
        const double px = f.position[i][0], pz = f.position[i][1];
        if (!std::isfinite(px) || !std::isfinite(pz)) {
          cell[i] = static_cast<std::uint32_t>(cells);  // not placed: a damaged file
          continue;
        }
        const int cx = std::clamp(static_cast<int>(px / width * gx), 0, gx - 1);
        const int cy = std::clamp(static_cast<int>(pz / height * gy), 0, gy - 1);
        cell[i] = static_cast<std::uint32_t>(cy * gx + cx);
        ++counts[cell[i]];
      }
    };
    const auto place = [this, &f, cells, &weight_of](std::size_t first, std::size_t last, std::vector<std::uint32_t>& at) {
      for (std::size_t i = first; i < last; ++i) {
        if (cell[i] == cells) continue;
        const std::uint32_t k = at[cell[i]]++;
        disk[k] = {f.position[i][0], f.position[i][1], weight_of(i), static_cast<std::uint32_t>(i)};
      }
    };
    const auto range = [half, n](int part) { return part == 0 ? std::pair<std::size_t, std::size_t>{0, half}
                                                              : std::pair<std::size_t, std::size_t>{half, n}; };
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
    disk.resize(placed);
    in_two_parts(two_threads, [&](int part) {
      place(range(part).first, range(part).second, next[static_cast<std::size_t>(part)]);
    });
  }

  // Calls visit(first, last, shift_x, shift_z) for the cell (cx, cy) and the 8
  // around it, with the periodic shift (m) that brings each next to it.
  template <class Visit>
  void around(int cx, int cy, Visit visit) const {
    for (int dy = -1; dy <= 1; ++dy) {
      int ny = cy + dy;
      double sz = 0;
      if (ny < 0) ny += gy, sz = -height;
      else if (ny >= gy) ny -= gy, sz = height;
      for (int dx = -1; dx <= 1; ++dx) {
        int nx = cx + dx;
        double sx = 0;
        if (nx < 0) nx += gx, sx = -width;
        else if (nx >= gx) nx -= gx, sx = width;
        const std::size_t c = static_cast<std::size_t>(ny) * static_cast<std::size_t>(gx) + static_cast<std::size_t>(nx);
        visit(start[c], start[c + 1], sx, sz);
      }
    }
  }

  // The same over half the neighbourhood: the cell itself and the 4 cells
  // (1, 0), (-1, 1), (0, 1), (1, 1) from it. Over all cells every pair of
  // neighbouring cells is met once (with gx or gy = 2, twice through the two
  // shifts, at most one of which brings the disks within reach).
  template <class Visit>
  void forward(int cx, int cy, Visit visit) const {
    static constexpr int offsets[5][2] = {{0, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    for (const auto& o : offsets) {
      int nx = cx + o[0], ny = cy + o[1];
      double sx = 0, sz = 0;
      if (nx < 0) nx += gx, sx = -width;
      else if (nx >= gx) nx -= gx, sx = width;
      if (ny >= gy) ny -= gy, sz = height;
      const std::size_t c = static_cast<std::size_t>(ny) * static_cast<std::size_t>(gx) + static_cast<std::size_t>(nx);
      visit(start[c], start[c + 1], sx, sz, o[0] == 0 && o[1] == 0);
    }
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

struct UnionFind {
  std::vector<std::uint32_t> parent;
  void reset(std::size_t n) {
    parent.resize(n);
    for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<std::uint32_t>(i);
  }
  std::uint32_t find(std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];  // path halving
    return i;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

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
    const double m = f.species_mass[static_cast<std::size_t>(f.species[i])];
    const auto& v = f.velocity[i];
    out[i] = 0.5 * m * (v[0] * v[0] + v[1] * v[1]);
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
  out.assign(f.size(), std::numeric_limits<double>::quiet_NaN());
  const double r2 = radius * radius;
  // Each pair once (the forward half of the neighbourhood), adding to both
  // disks' sums, in the grid's order; each disk counts itself.
  CellGrid& g = grid;
  std::vector<double>& sum = g.sum;
  sum.resize(g.disk.size());
  for (std::size_t k = 0; k < sum.size(); ++k) sum[k] = g.disk[k].weight;
  if (rows_in_two(g, two)) g.other_sum.assign(g.disk.size(), 0.0);
  over_rows(g, two, [&g, r2](int row0, int row1, int part) {
    std::vector<double>& into = part == 0 ? g.sum : g.other_sum;
    for (int cy = row0; cy < row1; ++cy)
      for (int cx = 0; cx < g.gx; ++cx) {
        const std::size_t c = static_cast<std::size_t>(cy) * static_cast<std::size_t>(g.gx) + static_cast<std::size_t>(cx);
        for (std::uint32_t k = g.start[c]; k < g.start[c + 1]; ++k) {
          const double xi = g.disk[k].x, zi = g.disk[k].z, wi = g.disk[k].weight;
          double own = 0;
          g.forward(cx, cy, [&](std::uint32_t first, std::uint32_t last, double sx, double sz, bool same) {
            const double ox = sx - xi, oz = sz - zi;
            // Branch-free: whether a disk is near is a coin toss.
            for (std::uint32_t j = same ? k + 1 : first; j < last; ++j) {
              const double dx = g.disk[j].x + ox, dz = g.disk[j].z + oz;
              const bool near = dx * dx + dz * dz < r2;
              own += near ? g.disk[j].weight : 0.0;
              into[j] += near ? wi : 0.0;
            }
          });
          into[k] += own;
        }
      }
  });
  if (rows_in_two(g, two))
    for (std::size_t k = 0; k < sum.size(); ++k) sum[k] += g.other_sum[k];
  for (std::size_t k = 0; k < sum.size(); ++k) out[grid.disk[k].index] = sum[k] / r2;
}

void find_clusters(const Frame& f, double gap, Clusters& out, std::size_t two_threads_from_disks) {
  double largest = 0;
  for (double a : f.species_radius) largest = std::max(largest, a);
  check_reach(f, 2 * largest + gap, "cluster gap plus two largest radii");
  if (!(gap > 0)) throw RenderError("renderer: the cluster gap must be a positive distance");
  thread_local CellGrid grid;  // kept, as in local_area_fractions
  const bool two = f.size() >= two_threads_from_disks;
  grid.build(f, 2 * largest + gap, [&f](std::size_t i) { return f.radius(i); }, two);
  const std::size_t n = f.size();
  // The contacts, each pair once (in the disk's own cell the disks after it,
  // and the forward half of the cells around), then their union: the groups
  // do not depend on the order of the unions.
  CellGrid& g = grid;
  over_rows(g, two, [&g, gap](int row0, int row1, int part) {
    auto& edges = g.edges[part];
    edges.clear();
    for (int cy = row0; cy < row1; ++cy)
      for (int cx = 0; cx < g.gx; ++cx) {
        const std::size_t c = static_cast<std::size_t>(cy) * static_cast<std::size_t>(g.gx) + static_cast<std::size_t>(cx);
        for (std::uint32_t k = g.start[c]; k < g.start[c + 1]; ++k) {
          const double xi = g.disk[k].x, zi = g.disk[k].z, ai = g.disk[k].weight + gap;
          g.forward(cx, cy, [&](std::uint32_t first, std::uint32_t last, double sx, double sz, bool own) {
            for (std::uint32_t j = own ? k + 1 : first; j < last; ++j) {
              const double dx = g.disk[j].x + sx - xi, dz = g.disk[j].z + sz - zi, reach = ai + g.disk[j].weight;
              if (dx * dx + dz * dz < reach * reach) edges.emplace_back(g.disk[k].index, g.disk[j].index);
            }
          });
        }
      }
  });
  thread_local UnionFind sets;
  sets.reset(n);
  for (int part = 0; part < (rows_in_two(g, two) ? 2 : 1); ++part)
    for (const auto& [i, j] : g.edges[part]) sets.unite(i, j);
  out.group.assign(n, -1);
  out.size.clear();
  thread_local std::vector<std::int32_t> id_of_root;
  id_of_root.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t root = sets.find(static_cast<std::uint32_t>(i));
    if (id_of_root[root] < 0) {
      id_of_root[root] = static_cast<std::int32_t>(out.size.size());
      out.size.push_back(0);
    }
    out.group[i] = id_of_root[root];
    ++out.size[static_cast<std::size_t>(out.group[i])];
  }
}

void match_labels(const Clusters& clusters, std::vector<std::int64_t>& labels, std::int64_t& next_label) {
  const std::size_t n = clusters.group.size(), groups = clusters.size.size();
  const bool had = labels.size() == n;
  // (group, previous label) for every disk of a cluster that had a label.
  std::vector<std::pair<std::int32_t, std::int64_t>> pairs;
  if (had)
    for (std::size_t i = 0; i < n; ++i) {
      const std::int32_t g = clusters.group[i];
      if (clusters.size[static_cast<std::size_t>(g)] >= 2 && labels[i] >= 0) pairs.emplace_back(g, labels[i]);
    }
  std::sort(pairs.begin(), pairs.end());
  struct Candidate {
    std::int64_t overlap, label;
    std::int32_t group;
  };
  std::vector<Candidate> candidates;
  for (std::size_t k = 0; k < pairs.size();) {
    std::size_t end = k;
    while (end < pairs.size() && pairs[end] == pairs[k]) ++end;
    candidates.push_back({static_cast<std::int64_t>(end - k), pairs[k].second, pairs[k].first});
    k = end;
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(b.overlap, a.label, a.group) < std::tie(a.overlap, b.label, b.group);
  });
  std::vector<std::int64_t> group_label(groups, -1);
  std::vector<char> taken(static_cast<std::size_t>(std::max<std::int64_t>(next_label, 0)), 0);  // labels below next_label
  for (const Candidate& c : candidates) {
    if (group_label[static_cast<std::size_t>(c.group)] >= 0) continue;
    if (c.label >= next_label || taken[static_cast<std::size_t>(c.label)]) continue;
    group_label[static_cast<std::size_t>(c.group)] = c.label;
    taken[static_cast<std::size_t>(c.label)] = 1;
  }
  for (std::size_t g = 0; g < groups; ++g)
    if (clusters.size[g] >= 2 && group_label[g] < 0) group_label[g] = next_label++;
  labels.resize(n);
  for (std::size_t i = 0; i < n; ++i) labels[i] = group_label[static_cast<std::size_t>(clusters.group[i])];
}

}  // namespace granmovie::render::detail
