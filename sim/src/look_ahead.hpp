#pragma once
// LookAhead: the bookkeeping of the event loop's prefetch pipeline.
//
// Past the cache, an event waits on a chain of dependent loads: its
// particle's records (found from the queue), its cells' records (found from
// the particle), the candidates' kinematics (found from the cells), and for a
// collision the same again for the partner (found from the prediction). Each
// link is a full memory latency, and a link can only be asked for once the
// one before it has arrived. The pipeline (after the group and
// software-pipelined prefetching of Chen, Ailamaki, Gibbons and Mowry,
// ICDE 2004, and the asynchronous memory access chaining of Kocberber et al.,
// VLDB 2015) keeps the chains of the next `depth` events in flight at once:
// before each event, every upcoming event the queue shows (EventQueue::peek)
// advances one link, reading only what an earlier round prefetched, so that
// its waits overlap the current event's work instead of following it.
//
// A prefetch is a hint. The current event may change which event comes
// next, or what it will touch; then some lines were fetched for nothing and
// nothing else happens: the pipeline only reads, and results are the same
// bits at every depth.

#include <algorithm>
#include <array>
#include <cstdint>

namespace granmovie::sim {

struct LookAhead {
  // The links of an event's chain, one per round, in order (EventLoopOf::
  // prefetch_link): its particle; then its cells and its partner; then its
  // candidates and the partner's cells; then the partner's candidates.
  static constexpr int links = 4;
  static constexpr std::size_t max_depth = 8;
  // The upcoming events remembered: the `depth` first are in flight; the
  // `spare` after them keep the links they had, should an event due earlier
  // push them back for a while.
  static constexpr std::size_t spare = 2;
  static constexpr std::size_t remembered = max_depth + spare;

  // Cells x in xs, z in zs that an event scans, and for a cell crossing the
  // cell it joins (the one it leaves is its particle's own).
  struct Stencil {
    std::array<std::int32_t, 3> xs{}, zs{};
    std::uint8_t columns = 0, rows = 0;
    bool crossing = false;
    std::int32_t joins_x = 0, joins_z = 0;
  };
  // An upcoming event, and what the links so far found out about it.
  struct Event {
    std::uint32_t slot = 0;
    std::uint8_t done = 0;     // links asked for
    std::int32_t partner = -1; // of a collision (link 1 on)
    Stencil own, partners;     // the cells it scans (link 1 on), its partner's (link 2 on)
  };

  std::size_t depth = 0;  // upcoming events in flight; 0 = off
  // The remembered events, in the queue's order of the last round: their
  // slots (searched every round) and their places in a pool that does not
  // move (an event is not copied from round to round).
  std::array<std::uint32_t, remembered> slots{};
  std::array<std::uint8_t, remembered> places{};
  std::size_t count = 0;
  std::array<Event, 2 * remembered> pool{};
  static_assert(2 * remembered <= 32, "pool places are bits of a 32-bit mask");
  // Particle events by how many links of theirs had been asked for when they
  // came due (0: not foreseen at all).
  std::array<std::int64_t, links + 1> events_by_links{};

  // Where among the remembered events slot s is, looked for from `from` on
  // (the order changes little from one round to the next); count if absent.
  std::size_t find(std::uint32_t s, std::size_t from = 0) const {
    for (std::size_t k = from; k < count; ++k)
      if (slots[k] == s) return k;
    for (std::size_t k = 0; k < std::min(from, count); ++k)
      if (slots[k] == s) return k;
    return count;
  }
};

}  // namespace granmovie::sim
