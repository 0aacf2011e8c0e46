#include "granmovie/sim/event_queue.hpp"

#include <cassert>
#include <limits>
#include <stdexcept>

namespace granmovie::sim {

EventQueue::EventQueue(std::size_t slots) : slots_(slots), leaves_(1) {
  if (slots >= std::numeric_limits<std::uint32_t>::max()) throw std::length_error("EventQueue: too many slots");
  while (leaves_ < slots) leaves_ *= 2;
  nodes_.assign(2 * leaves_, Node{std::numeric_limits<double>::infinity(), 0});
  for (std::size_t i = 0; i < leaves_; ++i) nodes_[leaves_ + i].slot = static_cast<std::uint32_t>(i);
  for (std::size_t n = leaves_ - 1; n >= 1; --n) nodes_[n] = nodes_[2 * n];
}

void EventQueue::update(std::size_t slot, double time) {
  assert(slot < slots_);
  std::size_t n = leaves_ + slot;
  nodes_[n].time = time;
  const auto s = static_cast<std::uint32_t>(slot);
  while (n > 1) {
    const std::size_t parent = n / 2;
    // The left child holds the lower slots, so it wins ties; the winner is
    // picked by index arithmetic, not a branch (the comparison is random and
    // a mispredicted branch per level would dominate the cost).
    const std::size_t left = 2 * parent;
    const std::size_t winner = left + static_cast<std::size_t>(nodes_[left + 1].time < nodes_[left].time);
    const std::uint32_t previous = nodes_[parent].slot;
    // Early exit: the parent's winner was another slot and stays so.
    if (previous != s && nodes_[winner].slot == previous) return;
    nodes_[parent] = nodes_[winner];
    n = parent;
  }
}

void EventQueue::shift(double dt) {
  for (auto& node : nodes_) node.time -= dt;
}

}  // namespace granmovie::sim
