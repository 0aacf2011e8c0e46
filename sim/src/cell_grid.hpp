#pragma once
// CellGrid: linked cells over the periodic box, the neighbour search of the
// event loop and of the initial placement.
//
// Cells are no smaller than a given side (the largest contact distance), so
// every disk within contact reach of a point lies in the point's cell or in
// one of the 8 around it. Their number is capped at 1.25 per particle (plus
// 64): in a dilute gas the cells then hold about one disk or more, which
// costs nothing in correctness, and memory grows with N, never with the box
// area. Fewer, fuller cells also mean fewer crossings, and a crossing (an
// event) costs more than the candidates a fuller cell adds to a scan
// (contact_times.hpp): the one-size gas at area fraction 0.2 ran 1.2x faster
// with this cap than with 4 cells per particle, and the paper's mixture,
// whose cells hold 0.8 disks, is not capped at all. Each cell is a fixed-size record [count, members...], so a scan reads
// one contiguous record; a record that fills up doubles every record's
// capacity (rare: the first capacity comes from a packing bound).
//
// Members are kept in insertion order, a removal moving the cell's last
// member into the hole: scans visit them in an order that depends only on the
// history of the run, which keeps runs bit-identical.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "periodic_box.hpp"
#include "granmovie/sim/prefetch.hpp"

namespace granmovie::sim {

class CellGrid {
 public:
  struct Cell {
    std::int32_t x = 0, z = 0;
  };

  CellGrid() = default;
  // Cells at least `min_side` (m) wide and high, at most about 1.25 per particle.
  // `smallest_radius` (m) bounds how many disjoint disks a cell can hold.
  CellGrid(const PeriodicBox& box, double min_side, std::size_t particles, double smallest_radius);

  int nx() const { return nx_; }
  int nz() const { return nz_; }
  double cell_width() const { return cell_w_; }
  double cell_height() const { return cell_h_; }
  std::size_t cell_count() const { return static_cast<std::size_t>(nx_) * static_cast<std::size_t>(nz_); }

  // The cell of a point in [0, width] x [0, height] (the far edges go to the last cell).
  Cell cell_of(const Eigen::Vector2d& r) const {
    return {std::min(nx_ - 1, static_cast<std::int32_t>(r.x() / cell_w_)),
            std::min(nz_ - 1, static_cast<std::int32_t>(r.y() / cell_h_))};
  }
  std::int32_t index(std::int32_t x, std::int32_t z) const { return z * nx_ + x; }
  std::int32_t index(Cell c) const { return index(c.x, c.z); }
  // Cell coordinates one step outside the grid, wrapped back in.
  std::int32_t wrap_x(std::int32_t x) const { return x < 0 ? x + nx_ : (x >= nx_ ? x - nx_ : x); }
  std::int32_t wrap_z(std::int32_t z) const { return z < 0 ? z + nz_ : (z >= nz_ ? z - nz_ : z); }

  // The distinct offsets -1, 0, 1 along x and z (fewer when the grid has
  // fewer than 3 cells that way, so that no cell is visited twice).
  std::span<const int> offsets_x() const { return {off_x_.data(), static_cast<std::size_t>(n_off_x_)}; }
  std::span<const int> offsets_z() const { return {off_z_.data(), static_cast<std::size_t>(n_off_z_)}; }
  // The distinct columns (rows) within one of column x (row z), wrapped, in
  // the order of offsets_x (offsets_z); returns how many (3, or fewer in a
  // grid that narrow).
  std::size_t columns_around(std::int32_t x, std::array<std::int32_t, 3>& out) const {
    for (std::size_t k = 0; k < static_cast<std::size_t>(n_off_x_); ++k) out[k] = wrap_x(x + off_x_[k]);
    return static_cast<std::size_t>(n_off_x_);
  }
  std::size_t rows_around(std::int32_t z, std::array<std::int32_t, 3>& out) const {
    for (std::size_t k = 0; k < static_cast<std::size_t>(n_off_z_); ++k) out[k] = wrap_z(z + off_z_[k]);
    return static_cast<std::size_t>(n_off_z_);
  }
  // The same without wrapping: the columns (rows) within one of x (z) that
  // exist, in ascending order (a side closed by walls has no neighbour
  // beyond its edge).
  std::size_t columns_within(std::int32_t x, std::array<std::int32_t, 3>& out) const {
    return within(x, nx_, out);
  }
  std::size_t rows_within(std::int32_t z, std::array<std::int32_t, 3>& out) const { return within(z, nz_, out); }
  // At least 3 cells both ways: a move to the next cell brings exactly one new
  // row (or column) of 3 cells into the neighbourhood.
  bool full_stencil() const { return nx_ >= 3 && nz_ >= 3; }

