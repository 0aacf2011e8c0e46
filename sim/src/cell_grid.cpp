#include "cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "granmovie/sim/error.hpp"

namespace granmovie::sim {

CellGrid::CellGrid(const PeriodicBox& box, double min_side, std::size_t particles, double smallest_radius) {
  nx_ = std::max(1, static_cast<int>(std::min(box.width / min_side, 1e9)));
  nz_ = std::max(1, static_cast<int>(std::min(box.height / min_side, 1e9)));
  const double max_cells = 1.25 * static_cast<double>(particles) + 64.0;
  while (static_cast<double>(nx_) * nz_ > max_cells && (nx_ > 3 || nz_ > 3)) {
    if (nx_ > 3) nx_ = std::max(3, nx_ / 2);
    if (nz_ > 3 && static_cast<double>(nx_) * nz_ > max_cells) nz_ = std::max(3, nz_ / 2);
  }
  cell_w_ = box.width / nx_;
  cell_h_ = box.height / nz_;
  // At most (w + 2 a_min)(h + 2 a_min) / (pi a_min^2) disjoint disks have
  // their centres in a cell, and never more than the particles there are;
  // in large dilute cells, a few times the mean occupancy is enough to start
  // with (a cluster makes the records grow).
  const double a = smallest_radius;
  const double bound = (cell_w_ + 2 * a) * (cell_h_ + 2 * a) / (std::numbers::pi * a * a);
  const double occupancy = static_cast<double>(particles) / static_cast<double>(cell_count());
  capacity_ = static_cast<int>(std::min({bound, static_cast<double>(particles), 4 * occupancy + 8})) + 2;
  stride_ = static_cast<std::size_t>(capacity_) + 1;
  records_.assign(cell_count() * stride_, 0);
  auto offsets = [](int count, std::array<int, 3>& off) {
    if (count >= 3) { off = {-1, 0, 1}; return 3; }
    if (count == 2) { off = {0, 1, 0}; return 2; }
    off = {0, 0, 0};
    return 1;
  };
  n_off_x_ = offsets(nx_, off_x_);
  n_off_z_ = offsets(nz_, off_z_);
}

std::int32_t CellGrid::insert(std::int32_t member, std::int32_t cell) {
  if (records_[static_cast<std::size_t>(cell) * stride_] >= capacity_) grow();
  std::int32_t* record = &records_[static_cast<std::size_t>(cell) * stride_];
  const std::int32_t slot = record[0]++;
  record[1 + slot] = member;
  return slot;
}

std::int32_t CellGrid::remove(std::int32_t cell, std::int32_t slot) {
  std::int32_t* record = &records_[static_cast<std::size_t>(cell) * stride_];
  const std::int32_t last = --record[0];
  const std::int32_t moved = record[1 + last];
  record[1 + slot] = moved;
  return last == slot ? -1 : moved;
}

void CellGrid::renumber(const std::vector<std::int32_t>& new_index) {
  for (std::size_t c = 0; c < cell_count(); ++c) {
    std::int32_t* record = &records_[c * stride_];
    for (std::int32_t k = 1; k <= record[0]; ++k) record[k] = new_index[static_cast<std::size_t>(record[k])];
  }
}

void CellGrid::clear() {
  for (std::size_t c = 0; c < cell_count(); ++c) records_[c * stride_] = 0;
}

// Doubles the capacity of every record, keeping each one's members in place.
void CellGrid::grow() {
  const int capacity = 2 * capacity_;
  const std::size_t stride = static_cast<std::size_t>(capacity) + 1;
  std::vector<std::int32_t> records(cell_count() * stride, 0);
  for (std::size_t c = 0; c < cell_count(); ++c)
    std::copy_n(&records_[c * stride_], 1 + records_[c * stride_], &records[c * stride]);
  capacity_ = capacity;
  stride_ = stride;
  records_ = std::move(records);
}

void CellGrid::restore(int capacity, std::vector<std::int32_t> records) {
  if (capacity < 1 || records.size() != cell_count() * (static_cast<std::size_t>(capacity) + 1))
    throw SimulationError("CellGrid: records do not fit the grid");
  capacity_ = capacity;
  stride_ = static_cast<std::size_t>(capacity) + 1;
  records_ = std::move(records);
}

}  // namespace granmovie::sim
