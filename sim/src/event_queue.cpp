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
    const Node& a = nodes_[2 * parent];
    const Node& b = nodes_[2 * parent + 1];
    const Node& winner = earlier(b, a) ? b : a;
    // Early exit: the parent's winner was another slot and stays so.
    if (nodes_[parent].slot != s && winner.slot == nodes_[parent].slot) return;
    nodes_[parent] = winner;
    n = parent;
  }
}

void EventQueue::shift(double dt) {
  for (auto& node : nodes_) node.time -= dt;
}

}  // namespace granmovie::sim