  // Calls f(cell index) for the cell of c and each distinct neighbour.
  template <class F>
  void for_each_neighbour(Cell c, F&& f) const {
    for (int dz : offsets_z()) {
      const std::int32_t z = wrap_z(c.z + dz);
      for (int dx : offsets_x()) f(index(wrap_x(c.x + dx), z));
    }
  }

  // The members of the cells (x, z), x in xs and z in zs, row by row, copied
  // to `out`, which has room for gather_room(cells) ints; returns how many.
  // One pass for a whole neighbourhood: in a dilute gas a cell holds about
  // one disk, and a scan per cell would pay its set-up each time.
  std::size_t gather_room(std::size_t cells) const { return cells * static_cast<std::size_t>(capacity_) + 4; }
  std::size_t gather(std::span<const std::int32_t> xs, std::span<const std::int32_t> zs,
                     std::int32_t* __restrict out) const {
    const std::int32_t* const records = records_.data();
    const std::size_t stride = stride_, row = static_cast<std::size_t>(nx_) * stride_;
    const bool blocks = capacity_ >= 4;
    std::size_t count = 0;
    for (const std::int32_t z : zs)
      for (const std::int32_t x : xs) {
        const std::int32_t* record = records + static_cast<std::size_t>(z) * row + static_cast<std::size_t>(x) * stride;
        const auto members = static_cast<std::size_t>(record[0]);
        // Up to 4 members as one 16-byte copy (the rest of it lies within the
        // record, and within `out`'s room), not a call to memcpy.
        if (blocks && members <= 4) {
          std::memcpy(out + count, record + 1, 4 * sizeof(std::int32_t));
        } else {
          for (std::size_t k = 0; k < members; ++k) out[count + k] = record[1 + k];
        }
        count += members;
      }
    return count;
  }

  // Asks for the records of the cells (x, z), x in xs and z in zs, ahead of
  // a gather: their counts and first members.
  void prefetch(std::span<const std::int32_t> xs, std::span<const std::int32_t> zs) const {
    const std::size_t last = records_.size() - 1;
    for (const std::int32_t z : zs)
      for (const std::int32_t x : xs) {
        const std::size_t at =
            (static_cast<std::size_t>(z) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x)) * stride_;
        prefetch_line(&records_[at]);
        prefetch_line(&records_[std::min(at + 4, last)]);  // the end of gather's 16-byte copy
      }
  }

  // Calls f(member) for each member of the cells (x, z), x in xs and z in
  // zs, in gather's order, without copying them out.
  template <class F>
  void for_each_member(std::span<const std::int32_t> xs, std::span<const std::int32_t> zs, F&& f) const {
    for (const std::int32_t z : zs)
      for (const std::int32_t x : xs) {
        const std::int32_t* record = records_.data() + (static_cast<std::size_t>(z) * static_cast<std::size_t>(nx_) +
                                                        static_cast<std::size_t>(x)) * stride_;
        for (std::int32_t k = 1; k <= record[0]; ++k) f(record[k]);
      }
  }

  // Membership. insert returns the member's slot in its cell; remove moves the
  // cell's last member into the freed slot and returns that member (or -1).
  std::int32_t insert(std::int32_t member, std::int32_t cell);
  std::int32_t remove(std::int32_t cell, std::int32_t slot);
  std::span<const std::int32_t> members(std::int32_t cell) const {
    const std::int32_t* record = &records_[static_cast<std::size_t>(cell) * stride_];
    return {record + 1, static_cast<std::size_t>(record[0])};
  }
  void clear();
  // Every member m becomes new_index[m] (particles renumbered; places kept).
  void renumber(const std::vector<std::int32_t>& new_index);

  // For checkpoints: the records as they are, and their capacity.
  const std::vector<std::int32_t>& records() const { return records_; }
  int capacity() const { return capacity_; }
  void restore(int capacity, std::vector<std::int32_t> records);

 private:
  void grow();
  static std::size_t within(std::int32_t at, std::int32_t count, std::array<std::int32_t, 3>& out) {
    std::size_t k = 0;
    for (std::int32_t c = std::max(0, at - 1); c <= std::min(count - 1, at + 1); ++c) out[k++] = c;
    return k;
  }

  int nx_ = 1, nz_ = 1;
  double cell_w_ = 0, cell_h_ = 0;
  int capacity_ = 0;
  std::size_t stride_ = 1;  // ints per record: count + capacity
  std::vector<std::int32_t> records_;
  std::array<int, 3> off_x_{}, off_z_{};
  int n_off_x_ = 0, n_off_z_ = 0;
};

}  // namespace granmovie::sim
