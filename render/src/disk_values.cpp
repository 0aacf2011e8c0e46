#include "disk_values.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>

#include "granmovie/render/error.hpp"

namespace granmovie::render::detail {
namespace {

// The disks sorted by cell of a periodic grid whose cells are no smaller than
// `reach` (m), in arrays of their own (coordinates, a per-disk weight, the
// disk's index): a disk's neighbours within reach lie in its cell and the 8
// around it, each visited as a contiguous run. A counting sort: two passes.
struct CellGrid {
  int gx = 1, gy = 1;
  double width = 0, height = 0;
  std::vector<std::uint32_t> start;  // per cell (row-major) and one past the last
  std::vector<double> x, z, weight;
  std::vector<std::uint32_t> index;
  std::vector<std::uint32_t> cell;  // per disk (scratch)
  std::vector<double> sum;          // per placed disk (scratch of local_area_fractions)

  template <class Weight>
  void build(const Frame& f, double reach, Weight weight_of) {
    width = f.box[0];
    height = f.box[1];
    gx = std::max(1, static_cast<int>(std::floor(width / reach)));
    gy = std::max(1, static_cast<int>(std::floor(height / reach)));
    const std::size_t n = f.size(), cells = static_cast<std::size_t>(gx) * static_cast<std::size_t>(gy);
    cell.resize(n);
    start.assign(cells + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const double px = f.position[i][0], pz = f.position[i][1];
      if (!std::isfinite(px) || !std::isfinite(pz)) {
        cell[i] = static_cast<std::uint32_t>(cells);  // not placed: a damaged file
        continue;
      }
      const int cx = std::clamp(static_cast<int>(px / width * gx), 0, gx - 1);
      const int cy = std::clamp(static_cast<int>(pz / height * gy), 0, gy - 1);
      cell[i] = static_cast<std::uint32_t>(cy * gx + cx);
      ++start[cell[i] + 1];
    }
    for (std::size_t c = 1; c <= cells; ++c) start[c] += start[c - 1];
    const std::size_t placed = start[cells];
    x.resize(placed);
    z.resize(placed);
    weight.resize(placed);
    index.resize(placed);
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      if (cell[i] == cells) continue;
      const std::uint32_t k = next[cell[i]]++;
      x[k] = f.position[i][0];
      z[k] = f.position[i][1];
      weight[k] = weight_of(i);
      index[k] = static_cast<std::uint32_t>(i);
    }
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

void local_area_fractions(const Frame& f, double radius, std::vector<double>& out) {
  check_reach(f, radius, "neighbourhood");
  // Kept from frame to frame (per thread: one renderer per thread): a movie's
  // frames of 10^6 disks would otherwise page-fault tens of MB back in each.
  thread_local CellGrid grid;
  grid.build(f, radius, [&](std::size_t i) {
    const double a = f.radius(i);
    return a * a;  // pi cancels against the circle's pi R^2
  });
  out.assign(f.size(), std::numeric_limits<double>::quiet_NaN());
  const double r2 = radius * radius;
  // Each pair once (the forward half of the neighbourhood), adding to both
  // disks' sums, in the grid's order; each disk counts itself.
  std::vector<double>& sum = grid.sum;
  sum.assign(grid.weight.begin(), grid.weight.end());
  for (int cy = 0; cy < grid.gy; ++cy)
    for (int cx = 0; cx < grid.gx; ++cx) {
      const std::size_t c = static_cast<std::size_t>(cy) * static_cast<std::size_t>(grid.gx) + static_cast<std::size_t>(cx);
      for (std::uint32_t k = grid.start[c]; k < grid.start[c + 1]; ++k) {
        const double xi = grid.x[k], zi = grid.z[k], wi = grid.weight[k];
        double own = 0;
        grid.forward(cx, cy, [&](std::uint32_t first, std::uint32_t last, double sx, double sz, bool same) {
          const double ox = sx - xi, oz = sz - zi;
          // Branch-free, so that the compiler vectorises the run.
          for (std::uint32_t j = same ? k + 1 : first; j < last; ++j) {
            const double dx = grid.x[j] + ox, dz = grid.z[j] + oz;
            const bool near = dx * dx + dz * dz < r2;
            own += near ? grid.weight[j] : 0.0;
            sum[j] += near ? wi : 0.0;
          }
        });
        sum[k] += own;
      }
    }
  for (std::size_t k = 0; k < sum.size(); ++k) out[grid.index[k]] = sum[k] / r2;
}

void find_clusters(const Frame& f, double gap, Clusters& out) {
  double largest = 0;
  for (double a : f.species_radius) largest = std::max(largest, a);
  check_reach(f, 2 * largest + gap, "cluster gap plus two largest radii");
  if (!(gap > 0)) throw RenderError("renderer: the cluster gap must be a positive distance");
  thread_local CellGrid grid;  // kept, as in local_area_fractions
  grid.build(f, 2 * largest + gap, [&](std::size_t i) { return f.radius(i); });
  const std::size_t n = f.size();
  thread_local UnionFind sets;
  sets.reset(n);
  for (int cy = 0; cy < grid.gy; ++cy)
    for (int cx = 0; cx < grid.gx; ++cx) {
      const std::size_t c = static_cast<std::size_t>(cy) * static_cast<std::size_t>(grid.gx) + static_cast<std::size_t>(cx);
      for (std::uint32_t k = grid.start[c]; k < grid.start[c + 1]; ++k) {
        const double xi = grid.x[k], zi = grid.z[k], ai = grid.weight[k] + gap;
        const std::uint32_t i = grid.index[k];
        // Each pair once: in the disk's own cell the disks after it, and the
        // forward half of the cells around (uniting is idempotent besides).
        grid.forward(cx, cy, [&](std::uint32_t first, std::uint32_t last, double sx, double sz, bool own) {
          for (std::uint32_t j = own ? k + 1 : first; j < last; ++j) {
            const double dx = grid.x[j] + sx - xi, dz = grid.z[j] + sz - zi, reach = ai + grid.weight[j];
            if (dx * dx + dz * dz < reach * reach) sets.unite(i, grid.index[j]);
          }
        });
      }
    }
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
