#pragma once
#include <cstdint>

namespace granmovie::sim {

// Counters of one run. Events = everything popped from the queue, stale ones included.
struct RunStats {
  std::int64_t events = 0;
  std::int64_t collisions = 0;
  std::int64_t cell_crossings = 0;
  std::int64_t reservoir_crossings = 0;  // crossings of a heat-reservoir line (Eq. 2 applied)
  std::int64_t band_kicks = 0;           // Eq. 2 applied after a collision near a line
  std::int64_t stale_events = 0;         // predictions invalidated by a partner's change
  std::int64_t overlaps = 0;             // approaching pairs found overlapping, collided at once
  std::int64_t tc_elastic = 0;           // collisions (with disks or walls) made elastic by the TC model
  std::int64_t reorigins = 0;            // clock re-origins
  std::int64_t renumberings = 0;         // particles renumbered along the cells (large N only)
  std::int64_t frames = 0, profile_samples = 0, series_samples = 0;
  double wall_seconds = 0;
  std::int64_t wall_collisions = 0;      // disk-wall contacts (walls only)
  std::int64_t wall_checks = 0;          // a vibrating wall's search taken up again (walls only)
};

}  // namespace granmovie::sim
