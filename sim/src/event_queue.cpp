#include "granmovie/sim/event_queue.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace granmovie::sim {

namespace {
constexpr double infinity = std::numeric_limits<double>::infinity();
}

EventQueue::EventQueue(std::size_t slots) {
  if (slots == 0 || slots >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw std::length_error("EventQueue: slot count out of range");
  slot_.assign(slots, Slot{infinity, none, -1, -1, 0});
  // About four buckets per slot: with a width of a few event intervals the
  // year then spans several mean free times and the overflow stays small.
  while (buckets_ < 4 * slots) buckets_ *= 2;
  overflow_ = static_cast<std::int32_t>(buckets_);
  head_.assign(buckets_ + 1, -1);
}

std::int64_t EventQueue::bucket_of(double t) const {
  const double b = (t - base_) * inverse_width_;
  // Truncated, not floored (std::floor is a dozen instructions without
  // SSE4.1): the two differ only below the base, where a slot belongs to the
  // current bucket's heap either way, and so -1 stands for every such time.
  // Far-future times saturate (they live in the overflow list anyway).
  if (!(b >= 0)) return -1;
  return b < 4e18 ? static_cast<std::int64_t>(b) : std::numeric_limits<std::int64_t>::max() / 2;
}

void EventQueue::update(std::size_t slot, double time) {
  assert(slot < slot_.size());
  const auto s = static_cast<std::uint32_t>(slot);
  const std::int64_t b = time < infinity ? bucket_of(time) : 0;
  if (defer_inserts_) {
    update_deferred(s, time, b);
    return;
  }
  // The new bucket's head is a likely cache miss at large N: asked for now,
  // it arrives while remove() unlinks the slot from its old place.
  if (time < infinity && b > current_ && b < current_ + static_cast<std::int64_t>(buckets_))
    prefetch_line(&head_[static_cast<std::size_t>(b & static_cast<std::int64_t>(buckets_ - 1))]);
  remove(s);
  slot_[slot].time = time;
  insert(s, b);
}

// With deferred inserts: a slot bound for a later bucket within the year is
// linked in a few updates from now (pending_), its head asked for now.
void EventQueue::update_deferred(std::uint32_t s, double time, std::int64_t b) {
  const bool later = time < infinity && b > current_ && b < current_ + static_cast<std::int64_t>(buckets_);
  if (later) prefetch_line(&head_[static_cast<std::size_t>(b & static_cast<std::int64_t>(buckets_ - 1))]);
  if (slot_[s].where == pending) {
    drop_pending(s);
    --in_lists_;
    slot_[s].where = none;
  } else {
    remove(s);
  }
  slot_[s].time = time;
  if (!later) {
    insert(s, b);
    return;
  }
  if (pending_count_ == pending_capacity) link_oldest_pending();
  pending_[pending_count_++] = {s, b};
  slot_[s].where = pending;
  ++in_lists_;
}

void EventQueue::defer_inserts(bool on) {
  if (!on)
    while (pending_count_ > 0) link_oldest_pending();
  defer_inserts_ = on;
}

void EventQueue::link_oldest_pending() {
  const Pending oldest = pending_[0];
  std::copy(pending_.begin() + 1, pending_.begin() + static_cast<std::ptrdiff_t>(pending_count_), pending_.begin());
  --pending_count_;
  list_push(static_cast<std::int32_t>(oldest.bucket & static_cast<std::int64_t>(buckets_ - 1)), oldest.slot);
}

// The slots pending for the current bucket, straight into its heap.
void EventQueue::pour_pending() {
  for (std::size_t k = 0; k < pending_count_;) {
    if (pending_[k].bucket != current_) {
      ++k;
      continue;
    }
    const std::uint32_t slot = pending_[k].slot;
    drop_pending(slot);
    --in_lists_;
    heap_push(slot);
  }
}

void EventQueue::drop_pending(std::uint32_t slot) {
  std::size_t k = 0;
  while (k < pending_count_ && pending_[k].slot != slot) ++k;
  assert(k < pending_count_);  // where == pending exactly while the slot is in pending_
  if (k == pending_count_) return;
  std::copy(pending_.begin() + static_cast<std::ptrdiff_t>(k) + 1,
            pending_.begin() + static_cast<std::ptrdiff_t>(pending_count_), pending_.begin() + static_cast<std::ptrdiff_t>(k));
  --pending_count_;
}

void EventQueue::insert(std::uint32_t slot) {
  insert(slot, slot_[slot].time < infinity ? bucket_of(slot_[slot].time) : 0);
}

void EventQueue::insert(std::uint32_t slot, std::int64_t b) {
  if (!(slot_[slot].time < infinity)) {
    slot_[slot].where = none;
    return;
  }
  if (b <= current_) {
    heap_push(slot);
  } else if (b < current_ + static_cast<std::int64_t>(buckets_)) {
    list_push(static_cast<std::int32_t>(b & static_cast<std::int64_t>(buckets_ - 1)), slot);
    ++in_lists_;
  } else {
    list_push(overflow_, slot);
    ++in_overflow_;
  }
}

void EventQueue::remove(std::uint32_t slot) {
  const std::int32_t w = slot_[slot].where;
  assert(w != pending);  // pending slots leave through update_deferred or pour_pending
  if (w == none) return;
  if (w == in_heap) {
    heap_remove(slot);
  } else {
    list_remove(slot);
    if (w == overflow_) --in_overflow_;
    else --in_lists_;
  }
  slot_[slot].where = none;
}

void EventQueue::list_push(std::int32_t list, std::uint32_t slot) {
  const std::int32_t first = head_[static_cast<std::size_t>(list)];
  slot_[slot].next = first;
  slot_[slot].prev = -1;
  if (first >= 0) slot_[static_cast<std::size_t>(first)].prev = static_cast<std::int32_t>(slot);
  head_[static_cast<std::size_t>(list)] = static_cast<std::int32_t>(slot);
  slot_[slot].where = list;
}

void EventQueue::list_remove(std::uint32_t slot) {
  const std::int32_t p = slot_[slot].prev, n = slot_[slot].next;
  if (p >= 0) slot_[static_cast<std::size_t>(p)].next = n;
  else head_[static_cast<std::size_t>(slot_[slot].where)] = n;
  if (n >= 0) slot_[static_cast<std::size_t>(n)].prev = p;
}

// Moves the calendar to the next bucket that holds anything, pouring its list
// into the heap; once a year, brings overflow slots that are now within reach.
void EventQueue::advance() {
  if (in_lists_ == 0) {
    if (in_overflow_ == 0) return;
    // Nothing within the year: jump straight to the earliest overflow slot's year.
    std::int64_t earliest = std::numeric_limits<std::int64_t>::max();
    for (std::int32_t s = head_[static_cast<std::size_t>(overflow_)]; s >= 0; s = slot_[static_cast<std::size_t>(s)].next)
      earliest = std::min(earliest, bucket_of(slot_[static_cast<std::size_t>(s)].time));
    current_ = earliest - 1;
  }
  ++current_;
  if ((current_ & static_cast<std::int64_t>(buckets_ - 1)) == 0 || in_lists_ == 0) {
    for (std::int32_t s = head_[static_cast<std::size_t>(overflow_)]; s >= 0;) {
      const auto slot = static_cast<std::uint32_t>(s);
      s = slot_[slot].next;
      if (bucket_of(slot_[slot].time) < current_ + static_cast<std::int64_t>(buckets_)) {
        list_remove(slot);
        --in_overflow_;
        insert(slot);
      }
    }
  }
  if (pending_count_ > 0) pour_pending();
  const auto list = static_cast<std::size_t>(current_ & static_cast<std::int64_t>(buckets_ - 1));
  for (std::int32_t s = head_[list]; s >= 0;) {
    const auto slot = static_cast<std::uint32_t>(s);
    s = slot_[slot].next;
    --in_lists_;
    heap_push(slot);
  }
  head_[list] = -1;
}

std::size_t EventQueue::top() {
  while (heap_.empty() && (in_lists_ > 0 || in_overflow_ > 0)) advance();
  return heap_.empty() ? 0 : heap_.front();
}

std::size_t EventQueue::peek(std::uint32_t* out, std::size_t count) const {
  std::size_t k = 0;
  for (std::size_t h = 1; h < heap_.size() && k < count; ++h) out[k++] = heap_[h];
  const auto mask = static_cast<std::int64_t>(buckets_ - 1);
  auto head = [&](std::int64_t b) { return head_[static_cast<std::size_t>(b & mask)]; };
  const std::int64_t year = static_cast<std::int64_t>(buckets_) - 1;
  const std::int64_t last = current_ + std::min(peek_buckets, year);
  // A bucket's first two slots: the first's record, which holds the link to
  // the second, was asked for while the bucket was still beyond the range
  // (below), and the second's is asked for now, for the rounds to come.
  std::int64_t b = current_ + 1;
  for (; b <= last && k < count; ++b) {
    const std::int32_t s = head(b);
    if (s < 0) continue;
    out[k++] = static_cast<std::uint32_t>(s);
    const std::int32_t second = slot_[static_cast<std::size_t>(s)].next;
    if (second >= 0 && k < count) {
      out[k++] = static_cast<std::uint32_t>(second);
      prefetch_object(slot_[static_cast<std::size_t>(second)]);
    }
  }
  const std::int64_t beyond = std::min(b + peek_buckets / 4, current_ + year);
  for (; b <= beyond; ++b)
    if (const std::int32_t s = head(b); s >= 0) prefetch_object(slot_[static_cast<std::size_t>(s)]);
  return k;
}

double EventQueue::top_time() {
  const std::size_t s = top();
  return heap_.empty() ? infinity : slot_[s].time;
}

void EventQueue::shift(double dt) {
  for (auto& s : slot_) s.time -= dt;
  rebuild();
}

void EventQueue::rebuild() {
  // Width: a few mean intervals between pending events, estimated from the
  // spread of the pending times (each slot's time is about one interval
  // between its own events ahead; n slots share it). The mean is taken twice,
  // the second time without times more than 10 means ahead: a few far slots
  // (the end of a long run, the next frame) would otherwise stretch the
  // width, pour nearly every slot into the current bucket's heap and turn
  // the calendar into a binary heap (measured: 4x the heap work at 10^4 disks).
  double earliest = infinity, sum = 0;
  std::size_t finite = 0;
  for (const auto& s : slot_)
    if (const double t = s.time; t < infinity) {
      earliest = std::min(earliest, t);
      sum += t;
      ++finite;
    }
  if (finite > 1) {
    double mean_ahead = sum / static_cast<double>(finite) - earliest;
    double near_sum = 0;
    std::size_t near = 0;
    for (const auto& s : slot_)
      if (const double ahead = s.time - earliest; ahead <= 10 * mean_ahead) {
        near_sum += ahead;
        ++near;
      }
    if (near > 1) mean_ahead = near_sum / static_cast<double>(near);
    if (mean_ahead > 0) width_ = 2.0 * mean_ahead / static_cast<double>(finite);
  }
  inverse_width_ = 1.0 / width_;
  base_ = finite > 0 ? earliest : 0;
  current_ = 0;
  std::fill(head_.begin(), head_.end(), -1);
  heap_.clear();
  in_lists_ = in_overflow_ = 0;
  pending_count_ = 0;
  for (std::size_t s = 0; s < slot_.size(); ++s) {
    slot_[s].where = none;
    insert(static_cast<std::uint32_t>(s));
  }
}

// --- the heap of the current bucket ------------------------------------------------

void EventQueue::heap_push(std::uint32_t slot) {
  slot_[slot].where = in_heap;
  slot_[slot].heap_position = static_cast<std::uint32_t>(heap_.size());
  heap_.push_back(slot);
  sift_up(heap_.size() - 1);
}

void EventQueue::heap_remove(std::uint32_t slot) {
  const std::size_t at = slot_[slot].heap_position;
  const std::uint32_t last = heap_.back();
  heap_.pop_back();
  if (at == heap_.size()) return;
  heap_[at] = last;
  slot_[last].heap_position = static_cast<std::uint32_t>(at);
  sift_up(at);
  sift_down(slot_[last].heap_position);
}

void EventQueue::sift_up(std::size_t at) {
  const std::uint32_t slot = heap_[at];
  while (at > 0) {
    const std::size_t parent = (at - 1) / 2;
    if (!before(slot, heap_[parent])) break;
    heap_[at] = heap_[parent];
    slot_[heap_[at]].heap_position = static_cast<std::uint32_t>(at);
    at = parent;
  }
  heap_[at] = slot;
  slot_[slot].heap_position = static_cast<std::uint32_t>(at);
}

void EventQueue::sift_down(std::size_t at) {
  const std::uint32_t slot = heap_[at];
  const std::size_t n = heap_.size();
  while (true) {
    std::size_t child = 2 * at + 1;
    if (child >= n) break;
    if (child + 1 < n && before(heap_[child + 1], heap_[child])) ++child;
    if (!before(heap_[child], slot)) break;
    heap_[at] = heap_[child];
    slot_[heap_[at]].heap_position = static_cast<std::uint32_t>(at);
    at = child;
  }
  heap_[at] = slot;
  slot_[slot].heap_position = static_cast<std::uint32_t>(at);
}

}  // namespace granmovie::sim
