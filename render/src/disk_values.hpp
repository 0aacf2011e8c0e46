#pragma once
// The quantities disks are coloured by, computed from a Frame on the CPU
// (no GL; tested alone): speed, kinetic energy, the local area fraction
// around each disk, and clusters of disks in contact. Neighbours are found
// in a periodic grid of cells no smaller than the reach asked for, so each
// costs O(N) (9 cells per disk) at any density.

#include <cstdint>
#include <exception>
#include <utility>
#include <vector>

#include "granmovie/frame.hpp"
#include "helper_thread.hpp"

namespace granmovie::render::detail {

// |v| per disk (m/s). Throws RenderError when the frame has no velocities.
void speeds(const Frame& frame, std::vector<double>& out);
// m |v|^2 / 2 per disk (mass-unit (m/s)^2). Throws RenderError when the
// frame has no velocities or no masses.
void kinetic_energies(const Frame& frame, std::vector<double>& out);
// Rough disks: w per disk (rad/s), and I w^2 / 2 = q m a^2 w^2 / 2
// (mass-unit (m/s)^2). Throw RenderError for a frame without spins.
void angular_velocities(const Frame& frame, std::vector<double>& out);
void rotational_energies(const Frame& frame, std::vector<double>& out);
// Frames of this many disks or more have their values computed on two
// threads (the cell grid's sort, the neighbour pairs, and the colours made
// from the values); smaller ones on the calling thread, where a thread would
// cost more than it saves. The functions below take it as a last argument,
// which the tests set to 0 to check the two-thread path on small frames.
inline constexpr std::size_t two_threads_from = 50000;

// Calls part(0) and part(1), the first on a helper of the calling thread
// (helper_thread.hpp), or, without two, part(0) alone. (Everything a part
// uses comes in through `part`: a thread_local named in it would be the
// other thread's own.) An exception of either part (an allocation that
// fails) is thrown here once both are done, rather than ending the program.
template <class Part>
void in_two_parts(bool two, Part part) {
  if (!two) {
    part(0);
    return;
  }
  std::exception_ptr second_failed;
  BorrowedHelper helper;
  helper.start([&] { part(0); });
  try {
    part(1);
  } catch (...) {
    second_failed = std::current_exception();
  }
  const std::exception_ptr first_failed = helper.wait();
  if (first_failed) std::rethrow_exception(first_failed);
  if (second_failed) std::rethrow_exception(second_failed);
}

// Part `part` of n items, [first, last), as in_two_parts(two, ...) shares
// them out: the first half and the second, or all of them without two.
inline std::pair<std::size_t, std::size_t> part_of(int part, std::size_t n, bool two) {
  return part == 0 ? std::pair<std::size_t, std::size_t>{0, two ? n / 2 : n} : std::pair<std::size_t, std::size_t>{n / 2, n};
}

// Per disk i: the area of the disks whose centres lie within `radius` (m) of
// its centre, itself included, over the circle's area pi radius^2
// (periodic). `radius` must be below half the box's smaller side.
void local_area_fractions(const Frame& frame, double radius, std::vector<double>& out,
                          std::size_t two_threads_from_disks = two_threads_from);

// Groups of disks connected by contacts, a contact being a centre distance
// below a_i + a_j + gap (periodic; granmovie/analysis/contact_rule.hpp, the
// rule analysis::find_clusters uses too), found by union-find. The groups are
// numbered by first disk in the order of a cell grid (row by row), the same
// on one thread and two; disks whose positions are not finite come last,
// alone.
struct Clusters {
  std::vector<std::int32_t> group;  // per disk: its group, 0 .. groups - 1
  std::vector<std::int32_t> size;   // per group: its number of disks
  // With list_members: the disks of the groups of two or more, group after
  // group: group g's are members[first[g]] to members[first[g + 1] - 1]
  // (none for a disk alone); and those groups, in order (most of a frame's
  // groups are disks alone, which a loop over the groups with members need
  // not visit). Else all three empty.
  std::vector<std::uint32_t> members, first, clustered;
};
void find_clusters(const Frame& frame, double gap, Clusters& out, std::size_t two_threads_from_disks = two_threads_from,
                   bool list_members = true);

// Labels that stay with clusters from frame to frame: each group of two or
// more disks takes the label of the previous frame's cluster it shares most
// disks with (the largest overlaps served first; a label goes to one group
// only), or a new label (next_label, counted up). Disks alone get -1.
// `labels` holds the previous frame's label per disk on entry (empty: none)
// and this frame's on return; `group_labels` gets each group's. The
// clusters must list their members.
void match_labels(const Clusters& clusters, std::vector<std::int64_t>& labels, std::int64_t& next_label,
                  std::vector<std::int64_t>& group_labels);

}  // namespace granmovie::render::detail
