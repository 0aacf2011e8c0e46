#pragma once
// Every pair of disks nearer than a reach, each once, in O(N) at any
// density: the disks are sorted by cell of a grid whose cells are no
// smaller than the reach (a counting sort), and each cell is paired with
// itself and with the distinct cells around it that come after it. Along a
// periodic side the grid wraps and separations are minimum images; along a
// walled side it does not. With fewer than 3 cells along a periodic side a
// cell's neighbours repeat, and are visited once each. (Allen & Tildesley,
// Computer Simulation of Liquids, 2nd ed., 2017, section 5.3: cell lists.)
// Private to granmovie::analysis.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "granmovie/analysis/box_geometry.hpp"
#include "granmovie/analysis/error.hpp"
#include "granmovie/frame.hpp"

namespace granmovie::analysis::detail {

class PairScan {
 public:
  // Sorts the frame's disks into cells of at least `reach` (m); disks whose
  // positions are not finite are left out (a damaged frame), and listed.
  PairScan(const Frame& frame, const BoxGeometry& box, double reach);

  // visit(i, j, dx, dz) for every pair i < j (frame indices, either order)
  // with dx^2 + dz^2 < reach^2, (dx, dz) = position j - position i (minimum image).
  template <class Visit>
  void for_each_pair(Visit visit) const {
    const double r2 = reach_ * reach_;
    std::int64_t cells_near[9];
    for (std::int64_t cy = 0; cy < gz_; ++cy)
      for (std::int64_t cx = 0; cx < gx_; ++cx) {
        const std::int64_t c = cy * gx_ + cx;
        const int count = neighbours(cx, cy, cells_near);
        for (int n = 0; n < count; ++n) {
          const std::int64_t d = cells_near[n];
          if (d < c) continue;  // met from the other cell
          for (std::uint32_t a = start_[c]; a < start_[c + 1]; ++a) {
            const double xa = x_[a], za = z_[a];
            for (std::uint32_t b = d == c ? a + 1 : start_[d]; b < start_[d + 1]; ++b) {
              const double dx = box_.image_x(x_[b] - xa), dz = box_.image_z(z_[b] - za);
              if (dx * dx + dz * dz < r2) visit(index_[a], index_[b], dx, dz);
            }
          }
        }
      }
  }
  const std::vector<std::uint32_t>& left_out() const { return left_out_; }

 private:
  // The distinct cells of the 3 x 3 block around (cx, cy), into `out`.
  int neighbours(std::int64_t cx, std::int64_t cy, std::int64_t out[9]) const;

  BoxGeometry box_;
  double reach_;
  std::int64_t gx_ = 1, gz_ = 1;
  std::vector<std::uint32_t> start_;  // per cell, and one past the last
  std::vector<double> x_, z_;         // per placed disk, in cell order
  std::vector<std::uint32_t> index_;  // per placed disk: its index in the frame
  std::vector<std::uint32_t> left_out_;
};

inline PairScan::PairScan(const Frame& frame, const BoxGeometry& box, double reach) : box_(box), reach_(reach) {
  if (!(reach > 0 && reach < box.reach_limit()))
    throw AnalysisError("analysis: a reach of " + std::to_string(reach) + " m must be positive and below " +
                        std::to_string(box.reach_limit()) +
                        " m (half of each periodic side of the box, and each walled side)");
  const std::size_t n = frame.size();
  // Cells of about 2 disks at the least: smaller ones cost more loops than
  // the distances they save.
  const double side = std::max(reach, std::sqrt(2 * box.area() / static_cast<double>(std::max<std::size_t>(n, 1))));
  gx_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(box.width / side));
  gz_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(box.height / side));
  const std::size_t cells = static_cast<std::size_t>(gx_ * gz_);
  const double per_x = static_cast<double>(gx_) / box.width, per_z = static_cast<double>(gz_) / box.height;
  std::vector<std::uint32_t> cell(n);
  std::vector<std::uint32_t> count(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const double px = frame.position[i][0], pz = frame.position[i][1];
    if (!std::isfinite(px) || !std::isfinite(pz)) {
      cell[i] = static_cast<std::uint32_t>(cells);
      left_out_.push_back(static_cast<std::uint32_t>(i));
      continue;
    }
    const auto cx = static_cast<std::int64_t>(std::clamp(px * per_x, 0.0, static_cast<double>(gx_ - 1)));
    const auto cz = static_cast<std::int64_t>(std::clamp(pz * per_z, 0.0, static_cast<double>(gz_ - 1)));
    cell[i] = static_cast<std::uint32_t>(cz * gx_ + cx);
    ++count[cell[i]];
  }
  start_.assign(cells + 1, 0);
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] = start_[c] + count[c];
  const std::size_t placed = start_[cells];
  x_.resize(placed);
  z_.resize(placed);
  index_.resize(placed);
  std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (cell[i] == cells) continue;
    const std::uint32_t k = next[cell[i]]++;
    x_[k] = frame.position[i][0];
    z_[k] = frame.position[i][1];
    index_[k] = static_cast<std::uint32_t>(i);
  }
}

inline int PairScan::neighbours(std::int64_t cx, std::int64_t cy, std::int64_t out[9]) const {
  int count = 0;
  for (std::int64_t oy = -1; oy <= 1; ++oy)
    for (std::int64_t ox = -1; ox <= 1; ++ox) {
      std::int64_t nx = cx + ox, ny = cy + oy;
      if (nx < 0 || nx >= gx_) {
        if (!box_.periodic_x) continue;
        nx = (nx + gx_) % gx_;
      }
      if (ny < 0 || ny >= gz_) {
        if (!box_.periodic_z) continue;
        ny = (ny + gz_) % gz_;
      }
      const std::int64_t d = ny * gx_ + nx;
      if (std::find(out, out + count, d) == out + count) out[count++] = d;
    }
  return count;
}

}  // namespace granmovie::analysis::detail
