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

#include <array>
#include <cstdint>

namespace granmovie::sim {

struct LookAhead {
  // The links of an event's chain, one per round, in order (EventLoopOf::
  // prefetch_link): its particle, then its cells and its partner, then its
  // candidates and the partner's cells, then the partner's candidates.
  static constexpr int links = 4;
  static constexpr std::size_t max_depth = 8;
  // The upcoming events remembered: the `depth` first are in flight; those
  // after them keep the links they had, should an event due earlier push
  // them back for a while.
  static constexpr std::size_t remembered = 10;
  static constexpr std::size_t spare = 2;  // remembered beyond the depth

  std::size_t depth = 0;  // upcoming events in flight; 0 = off
  // The upcoming events and how many links of each have been asked for.
  std::array<std::uint32_t, remembered> slot{};
  std::array<std::uint8_t, remembered> done{};
  std::size_t count = 0;
  // Particle events by how many links of theirs had been asked for when they
  // came due (0: not foreseen at all), and by depth 1 ... max_depth.
  std::array<std::int64_t, links + 1> events_by_links{};

  // Links asked for so far of slot s (0 when it is not in flight).
  int links_done(std::uint32_t s) const {
    for (std::size_t k = 0; k < count; ++k)
      if (slot[k] == s) return done[k];
    return 0;
  }
};

}  // namespace granmovie::sim
