// EventLoop::renumber: the particles renumbered along the cells' Z-order
// curve at large N (the event loop calls it from its re-origin).

#include <algorithm>
#include <type_traits>

#include "event_loop.hpp"
#include "spatial_order.hpp"

namespace granmovie::sim {

// Renumbers the particles along a Z-order curve over the cells (the numbering
// the initial state starts with), as HOOMD-blue re-sorts its particles: as
// disks diffuse, particle numbers lose their order in space, and at large N
// every event then starts with cache misses on neighbours far away in
// memory (the rate fell to 0.35 of its small-system value at 10^5 disks).
// O(N), every `renumber_every` re-origins (16 events per particle): below 1 %
// of the run. Only above `renumber_from` disks, where the particle arrays
// outgrow the caches; smaller systems keep their numbering (and their bits).
void EventLoop::renumber() {
  if (cell_order.empty()) {
    cell_order.resize(cells.cell_count());
    for (std::size_t c = 0; c < cell_order.size(); ++c) cell_order[c] = static_cast<std::int32_t>(c);
    const auto key = [&](std::int32_t c) {
      return morton(static_cast<std::uint32_t>(c % cells.nx()), static_cast<std::uint32_t>(c / cells.nx()));
    };
    std::sort(cell_order.begin(), cell_order.end(), [&](std::int32_t a, std::int32_t b) { return key(a) < key(b); });
  }
  std::vector<std::int32_t> order;  // new index k was particle order[k]
  order.reserve(n);
  for (const std::int32_t c : cell_order)
    for (const std::int32_t i : cells.members(c)) order.push_back(i);
  std::vector<std::int32_t> new_index(n);
  for (std::size_t k = 0; k < n; ++k) new_index[static_cast<std::size_t>(order[k])] = static_cast<std::int32_t>(k);
  auto permute = [&](auto& values) {
    std::remove_reference_t<decltype(values)> out(values.size());
    for (std::size_t k = 0; k < n; ++k) out[k] = values[static_cast<std::size_t>(order[k])];
    values.swap(out);
  };
  permute(p.kin);
  permute(p.pred);
  permute(p.mass);
  permute(p.species);
  permute(p.last_collision);
  permute(p.last_contact);
  permute(p.id);
  if (!spins.empty()) {
    permute(spins.spin);
    permute(spins.inertia);
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (p.pred[k].partner >= 0) p.pred[k].partner = new_index[static_cast<std::size_t>(p.pred[k].partner)];
    if (p.last_contact[k].partner >= 0)
      p.last_contact[k].partner = new_index[static_cast<std::size_t>(p.last_contact[k].partner)];
    p.index_of[static_cast<std::size_t>(p.id[k])] = static_cast<std::int32_t>(k);
  }
  cells.renumber(new_index);
  lines.renumber(order);
  ++stats.renumberings;
  rebuild_queue();
}

}  // namespace granmovie::sim
