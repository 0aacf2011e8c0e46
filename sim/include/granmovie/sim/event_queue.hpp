#pragma once
// EventQueue: the earliest of a fixed set of slots, each holding one time.
//
// The simulation keeps exactly one pending event per particle (its earliest
// collision or crossing) plus one per kind of scheduled event, so the queue is
// a set of slots whose times change, not a heap of pushed events. It is a
// tournament tree (complete binary tree over the slots; every inner node holds
// the earlier of its two children): update is one walk from a leaf to the
// root, O(log n) with an early exit when the winner does not change, and the
// minimum is the root. No position map, no allocation after construction.

#include <cstdint>
#include <vector>

namespace granmovie::sim {

class EventQueue {
 public:
  explicit EventQueue(std::size_t slots);

  std::size_t slots() const { return slots_; }
  // Sets the time of a slot (infinity = nothing pending).
  void update(std::size_t slot, double time);
  double time(std::size_t slot) const { return nodes_[leaves_ + slot].time; }
  // The slot with the earliest time (lowest index among equal times) and that time.
  std::size_t top() const { return nodes_[1].slot; }
  double top_time() const { return nodes_[1].time; }
  // Subtracts dt from every time: the clock re-origin.
  void shift(double dt);

 private:
  struct Node {
    double time;
    std::uint32_t slot;
  };
  std::size_t slots_;
  std::size_t leaves_;  // power of two >= slots_
  std::vector<Node> nodes_;  // 1-based heap layout; leaves at [leaves_, 2 leaves_)
};

}  // namespace granmovie::sim
