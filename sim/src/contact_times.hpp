#pragma once
// contact_times: contact_time (collision.hpp) of one disk with many, the inner
// loop of every prediction, computed several pairs at a time and without a
// branch.
//
// Why: contact_time's early exits are taken or not at random (half the pairs
// recede, most of the rest miss), and every wrong guess threw away the loads
// of the candidates after it; in the lanes of a vector register every pair
// takes the same path. On x86-64, with AVX2 where the processor has it
// (four pairs at once, the last 1 to 3 as one more four) and SSE2 otherwise
// (two); elsewhere, contact_time itself. The lanes do contact_time's
// arithmetic in its order, and vector adds, multiplies, divides and square
// roots round as scalar ones do (no multiply-add is fused), so the times are
// the same bits on every machine.

#include <cstdint>
#include <span>

#include "particles.hpp"
#include "periodic_box.hpp"

namespace granmovie::sim {

// times[k] = the contact time of `a` (at `now`) with kin[candidates[k]]
// (brought to `now`), as contact_time(minimum image of the separation,
// relative velocity, sum of the radii) gives it. times has room for
// candidates.size() values.
void contact_times(const Kinematics& a, const Kinematics* kin, std::span<const std::int32_t> candidates, double now,
                   const PeriodicBox& box, double* times);
// The same as a processor without AVX2 computes it (two lanes, then one):
// what contact_times runs there, and what the tests check on every machine.
void contact_times_without_avx2(const Kinematics& a, const Kinematics* kin, std::span<const std::int32_t> candidates,
                                double now, const PeriodicBox& box, double* times);

// The same under a uniform gravity g (m/s^2): each candidate brought to `now`
// along its parabola, position and velocity (the relative motion of a pair
// is straight from there, so contact_time is exact). Four pairs at a time
// with AVX2 (a kernel of its own: the paper's scenes, without gravity, never
// come here), one at a time otherwise, the same bits either way.
void contact_times_under_gravity(const Kinematics& a, const Kinematics* kin, std::span<const std::int32_t> candidates,
                                 double now, const PeriodicBox& box, const Eigen::Vector2d& g, double* times);
void contact_times_under_gravity_scalar(const Kinematics& a, const Kinematics* kin,
                                        std::span<const std::int32_t> candidates, double now, const PeriodicBox& box,
                                        const Eigen::Vector2d& g, double* times);

}  // namespace granmovie::sim
