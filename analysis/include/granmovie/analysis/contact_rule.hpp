#pragma once
// When two disks belong to one cluster: their centres (minimum image along
// periodic sides) are nearer than a_i + a_j + gap, with gap > 0 the
// scene's `cluster_gap` (m). Disks of an exact hard-disk run never overlap
// and touch only at an instant, so "in contact" needs a margin; the gap is
// it. The one definition of the rule, used by analysis::find_clusters and
// by the renderer's colour by cluster, whose scan applies it to four pairs
// at a time: hence templates, which take GCC's vector types as well as
// doubles (a comparison of vectors gives a lane mask), and sum in the
// renderer's order, so that its pictures keep their bits. Results go out
// through references: a function that returned a vector would change the
// ABI between the renderer's AVX2 and default clones (clang refuses it).

namespace granmovie::analysis {

// reach = the centre distance (m) below which disks of radii a_i and a_j touch.
template <class A, class B>
constexpr void contact_reach(const A& radius_i, const B& radius_j, double gap, B& reach) {
  reach = radius_j + (radius_i + gap);
}

// touch = whether a separation (dx, dz) (m, already the minimum image) is a
// contact at that reach.
template <class T, class Touch>
constexpr void in_contact(const T& dx, const T& dz, const T& reach, Touch& touch) {
  touch = dx * dx + dz * dz < reach * reach;
}

}  // namespace granmovie::analysis
