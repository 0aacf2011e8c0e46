#pragma once
// EventQueue: the earliest of a fixed set of slots, each holding one time.
//
// The simulation keeps exactly one pending event per particle (its earliest
// collision or crossing) plus one per kind of scheduled event, so the queue is
// a set of slots whose times change, not a heap of pushed events.
//
// It is a calendar queue (Brown 1988; the layout of Smallenburg's EDMD): time
// is cut into buckets of equal width; slots due in the current bucket sit in a
// small binary heap, later ones in a doubly linked list per bucket (a circular
// "year" of buckets), and the few beyond the year in an overflow list that is
// looked at once a year. Update and pop cost O(1) on average instead of the
// O(log N) of a heap or tournament tree, whose cache misses and unpredictable
// branches dominated the event loop at large N. The bucket width adapts: every
// rebuild() (at each clock re-origin) sets it to a few mean intervals between
// events, read off the pending times.

#include <array>
#include <cstdint>
#include <vector>
#include "granmovie/sim/prefetch.hpp"

namespace granmovie::sim {

class EventQueue {
 public:
  explicit EventQueue(std::size_t slots);

  std::size_t slots() const { return slot_.size(); }
  // Sets the time of a slot (infinity = nothing pending).
  void update(std::size_t slot, double time);
  double time(std::size_t slot) const { return slot_[slot].time; }
  // The slot with the earliest time (lowest index among equal times), and that
  // time (infinity when nothing is pending). May advance the calendar.
  std::size_t top();
  double top_time();
  // Up to `count` slots due soon after the top, written to `out`, the likely
  // next first: the rest of the current bucket's heap in its array order,
  // then the first two slots of each of the next peek_buckets buckets. A
  // hint for the event loop's look-ahead (look_ahead.hpp), not an order: the
  // heap is sorted only at its root, a bucket's third slot is found only
  // when the bucket comes due, and slots still pending (deferred inserts,
  // below: the last few updated, whose records are in cache anyway) are not
  // shown. It reads only what is in cache (the heap, the
  // bucket heads, slot records it asked for in earlier calls), prefetches
  // the slot records the calls to come will read, and changes nothing. Call
  // after top().
  static constexpr std::int64_t peek_buckets = 16;
  std::size_t peek(std::uint32_t* out, std::size_t count) const;
  // Prefetches a slot's record (its time and list links), and once that has
  // arrived, the records of its list neighbours, which its next update
  // writes.
  void prefetch(std::size_t slot) const { prefetch_object(slot_[slot]); }
  void prefetch_neighbours(std::size_t slot) const {
    const Slot& s = slot_[slot];
    if (s.where < 0) return;
    if (s.prev >= 0) prefetch_object(slot_[static_cast<std::size_t>(s.prev)]);
    if (s.next >= 0) prefetch_object(slot_[static_cast<std::size_t>(s.next)]);
  }
  // Inserts into later buckets deferred (below, pending_) or made at once;
  // the order of the slots is the same either way. Off by default: below
  // the cache's size deferring costs more than the wait it saves.
  void defer_inserts(bool on);
  // Subtracts dt from every time (the clock re-origin) and rebuilds.
  void shift(double dt);
  // Re-buckets every slot with a bucket width fitted to the pending times.
  void rebuild();

 private:
  static constexpr std::int32_t none = -1;     // infinite time: stored nowhere
  static constexpr std::int32_t in_heap = -2;  // due in the current bucket
  static constexpr std::int32_t pending = -3;  // bound for a later bucket, not linked in yet
  std::int64_t bucket_of(double t) const;
  void insert(std::uint32_t slot);
  void insert(std::uint32_t slot, std::int64_t bucket);  // bucket_of(its time), known
  void remove(std::uint32_t slot);  // not a pending slot
  void list_push(std::int32_t list, std::uint32_t slot);
  void list_remove(std::uint32_t slot);
  void advance();
  void update_deferred(std::uint32_t slot, double time, std::int64_t bucket);
  void pour_pending();
  void link_oldest_pending();
  void drop_pending(std::uint32_t slot);
  bool before(std::uint32_t a, std::uint32_t b) const {
    return slot_[a].time < slot_[b].time || (slot_[a].time == slot_[b].time && a < b);
  }
  void heap_push(std::uint32_t slot);
  void heap_remove(std::uint32_t slot);
  void sift_up(std::size_t at);
  void sift_down(std::size_t at);

  // Everything about one slot in one record: an update touches one cache line
  // of its own (plus its list neighbours').
  struct Slot {
    double time;
    std::int32_t where;  // none, in_heap, a bucket index, or overflow_
    std::int32_t next, prev;
    std::uint32_t heap_position;
  };
  std::vector<Slot> slot_;
  std::vector<std::int32_t> head_;   // per bucket, then the overflow list
  std::vector<std::uint32_t> heap_;
  std::size_t buckets_ = 1;          // a power of two
  std::int32_t overflow_ = 1;        // index of the overflow list in head_
  std::size_t in_lists_ = 0;         // slots in bucket lists (not overflow)
  std::size_t in_overflow_ = 0;
  double base_ = 0, width_ = 1, inverse_width_ = 1;
  std::int64_t current_ = 0;         // absolute index of the current bucket
  // Inserts into a later bucket wait here a few updates, their bucket's head
  // prefetched, so that linking them in (a read of that head, a random line
  // at large N) finds it in cache rather than waiting for it. Oldest first;
  // counted in in_lists_. A pending slot is linked into its bucket's list
  // when 8 newer ones push it out, or poured straight into the heap when the
  // calendar reaches its bucket first (advance), so every one is met in
  // time. Results do not depend on it: the heap orders slots by (time, slot)
  // whatever their order of arrival.
  static constexpr std::size_t pending_capacity = 8;
  struct Pending {
    std::uint32_t slot;
    std::int64_t bucket;
  };
  std::array<Pending, pending_capacity> pending_{};
  std::size_t pending_count_ = 0;
  bool defer_inserts_ = false;
};

}  // namespace granmovie::sim
